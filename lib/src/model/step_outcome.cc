#include "gaitcont/model/step_outcome.h"

namespace gaitcont {

std::string_view ToString(StepOutcome outcome) {
  switch (outcome) {
    case StepOutcome::kHeelStrike:
      return "heel_strike";
    case StepOutcome::kControllerSingularity:
      return "singularity";
    case StepOutcome::kFall:
      return "fall";
    case StepOutcome::kNoHeelStrike:
      return "no_heel_strike";
    case StepOutcome::kNonFinite:
      return "non_finite";
    case StepOutcome::kIntegratorFailure:
      return "integrator_failure";
    case StepOutcome::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

}  // namespace gaitcont
