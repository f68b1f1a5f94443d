#include "common.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <utility>

#include "gaitcont/common/input_file.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/common/printable.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"

namespace gaitcont::cli {

void ModelOptions::Add(CLI::App* app) {
  app->add_option("--model", model,
                  "Model name (see `gaitcont models`); default torso_biped, or the parameter "
                  "file's `model`");
  app->add_option("--params", params_file, "YAML parameter file (e.g. data/params/table1.yaml)");
  app->add_option("--set", sets,
                  "Override parameters, KEY=VALUE or several as KEY=VALUE,KEY=VALUE "
                  "(repeatable)")
      ->type_name("KEY=VALUE[,...]");
  app->add_option("--rtol", rtol, "Relative tolerance of the integrator")->capture_default_str();
  app->add_option("--atol", atol, "Absolute tolerance of the integrator")->capture_default_str();
  app->add_option("--integrator", method, "Integration method: dop853 or dopri5 (Boost.Odeint)")
      ->capture_default_str();
  app->add_flag("--no-anticipation", no_anticipation,
                "Integrate a failing step to the failure's zero instead of ending it once the "
                "approach is recognised (slower; for checking a result)");
  app->add_flag("--no-stiff-switching", no_stiff_switching,
                "Integrate every stance with DOP853 alone, also where it turns stiff next to the "
                "controller singularity (slower there; for checking a result)");
}

std::unique_ptr<ReturnMap> ModelOptions::Build() const {
  ParameterSettings s;
  if (!params_file.empty()) {
    s = ParseParameterDocument(
        ReadInputFile(params_file, "--params", "the parameter file", kMaxParameterFileBytes),
        params_file, model);
  } else {
    s.model = model.empty() ? std::string(kDefaultModel) : model;
  }
  auto map = MakeReturnMap(s.model);
  for (const auto& text : sets) ParseAssignment(text, &s);
  try {
    ApplySettings(s, map.get());
  } catch (const std::invalid_argument& e) {
    // A constraint between parameters (e.g. R < a + b): name where they came from.
    const std::string source = params_file.empty() ? "--set"
                               : sets.empty()      ? params_file
                                                   : params_file + " with --set";
    throw std::invalid_argument(fmt::format("{}: {}", source, e.what()));
  }
  IntegratorOptions io;
  io.rtol = rtol;
  io.atol = atol;
  io.method = WithFlag("--integrator", [&] { return IntegrationMethodFromString(method); });
  io.anticipate_failures = !no_anticipation;
  io.stiff_switching = !no_stiff_switching;
  try {
    map->set_integrator(io);
  } catch (const std::invalid_argument& e) {
    // "integrator: rtol = 0 ..." -> "--rtol: rtol = 0 ..."
    const std::string what = e.what();
    const char* flag = what.find("atol") != std::string::npos ? "--atol" : "--rtol";
    throw std::invalid_argument(fmt::format("{}: {}", flag, what));
  }
  return map;
}

void SetMaxStepTime(double seconds, ReturnMap* map) {
  if (!(seconds > 0 && std::isfinite(seconds))) {
    throw std::invalid_argument(fmt::format(
        "--max-step-time: {} is out of range: allowed a finite number > 0 (s)", seconds));
  }
  IntegratorOptions io = map->integrator();
  io.max_time = seconds;
  map->set_integrator(io);
}

void MakeOutputDirectory(const std::string& path, const char* flag) {
  if (!std::filesystem::exists(path)) {
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::path(path).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();  // "study/" -> "study"
    const std::filesystem::path parent = dir.parent_path();
    if (parent.empty() || std::filesystem::is_directory(parent)) {
      std::filesystem::create_directory(path, ec);
    }
  }
  if (!std::filesystem::is_directory(path)) {
    throw std::invalid_argument(
        fmt::format("{}: '{}' is not a directory (nor one that can be made)", flag, path));
  }
}

CLI::Validator SectionStateText() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return text.empty() ? "the value is empty: allowed a section state A,B,..." : "";
      },
      "A,B,...");
}

CLI::Validator IntegerIn(long lo, long hi, std::string note) {
  return CLI::Validator(
      [lo, hi, note](std::string& text) -> std::string {
        long v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (text.empty() || r.ec != std::errc() || r.ptr != end || v < lo || v > hi) {
          return fmt::format("'{}' is not allowed: an integer {}..{}{}", Printable(text), lo, hi,
                             note);
        }
        return {};
      },
      fmt::format("INT in {}..{}", lo, hi));
}

namespace {

// What identifies the file at `path`: device and inode when it exists, else the canonical
// path; empty for a character device (writing one twice is harmless).
std::string FileIdentity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode)) return {};
    return fmt::format("inode {}:{}", static_cast<unsigned long long>(st.st_dev),
                       static_cast<unsigned long long>(st.st_ino));
  }
  std::error_code ec;
  const std::filesystem::path p =
      std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec);
  return ec ? path : p.string();
}

}  // namespace

void CheckFiles(const CLI::App& sub, const std::vector<FileFlag>& files) {
  for (const auto& f : files) {
    const CLI::Option* opt = sub.get_option_no_throw(f.flag);
    if (f.path.empty() && opt != nullptr && opt->count() > 0) {
      throw std::invalid_argument(fmt::format("{}: the path is empty", f.flag));
    }
  }
  std::vector<std::pair<const FileFlag*, std::string>> seen;
  for (const auto& f : files) {
    if (f.path.empty()) continue;
    if (f.use == FileUse::kOutput) CheckOutputPath(f.path, f.flag);
    const std::string id = FileIdentity(f.path);
    if (id.empty()) continue;
    for (const auto& [other, other_id] : seen) {
      if (other_id != id || (f.use == FileUse::kInput && other->use == FileUse::kInput)) continue;
      const bool both_out = f.use == FileUse::kOutput && other->use == FileUse::kOutput;
      throw std::invalid_argument(fmt::format(
          "{}: '{}' is the same file as {} '{}'{}: allowed a file of its own for each output",
          f.flag, Printable(f.path), other->flag, Printable(other->path),
          both_out ? "" : (f.use == FileUse::kInput ? " (an output)" : " (an input)")));
    }
    seen.emplace_back(&f, id);
  }
}

ThrottledProgress::ThrottledProgress(std::string command, bool quiet)
    : command_(std::move(command)), quiet_(quiet), t0_(Clock::now()), last_(t0_) {}

void ThrottledProgress::Maybe(const std::function<std::string()>& text) {
  if (quiet_) return;
  const auto now = Clock::now();
  if (now - last_ < std::chrono::milliseconds(500)) return;
  last_ = now;
  Now(text());
}

void ThrottledProgress::Now(const std::string& text) {
  if (quiet_) return;
  std::cerr << fmt::format("{}: {:.1f} s, {}\n", command_, Seconds(), text);
}

double ThrottledProgress::Seconds() const {
  return std::chrono::duration<double>(Clock::now() - t0_).count();
}

SectionVector ParseSection(const std::string& text, const ReturnMap& map, const char* field) {
  const std::vector<double> v = ParseNumberList(text, field, static_cast<std::size_t>(map.dim()));
  SectionVector z(map.dim());
  for (int i = 0; i < map.dim(); ++i) z[i] = v[i];
  return z;
}

TrajectorySink CsvTrajectory::Sink(const ReturnMap& map) {
  text = "t";
  for (const auto& c : map.trajectory_columns()) text += "," + c;
  text += "\n";
  return [this](double t, const std::vector<double>& row) {
    text += fmt::format("{}", t);  // (the shortest form that reads back the same)
    for (double v : row) text += fmt::format(",{}", v);
    text += "\n";
  };
}

}  // namespace gaitcont::cli

namespace gaitcont::cli {

void SetStrategies(const std::string& text, GaitFinderOptions* o) {
  SetGaitStrategies(ParseNameList(text, "--strategies"), "--strategies", "--guess", o);
}

}  // namespace gaitcont::cli
