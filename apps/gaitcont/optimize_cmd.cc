// gaitcont optimize: the fastest stable gait over named parameters at fixed tan(phi).
#include <fmt/format.h>

#include <iostream>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/json.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont::cli {

Command AddOptimizeCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string vars = "psi,R", bounds, algorithm = "direct-l", json;
    GaitOptimizationOptions options;
    bool no_polish = false, quiet = false;
  };
  auto args = std::make_shared<Args>();
  GaitOptimizationOptions& o = args->options;
  auto* sub = app.add_subcommand(
      "optimize", "Maximise walking speed over named parameters: the fastest stable gait");
  args->model.Add(sub);
  sub->add_option("--vars", args->vars,
                  "Parameters to optimise, comma-separated (phi may be named too, but then "
                  "tan(phi) is not held fixed)")
      ->capture_default_str();
  sub->add_option("--bounds", args->bounds,
                  "Bounds NAME=LOWER:UPPER,... (defaults psi=-0.3:0.3, R=0:0.5; other names "
                  "need bounds)");
  sub->add_option("--algorithm", args->algorithm,
                  "cobyla (local, from the current parameters), direct-l (global, deterministic), "
                  "mlsl or isres (global, seeded)")
      ->capture_default_str();
  sub->add_option("--margin", o.margin, "Stability margin: max |multiplier| <= 1 - margin")
      ->capture_default_str();
  sub->add_option("--min-thetaH-dot", o.min_thetaH_dot,
                  "Lower bound on min thetadot_H over the stance (rad/s)")
      ->capture_default_str();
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
      ->capture_default_str();
  sub->add_option("--max-seconds", o.optimizer.max_seconds, "Wall-clock limit (0: none)")
      ->capture_default_str();
  sub->add_flag("--no-polish", args->no_polish, "Skip the COBYLA polish after a global algorithm");
  sub->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  sub->add_option("--json", args->json, "Write the result as JSON");
  sub->footer(
      "Exit status: 0 a feasible optimum was found, 3 none (the reason printed), 2 bad input.");
  return {sub, [args, sub]() {
            Args& a = *args;
            CheckFiles(*sub, {{"--json", a.json, FileUse::kOutput},
                              {"--params", a.model.params_file, FileUse::kInput}});
            auto map = a.model.Build();
            GaitOptimizationOptions options = a.options;
            const std::vector<std::string> names = ParseNameList(a.vars, "--vars");
            CheckParameterNames(*map, names, "--vars");
            options.variables =
                ResolveVariables(names,
                                 a.bounds.empty() ? std::vector<OptimizationVariable>{}
                                                  : ParseBounds(a.bounds, "--bounds"),
                                 "--bounds");
            CheckVariables(*map, options.variables, "--bounds");
            options.optimizer.algorithm = WithFlag(
                "--algorithm", [&] { return OptimizationAlgorithmFromString(a.algorithm); });
            options.optimizer.polish = !a.no_polish;
            std::string why;
            if (!options.IsValid(&why)) {
              throw std::invalid_argument(
                  NameFlag(why, {{"optimizer.max_global_evaluations", "--max-evaluations"},
                                 {"optimizer.max_local_evaluations", "--max-local-evaluations"},
                                 {"optimizer.xtol", "--xtol"},
                                 {"optimizer.max_seconds", "--max-seconds"},
                                 {"margin", "--margin"},
                                 {"min_thetaH_dot", "--min-thetaH-dot"},
                                 {"variables", "--vars"}}));
            }
            if (!a.quiet) {
              // Progress every 100 evaluations and at each change of phase.
              auto last_phase = std::make_shared<std::string>();
              options.optimizer.progress = [last_phase](const OptimizerProgress& p) {
                if (p.phase != *last_phase || p.evaluations % 100 == 0) {
                  *last_phase = std::string(p.phase);
                  std::cerr << fmt::format(
                      "optimize: {} evaluation {}: best speed {}\n", p.phase, p.evaluations,
                      p.feasible_found ? fmt::format("{:.9f} m/s", p.best_objective)
                                       : std::string("(none feasible yet)"));
                }
              };
            }
            const GaitOptimizationSummary s = OptimizeGait(*map, options);
            std::cout << s.FullReport();
            if (!a.json.empty()) WriteFileAtomically(a.json, GaitOptimizationReportJson(*map, s));
            return s.IsSolutionUsable() ? kExitOk : kExitNumericalFailure;
          }};
}

}  // namespace gaitcont::cli
