// gaitcont optimize: the fastest (or most stable, or least costly at a target speed) stable
// gait over named parameters at fixed tan(phi).
#include <fmt/format.h>

#include <iostream>
#include <limits>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/json.h"
#include "gaitcont/io/parameter_document.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont::cli {

Command AddOptimizeCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string vars, bounds, algorithm = "direct-l", json, save_params;
    std::string objective = "speed";
    GaitOptimizationOptions options;
    bool no_polish = false, quiet = false;
    std::optional<double> min_monitor;
  };
  auto args = std::make_shared<Args>();
  GaitOptimizationOptions& o = args->options;
  auto* sub = app.add_subcommand(
      "optimize",
      "Optimise a stable gait over named parameters: the fastest (default), the most stable, "
      "or the least specific resistance at a target speed");
  args->model.Add(sub);
  sub->add_option("--vars", args->vars,
                  "Parameters to optimise, comma-separated; default: the model's design "
                  "variables (torso_biped: psi,R; see `gaitcont models MODEL`)");
  sub->add_option("--bounds", args->bounds,
                  "Bounds NAME=LOWER:UPPER,... in the parameters' units; default: the model's "
                  "(torso_biped: psi=-0.3:0.3 rad, R=0:0.5 m); other names need bounds");
  sub->add_option("--objective", args->objective,
                  "speed (maximise v), stability_margin (maximise 1 - max |multiplier|) or "
                  "specific_resistance (minimise it at --target-speed)")
      ->capture_default_str();
  sub->add_option("--target-speed", o.target_speed,
                  "The speed of the specific_resistance objective (m/s)");
  sub->add_option("--speed-tolerance", o.speed_tolerance,
                  "How far from --target-speed the gait may walk (m/s)")
      ->capture_default_str();
  sub->add_option("--algorithm", args->algorithm,
                  "cobyla (local, from the current parameters), direct-l (global, deterministic), "
                  "mlsl or isres (global, seeded)")
      ->capture_default_str();
  sub->add_option("--margin", o.margin, "Stability margin: max |multiplier| <= 1 - margin")
      ->capture_default_str();
  sub->add_option("--min-monitor,--min-thetaH-dot", args->min_monitor,
                  "Lower bound on the stance minimum of the model's monitor (torso_biped: "
                  "thetadot_H in rad/s); default: the model's threshold (torso_biped: 0.05); "
                  "-inf: none");
  sub->add_option("--max-evaluations", o.optimizer.max_global_evaluations,
                  "Evaluations of the global phase")
      ->capture_default_str();
  sub->add_option("--max-local-evaluations", o.optimizer.max_local_evaluations,
                  "Evaluations of a local phase (cobyla, polish)")
      ->capture_default_str();
  sub->add_option("--xtol", o.optimizer.xtol,
                  "Local search stops at steps below this fraction of the bound widths")
      ->capture_default_str();
  sub->add_option("--seed", o.optimizer.seed, "Seed of the stochastic algorithms")
      ->check(IntegerIn(0, std::numeric_limits<long>::max()))
      ->capture_default_str();
  sub->add_option("--max-seconds", o.optimizer.max_seconds, "Wall-clock limit (0: none)")
      ->capture_default_str();
  sub->add_flag("--no-polish", args->no_polish, "Skip the COBYLA polish after a global algorithm");
  sub->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  sub->add_option("--json", args->json, "Write the result as JSON");
  sub->add_option("--save-params", args->save_params,
                  "Write the optimum's parameter set as a parameter file (YAML) that --params "
                  "reads");
  sub->footer(
      "Exit status: 0 a feasible optimum was found, 3 none (the reason printed), 2 bad input.");
  return {sub, [args, sub]() {
            Args& a = *args;
            CheckFiles(*sub, {{"--json", a.json, FileUse::kOutput},
                              {"--save-params", a.save_params, FileUse::kOutput},
                              {"--params", a.model.params_file, FileUse::kInput}});
            auto map = a.model.Build();
            GaitOptimizationOptions options = a.options;
            const std::vector<std::string> names = sub->count("--vars") == 0
                                                       ? std::vector<std::string>{}
                                                       : ParseNameList(a.vars, "--vars");
            CheckParameterNames(*map, names, "--vars");
            options.min_monitor = a.min_monitor;
            options.variables =
                ResolveVariables(*map, names,
                                 a.bounds.empty() ? std::vector<OptimizationVariable>{}
                                                  : ParseBounds(a.bounds, "--bounds"),
                                 "--vars", "--bounds");
            CheckVariables(*map, options.variables, "--bounds");
            options.optimizer.algorithm = WithFlag(
                "--algorithm", [&] { return OptimizationAlgorithmFromString(a.algorithm); });
            options.optimizer.polish = !a.no_polish;
            options.objective =
                WithFlag("--objective", [&] { return GaitObjectiveFromString(a.objective); });
            if (options.objective != GaitObjective::kSpecificResistance &&
                sub->get_option("--target-speed")->count() > 0) {
              throw std::invalid_argument(
                  "--target-speed: allowed only with --objective specific_resistance");
            }
            std::string why;
            if (!options.IsValid(&why)) {
              throw std::invalid_argument(
                  NameOption(why, {{"optimizer.max_global_evaluations", "--max-evaluations"},
                                   {"optimizer.max_local_evaluations", "--max-local-evaluations"},
                                   {"optimizer.xtol", "--xtol"},
                                   {"optimizer.max_seconds", "--max-seconds"},
                                   {"margin", "--margin"},
                                   {"min_monitor", "--min-monitor"},
                                   {"variables", "--vars"},
                                   {"target_speed", "--target-speed"},
                                   {"speed_tolerance", "--speed-tolerance"}}));
            }
            if (!a.quiet) {
              // Progress every 100 evaluations and at each change of phase.
              auto last_phase = std::make_shared<std::string>();
              const GaitObjective objective = options.objective;
              options.optimizer.progress = [last_phase, objective](const OptimizerProgress& p) {
                if (p.phase != *last_phase || p.evaluations % 100 == 0) {
                  *last_phase = std::string(p.phase);
                  std::string best = "(none feasible yet)";
                  if (p.feasible_found) {
                    best = objective == GaitObjective::kSpeed
                               ? fmt::format("{:.9f} m/s", p.best_objective)
                           : objective == GaitObjective::kStabilityMargin
                               ? fmt::format("{:.9f}", p.best_objective)
                               : fmt::format("{:.9f}", -p.best_objective);
                  }
                  std::cerr << fmt::format("optimize: {} evaluation {}: best {} {}\n", p.phase,
                                           p.evaluations, ToString(objective), best);
                }
              };
            }
            const GaitOptimizationSummary s = OptimizeGait(*map, options);
            std::cout << s.FullReport();
            if (!a.json.empty()) WriteFileAtomically(a.json, GaitOptimizationReportJson(*map, s));
            if (!a.save_params.empty()) {
              if (!s.feasible_found) {
                std::cerr << "optimize: no optimum: --save-params not written\n";
              } else {
                auto best = map->Clone();
                std::vector<std::pair<std::string, double>> values;
                for (std::size_t i = 0; i < s.variables.size(); ++i) {
                  values.emplace_back(s.variables[i].name, s.optimum[i]);
                }
                best->SetParameters(values, {});
                const std::string comment = fmt::format("gaitcont optimize: the {} ({})",
                                                        ToString(s.objective), s.BriefReport());
                WriteFileAtomically(a.save_params, ParameterDocumentText(*best, comment));
              }
            }
            return s.IsSolutionUsable() ? kExitOk : kExitNumericalFailure;
          }};
}

}  // namespace gaitcont::cli
