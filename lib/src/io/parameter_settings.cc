#include "gaitcont/io/parameter_settings.h"

#include "gaitcont/common/input_file.h"
#include "gaitcont/common/printable.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gaitcont {

namespace {

const ParameterInfo* FindParameter(const ModelInfo& m, std::string_view name) {
  for (const auto& p : m.parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const ChoiceInfo* FindChoice(const ModelInfo& m, std::string_view name) {
  for (const auto& c : m.choices) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::string KnownKeys(const ModelInfo& m) {
  std::string out;
  for (const auto& p : m.parameters) out += (out.empty() ? "" : ", ") + p.name;
  for (const auto& c : m.choices) out += ", " + c.name;
  return out;
}

void CheckChoice(const ChoiceInfo& c, const std::string& value, std::string_view where) {
  if (std::find(c.values.begin(), c.values.end(), value) == c.values.end()) {
    std::string allowed;
    for (const auto& v : c.values) allowed += (allowed.empty() ? "" : ", ") + v;
    throw std::invalid_argument(fmt::format("{}parameter {} = '{}' is not allowed: one of {}",
                                            where, c.name, Printable(value), allowed));
  }
}

void Set(std::vector<std::pair<std::string, double>>* v, const std::string& k, double x) {
  for (auto& [name, value] : *v) {
    if (name == k) {
      value = x;
      return;
    }
  }
  v->emplace_back(k, x);
}
void Set(std::vector<std::pair<std::string, std::string>>* v, const std::string& k,
         const std::string& x) {
  for (auto& [name, value] : *v) {
    if (name == k) {
      value = x;
      return;
    }
  }
  v->emplace_back(k, x);
}

}  // namespace

double ParseNumber(std::string_view text, std::string_view field) {
  std::string_view t = text;
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.remove_suffix(1);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec == std::errc::result_out_of_range && ptr == t.data() + t.size()) {
    // A number beyond the range of double: too small (1e-400) or too large (1e400).
    const double approx = std::strtod(std::string(t).c_str(), nullptr);
    if (std::fabs(approx) < 1.0) {
      throw std::invalid_argument(
          fmt::format("{}: '{}' underflows: its magnitude is below the smallest normal double, "
                      "about 2.2e-308 (write 0 for "
                      "zero)",
                      field, Printable(text)));
    }
    throw std::invalid_argument(
        fmt::format("{}: '{}' overflows: its magnitude is above the largest double, about 1.8e308 "
                    "(not a finite number)",
                    field, Printable(text)));
  }
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(value)) {
    throw std::invalid_argument(
        fmt::format("{}: '{}' is not a finite number", field, Printable(text)));
  }
  return value;
}

std::vector<double> ParseNumberList(std::string_view text, std::string_view field,
                                    std::size_t required_length) {
  std::vector<double> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.push_back(ParseNumber(text.substr(start, comma - start), field));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (required_length != 0 && out.size() != required_length) {
    throw std::invalid_argument(fmt::format("{}: '{}' has {} numbers; {} are needed", field,
                                            Printable(text), out.size(), required_length));
  }
  return out;
}

namespace {

// How many YAML documents `text` holds: its parts between document markers at column 0
// ("---", "...") that have content other than blanks and comments. Counted here, not by
// YAML::LoadAll, which loops forever on some inputs (" , ", found by the fuzzer).
int DocumentCount(std::string_view text) {
  int documents = 0;
  bool content = false;  // the current part has content
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const bool marker = (line.substr(0, 3) == "---" || line.substr(0, 3) == "...") &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t');
    if (marker) {
      if (content) ++documents;
      content = false;
      line.remove_prefix(3);  // "--- m: 5" has content after the marker
    }
    const std::size_t first = line.find_first_not_of(" \t");
    if (first != std::string_view::npos && line[first] != '#') content = true;
    start = end + 1;
  }
  return documents + (content ? 1 : 0);
}

}  // namespace

ParameterSettings ParseParameterDocument(std::string_view text, std::string_view source,
                                         std::string_view model) {
  const std::string where = fmt::format("{}: ", source);
  YAML::Node root;
  try {
    // One document: a second one (after "---", or content after "...") is refused, not
    // silently dropped.
    const int documents = DocumentCount(text);
    if (documents > 1) {
      throw std::invalid_argument(fmt::format(
          "{}the file holds {} YAML documents (a '---' or content after '...'): allowed one", where,
          documents));
    }
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(fmt::format("{}malformed YAML at line {}, column {}: {}", where,
                                            e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (root.IsNull()) throw std::invalid_argument(where + "the parameter file is empty");
  if (!root.IsMap()) {
    throw std::invalid_argument(where + "a parameter file is a YAML mapping of key: value");
  }
  ParameterSettings s;
  std::string file_model;
  if (root["model"]) {
    const YAML::Node n = root["model"];
    if (!n.IsScalar()) throw std::invalid_argument(where + "key 'model' must be a model name");
    file_model = n.as<std::string>();
    if (n.Tag() != "?" && n.Tag() != "!") {
      throw std::invalid_argument(
          fmt::format("{}key 'model' must be a plain model name, not a tagged scalar", where));
    }
  }
  if (!model.empty() && !file_model.empty() && file_model != model) {
    throw std::invalid_argument(
        fmt::format("{}the file is for model '{}', not '{}'", where, Printable(file_model), model));
  }
  s.model = !model.empty() ? std::string(model)
                           : (!file_model.empty() ? file_model : std::string(kDefaultModel));
  ModelInfo info;
  try {
    info = FindModel(s.model);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + Printable(e.what()));
  }
  std::vector<std::string> seen;
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) throw std::invalid_argument(where + "keys must be plain names");
    const std::string key = Printable(kv.first.as<std::string>());
    if (key == "model") continue;
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      throw std::invalid_argument(fmt::format("{}key '{}' is given twice", where, key));
    }
    seen.push_back(key);
    const YAML::Node& v = kv.second;
    if (const ParameterInfo* p = FindParameter(info, key)) {
      if (!v.IsScalar()) {
        throw std::invalid_argument(
            fmt::format("{}key '{}' must be a number ({})", where, key, p->unit));
      }
      // A quoted scalar is a string in YAML ("5.0"): a wrong type, not a number.
      // One rule: a number is a plain scalar; quoting ("5.0") or an explicit tag
      // (!!str 5, !!float 5) is refused alike.
      if (v.Tag() == "!") {
        throw std::invalid_argument(
            fmt::format("{}key '{}' must be a number ({}), not the quoted string '{}'", where, key,
                        p->unit, Printable(v.as<std::string>())));
      }
      if (v.Tag() != "?") {
        throw std::invalid_argument(fmt::format(
            "{}key '{}' must be a plain number ({}), not the scalar '{}' with the explicit tag {}",
            where, key, p->unit, Printable(v.as<std::string>()), Printable(v.Tag())));
      }
      const double x = ParseNumber(v.as<std::string>(), where + "key '" + key + "'");
      if (!p->Admits(x)) {
        throw std::invalid_argument(fmt::format("{}parameter {} = {} is out of range: allowed {}",
                                                where, key, FormatDouble(x), p->RangeText()));
      }
      s.values.emplace_back(key, x);
    } else if (const ChoiceInfo* c = FindChoice(info, key)) {
      if (!v.IsScalar()) {
        throw std::invalid_argument(fmt::format("{}key '{}' must be a name", where, key));
      }
      if (v.Tag() != "?" && v.Tag() != "!") {
        throw std::invalid_argument(
            fmt::format("{}key '{}' must be a plain name, not a tagged scalar", where, key));
      }
      CheckChoice(*c, v.as<std::string>(), where);
      s.choices.emplace_back(key, v.as<std::string>());
    } else {
      throw std::invalid_argument(fmt::format("{}unknown key '{}' for model {}: known are {}",
                                              where, key, s.model, KnownKeys(info)));
    }
  }
  for (const auto& p : info.parameters) {
    if (p.required && std::find(seen.begin(), seen.end(), p.name) == seen.end()) {
      throw std::invalid_argument(fmt::format("{}required key '{}' ({}, {}) is missing", where,
                                              p.name, p.description, p.unit));
    }
  }
  return s;
}

ParameterSettings ReadParameterFile(const std::string& path, std::string_view model) {
  return ParseParameterDocument(
      ReadInputFile(path, "", "the parameter file", kMaxParameterFileBytes), path, model);
}

void ParseAssignment(std::string_view text, ParameterSettings* s) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw std::invalid_argument(fmt::format("--set: '{}' is not KEY=VALUE", Printable(text)));
  }
  // Blanks around the key and the value are ignored ("m = 7").
  auto trim = [](std::string_view t) {
    const std::size_t b = t.find_first_not_of(" \t");
    if (b == std::string_view::npos) return std::string();
    const std::size_t e = t.find_last_not_of(" \t");
    return std::string(t.substr(b, e - b + 1));
  };
  const std::string key = trim(text.substr(0, eq));
  const std::string value = trim(text.substr(eq + 1));
  if (key.empty()) {
    throw std::invalid_argument(fmt::format("--set: '{}' is not KEY=VALUE", Printable(text)));
  }
  const ModelInfo info = FindModel(s->model);
  if (const ParameterInfo* p = FindParameter(info, key)) {
    const double x = ParseNumber(value, "--set " + key);  // the key is a known name here
    if (!p->Admits(x)) {
      throw std::invalid_argument(
          fmt::format("--set: parameter {} = {} is out of range: allowed {}", key, FormatDouble(x),
                      p->RangeText()));
    }
    Set(&s->values, key, x);
  } else if (const ChoiceInfo* c = FindChoice(info, key)) {
    CheckChoice(*c, value, "--set: ");
    Set(&s->choices, key, value);
  } else {
    throw std::invalid_argument(
        fmt::format("--set: unknown parameter '{}' for model {}: known are {}", Printable(key),
                    s->model, KnownKeys(info)));
  }
}

void ApplySettings(const ParameterSettings& s, ReturnMap* map) {
  map->SetParameters(s.values, s.choices);
}

}  // namespace gaitcont
