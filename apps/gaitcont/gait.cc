// gaitcont gait: the periodic gait, its figures and Floquet multipliers.
#include <fmt/format.h>

#include <iostream>

#include "common.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/io/json.h"
#include "gaitcont/io/report.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/walk.h"

namespace gaitcont::cli {

Command AddGaitCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string guess, solver = "newton", floquet = "both", json, trajectory;
    double sample_dt = 0.005;
    int period = 1;
    bool all_gaits = false;
    std::string strategies = "guess,homotopy,warmup,multistart";
  };
  auto args = std::make_shared<Args>();
  auto* sub =
      app.add_subcommand("gait", "Find the periodic gait, its figures and Floquet multipliers");
  args->model.Add(sub);
  sub->add_option("--guess", args->guess,
                  "Initial guess of the fixed point (torso_biped: TH1,DTH1,DTH2), tried first")
      ->check(SectionStateText());
  sub->add_option("--period", args->period,
                  "Steps per period: 2 (or k <= 8) finds period-k gaits, fixed points of the "
                  "k-th iterate of the map")
      ->capture_default_str();
  sub->add_flag("--all-gaits", args->all_gaits,
                "Try every strategy and report every distinct gait found (the first stays the "
                "result)");
  sub->add_option("--strategies", args->strategies,
                  "Gait search strategies, tried in this order (a subset of guess, homotopy, "
                  "warmup, multistart)")
      ->capture_default_str();
  sub->add_option("--solver", args->solver, "Fixed-point solver: newton or ceres")
      ->capture_default_str();
  sub->add_option("--floquet", args->floquet,
                  "Multipliers by fd (finite differences), exact (variational equations), or both")
      ->capture_default_str();
  sub->add_option("--json", args->json, "Write the result as JSON");
  sub->add_option("--trajectory", args->trajectory, "Write one step of the periodic gait as CSV");
  sub->add_option("--sample-dt", args->sample_dt, "Sampling interval of --trajectory (s)")
      ->capture_default_str();
  sub->footer("Exit status: 0 a gait was found, 3 none (the reason printed), 2 bad input.");
  return {sub, [args, sub]() {
            const Args& a = *args;
            CheckFiles(*sub, {{"--json", a.json, FileUse::kOutput},
                              {"--trajectory", a.trajectory, FileUse::kOutput},
                              {"--params", a.model.params_file, FileUse::kInput}});
            if (a.floquet != "fd" && a.floquet != "exact" && a.floquet != "both") {
              throw std::invalid_argument(
                  fmt::format("--floquet: '{}' is not allowed: one of fd, exact, both", a.floquet));
            }
            auto map = a.model.Build();
            GaitFinderOptions fo;
            GaitOptions& go = fo.gait;
            go.fixed_point.solver =
                WithFlag("--solver", [&] { return FixedPointSolverTypeFromString(a.solver); });
            if (!a.guess.empty())
              go.fixed_point.initial_guess = ParseSection(a.guess, *map, "--guess");
            go.floquet_fd = a.floquet != "exact";
            go.floquet_exact = a.floquet != "fd";
            if (a.period < 1 || a.period > 8) {
              throw std::invalid_argument(
                  fmt::format("--period: {} is out of range: allowed 1..8", a.period));
            }
            fo.period = a.period;
            fo.all_gaits = a.all_gaits;
            SetStrategies(a.strategies, &fo);
            WalkOptions wo;
            wo.steps = 1;
            wo.sample_dt = a.sample_dt;
            std::string why;
            if (!wo.IsValid(&why))
              throw std::invalid_argument(NameOption(why, {{"sample_dt", "--sample-dt"}}));
            const GaitResult g = FindGait(*map, fo);
            const GaitRunInfo info{a.solver, a.floquet};
            std::cout << GaitReportText(*map, g, info);
            if (!a.json.empty()) WriteFileAtomically(a.json, GaitReportJson(*map, g, info));
            if (!a.trajectory.empty() && g.converged) {
              CsvTrajectory csv;
              const TrajectorySink sink = csv.Sink(*map);
              wo.steps = g.period;
              (void)Walk(*map, g.fixed_point.z, wo, &sink);
              WriteFileAtomically(a.trajectory, csv.text);
            }
            return g.converged ? kExitOk : kExitNumericalFailure;
          }};
}

}  // namespace gaitcont::cli
