#include "parse_errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>

#include "gaitcont/common/printable.h"

namespace gaitcont::cli {

namespace {

// Edits (insertions, deletions, substitutions and swaps of two neighbours) from a to b: the
// optimal string alignment distance.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// The subcommand named in args (the first argument that names one), or null.
const CLI::App* ChosenSubcommand(const CLI::App& app, const std::vector<std::string>& args) {
  for (const auto& a : args) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->get_name() == a) return sub;
    }
  }
  return nullptr;
}

// The long and short flags of an app ("--set", "-h").
std::vector<std::string> FlagsOf(const CLI::App& app) {
  std::vector<std::string> out;
  for (const CLI::Option* opt : app.get_options()) {
    for (const auto& l : opt->get_lnames()) out.push_back("--" + l);
    for (const auto& s : opt->get_snames()) out.push_back("-" + s);
  }
  return out;
}

std::string Suggestion(const std::string& nearest) {
  return nearest.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", nearest);
}

}  // namespace

std::string NearestName(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (d < best_distance && 2 * d <= word.size()) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string ParseErrorMessage(const CLI::App& app, const CLI::ParseError& error,
                              const std::vector<std::string>& args) {
  const std::string what = error.what();
  const CLI::App* sub = ChosenSubcommand(app, args);
  // The words CLI11 reports last ("A subcommand is required", "--param is required") often
  // follow from a mistyped one: name that first.
  if (sub == nullptr) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--plugin") {
        ++i;  // its value
        continue;
      }
      if (args[i].empty() || args[i][0] == '-') continue;
      std::vector<std::string> names;
      for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; })) {
        names.push_back(s->get_name());
      }
      return fmt::format("unknown subcommand '{}'{}; see gaitcont --help", Printable(args[i]),
                         Suggestion(NearestName(args[i], names)));
    }
  } else {
    const std::vector<std::string> flags = FlagsOf(*sub);
    bool after = false;
    for (const auto& a : args) {
      if (!after) {
        after = a == sub->get_name();
        continue;
      }
      if (a.size() < 3 || a.rfind("--", 0) != 0) continue;
      const std::string name = a.substr(0, a.find('='));
      if (std::find(flags.begin(), flags.end(), name) != flags.end()) continue;
      if (name == "--plugin") {
        // The program's option, not the subcommand's: it loads the models first.
        return fmt::format(
            "{0}: --plugin goes before the subcommand: gaitcont --plugin FILE {0} ...",
            sub->get_name());
      }
      return fmt::format("{}: unknown option '{}'{}; see gaitcont {} --help", sub->get_name(),
                         Printable(name), Suggestion(NearestName(name, flags)), sub->get_name());
    }
  }
  if (dynamic_cast<const CLI::ConversionError*>(&error) != nullptr) {
    // "Could not convert: NAME = VALUE": the flag, the value and what its type allows.
    const std::string marker = "Could not convert: ";
    const auto at = what.find(marker);
    const auto eq = what.find(" = ", at == std::string::npos ? 0 : at);
    if (at != std::string::npos && eq != std::string::npos) {
      const std::string name = what.substr(at + marker.size(), eq - at - marker.size());
      const std::string value = what.substr(eq + 3);
      std::string type;
      if (sub != nullptr) {
        for (const CLI::Option* opt : sub->get_options()) {
          if (opt->check_name(name)) type = opt->get_type_name();
        }
      }
      const std::string flag = name.rfind("-", 0) == 0 ? name : "--" + name;
      const bool integer = type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0;
      return fmt::format("{}: '{}' is not allowed: {}", flag, Printable(value),
                         integer ? "an integer" : "a number");
    }
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) != nullptr) {
    // "NAME: At Most 1 required but received 2"
    const std::string marker = ": At Most ";
    const auto at = what.find(marker);
    const auto received = what.rfind("received ");
    if (at != std::string::npos && received != std::string::npos) {
      const std::string name = what.substr(0, at);
      const std::size_t from = at + marker.size();
      const std::string most = what.substr(from, what.find(' ', from) - from);
      const std::string count = what.substr(received + 9);
      const std::string flag = name.rfind("-", 0) == 0 ? name : "--" + name;
      return fmt::format("{}: given {} times; allowed {}", flag, count,
                         most == "1" ? std::string("once") : most + " times");
    }
  }
  return what;
}

void CheckNumberValues(const CLI::App& sub) {
  for (const CLI::Option* opt : sub.get_options()) {
    if (opt->get_type_size() == 0 || opt->count() == 0) continue;  // a flag, or not given
    // Numbers only: an empty path or list is refused by its command, which knows its use.
    const std::string type = opt->get_type_name();
    const bool number = type.find("FLOAT") != std::string::npos ||
                        type.find("INT") != std::string::npos ||
                        type.find("NUMBER") != std::string::npos;
    if (!number) continue;
    for (const auto& r : opt->results()) {
      if (r.empty()) {
        throw std::invalid_argument(
            fmt::format("{}: an empty value is not allowed: give a number", opt->get_name()));
      }
      // A value beyond double's range, which CLI11 would read as inf or 0.
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(r.c_str(), &end);
      if (errno == ERANGE && end != r.c_str()) {
        throw std::invalid_argument(
            fmt::format("{}: '{}' {}: allowed 0 or a magnitude within 2.2e-308 .. 1.8e308",
                        opt->get_name(), Printable(r), std::isinf(v) ? "overflows" : "underflows"));
      }
    }
  }
}

}  // namespace gaitcont::cli
