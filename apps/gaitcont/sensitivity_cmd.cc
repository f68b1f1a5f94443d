// gaitcont sensitivity: the gait sensitivity norm (Hobbelen and Wisse 2007) of the gait at
// the given parameters, for floor-height changes and pushes.
#include <fmt/format.h>

#include <iostream>

#include "analysis_gait.h"
#include "common.h"
#include "gaitcont/analysis/gait_sensitivity.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/analysis_output.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/version.h"

namespace gaitcont::cli {
namespace {

std::string Report(const ReturnMap& map, const SensitivityResult& s) {
  std::string r = fmt::format("gaitcont {} — gait sensitivity norm of model {}\n\n",
                              GAITCONT_VERSION, map.model_name());
  r += "fixed point z*     (";
  for (int i = 0; i < s.z_star.size(); ++i)
    r += fmt::format("{}{:.12f}", i ? ", " : "", s.z_star[i]);
  r += fmt::format(")\nmax |multiplier|   {:.12f}\n", s.max_multiplier_abs);
  if (!s.ok) return r + fmt::format("\nno sensitivity norm: {}\n", s.message);
  std::string names;
  for (Indicator i : s.indicators)
    names += fmt::format("{}{}", names.empty() ? "" : ", ", ToString(i));
  r += fmt::format("indicators e_k    ({})\n\n", names);
  for (const DisturbanceResponse& d : s.responses) {
    r += fmt::format("disturbance {}: norm ||de/dd||_2 = {:.9g} (sum over {} steps)\n",
                     d.disturbance.name, d.norm, d.e.size());
    for (std::size_t k = 0; k < d.e.size() && k < 5; ++k) {
      r += fmt::format("  e_{} =", k);
      for (double v : d.e[k]) r += fmt::format(" {:+.9e}", v);
      r += "\n";
    }
  }
  return r;
}

}  // namespace

Command AddSensitivityCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string guess, json;
    std::string disturbances = "floor";
    std::string indicators = "step_time,step_length,speed";
    double fd_step = SensitivityOptions{}.fd_step;
  };
  auto args = std::make_shared<Args>();
  auto* sub =
      app.add_subcommand("sensitivity",
                         "Gait sensitivity norm: the linearised response of step time, length and "
                         "speed to a floor-height change or a push (Hobbelen and Wisse 2007)");
  args->model.Add(sub);
  sub->add_option("--guess", args->guess, "Initial guess of the fixed point, tried first")
      ->check(SectionStateText());
  sub->add_option("--disturbances", args->disturbances,
                  "Comma-separated: floor (a floor-height change at the next heel strike) "
                  "and/or push:NAME (a change of section coordinate NAME just after heel "
                  "strike)")
      ->capture_default_str();
  sub->add_option("--indicators", args->indicators,
                  "Comma-separated gait indicators: step_time, step_length, speed")
      ->capture_default_str();
  sub->add_option("--fd-step", args->fd_step,
                  "Relative step of the indicators' central differences (1e-8..1e-2)")
      ->capture_default_str();
  sub->add_option("--json", args->json, "Write the result as JSON");
  sub->footer(
      "The gait is found from the parameters alone (as `gaitcont gait`). Exit status: 0 a\n"
      "norm for every disturbance, 3 none (no gait, an unstable gait, a failed step), 2 bad\n"
      "input.");
  return {sub, [args, sub]() {
            const Args& a = *args;
            CheckFiles(*sub, {{"--json", a.json, FileUse::kOutput},
                              {"--params", a.model.params_file, FileUse::kInput}});
            auto map = a.model.Build();
            SensitivityOptions o;
            o.fd_step = a.fd_step;
            o.indicators.clear();
            // Names once each: a repeated one would count twice in the norm.
            for (const std::string& i : ParseNameList(a.indicators, "--indicators")) {
              o.indicators.push_back(IndicatorFromString(i, "--indicators"));
            }
            for (const std::string& d : ParseNameList(a.disturbances, "--disturbances")) {
              o.disturbances.push_back(ParseDisturbance(*map, d, "--disturbances"));
            }
            std::string why;
            if (!o.IsValid(&why)) {
              throw std::invalid_argument(NameOption(why, {{"fd_step", "--fd-step"},
                                                           {"indicators", "--indicators"},
                                                           {"disturbances", "--disturbances"}}));
            }
            const GaitResult g = FindAnalysisGait(*map, a.guess, "sensitivity");
            if (!g.converged) return kExitNumericalFailure;
            const SensitivityResult s = GaitSensitivity(*map, g.fixed_point.z, o);
            ThrowIfInterrupted();
            std::cout << Report(*map, s);
            if (!a.json.empty()) WriteFileAtomically(a.json, SensitivityJson(*map, s));
            return s.ok ? kExitOk : kExitNumericalFailure;
          }};
}

}  // namespace gaitcont::cli
