// gaitcont floor-steps: the largest single step down and step up the gait survives.
#include <fmt/format.h>

#include <iostream>

#include "analysis_gait.h"
#include "common.h"
#include "gaitcont/analysis/floor_step_limits.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/analysis_output.h"
#include "gaitcont/version.h"

namespace gaitcont::cli {
namespace {

std::string Line(const char* what, const FloorStepLimit& l, const FloorStepLimitOptions& o) {
  if (!l.ok) return fmt::format("{:<10} no limit: {}\n", what, l.failure);
  if (!l.bracketed) {
    return fmt::format(
        "{:<10} at least {:.6g} (recovered from --max-height itself, in {} "
        "steps)\n",
        what, l.height, l.recovery_steps);
  }
  return fmt::format("{:<10} {:.6g} (back within {:g} of z* in {} steps); {:.6g} fails: {}\n", what,
                     l.height, o.recovery_tolerance, l.recovery_steps, l.failed_height, l.failure);
}

}  // namespace

Command AddFloorStepsCommand(CLI::App& app) {
  struct Args {
    ModelOptions model;
    std::string guess, json;
    FloorStepLimitOptions o;
  };
  auto args = std::make_shared<Args>();
  auto* sub =
      app.add_subcommand("floor-steps",
                         "The largest single step down and step up of the floor the gait recovers "
                         "from (bisection over simulated walks)");
  args->model.Add(sub);
  sub->add_option("--guess", args->guess, "Initial guess of the fixed point, tried first")
      ->check(SectionStateText());
  sub->add_option("--max-height", args->o.max_height, "Largest height tried (model length unit)")
      ->capture_default_str();
  sub->add_option("--tolerance", args->o.height_tolerance, "Bisection's final width")
      ->capture_default_str();
  sub->add_option("--recovery-steps", args->o.recovery_steps,
                  "Steps allowed to come back to the gait")
      ->capture_default_str()
      ->check(IntegerIn(1, 1000000));
  sub->add_option("--recovery-tolerance", args->o.recovery_tolerance,
                  "Back at the gait: ||z_k - z*||_inf below this")
      ->capture_default_str();
  sub->add_option("--json", args->json, "Write the result as JSON");
  sub->footer(
      "A floor-height change needs the model's floor-height hook (torso_biped, kneed_walker\n"
      "and rimless_wheel have it). Exit status: 0 both limits, 3 no gait, an unstable gait\n"
      "(nothing measured) or a direction without a limit (no height tried was recovered\n"
      "from: the reason printed), 2 bad input.");
  return {sub, [args, sub]() {
            const Args& a = *args;
            CheckFiles(*sub, {{"--json", a.json, FileUse::kOutput},
                              {"--params", a.model.params_file, FileUse::kInput}});
            auto map = a.model.Build();
            std::string why;
            if (!a.o.IsValid(&why)) {
              throw std::invalid_argument(
                  NameOption(why, {{"max_height", "--max-height"},
                                   {"height_tolerance", "--tolerance"},
                                   {"recovery_tolerance", "--recovery-tolerance"}}));
            }
            if (!map->has_floor_height()) {
              throw std::invalid_argument(fmt::format(
                  "--model: {} declares no floor-height hook (SwingFootHeight): floor steps "
                  "are not available for it",
                  map->model_name()));
            }
            const GaitResult g = FindAnalysisGait(*map, a.guess, "floor-steps");
            if (!g.converged) return kExitNumericalFailure;
            if (!g.stable()) {
              // A disturbance of an unstable gait grows: no height is recovered from.
              const FloquetResult* f = g.floquet();
              std::cout << (f != nullptr && f->ok
                                ? fmt::format("floor-steps: the gait is not stable (max "
                                              "|multiplier| = {:.9g}): a walk disturbed from it "
                                              "does not come back, no floor-step limits\n",
                                              f->max_abs)
                                : fmt::format("floor-steps: the gait's multipliers are not "
                                              "known ({}): no floor-step limits\n",
                                              f != nullptr ? f->message : "not computed"));
              return kExitNumericalFailure;
            }
            const FloorStepLimits l = LargestFloorSteps(*map, g.fixed_point.z, a.o);
            ThrowIfInterrupted();
            std::cout << fmt::format(
                "gaitcont {} — largest floor-height changes survived by model {}\n\n",
                GAITCONT_VERSION, map->model_name());
            std::cout << Line("step down", l.down, a.o) << Line("step up", l.up, a.o);
            std::cout << fmt::format("({} walks of up to {} steps)\n", l.walks,
                                     a.o.recovery_steps + 1);
            if (!a.json.empty()) {
              WriteFileAtomically(a.json, FloorStepsJson(*map, g.fixed_point.z, a.o, l));
            }
            return l.ok() ? kExitOk : kExitNumericalFailure;
          }};
}

}  // namespace gaitcont::cli
