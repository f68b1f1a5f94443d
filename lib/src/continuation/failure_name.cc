// How the continuation names a failed step (failure_name.h).
#include "failure_name.h"

#include <fmt/format.h>

#include "gaitcont/sim/stance_loop.h"

namespace gaitcont::internal {

StepOutcome NamedOutcome(const StepRecord& r, std::string* message) {
  if (r.outcome == StepOutcome::kIntegratorFailure && r.integration_steps > kMaxIntegrationSteps) {
    *message =
        fmt::format("no heel strike within {} integrator steps (t = {:.6g} s): the gait stalls",
                    kMaxIntegrationSteps, r.duration);
    return StepOutcome::kNoHeelStrike;
  }
  *message = r.message;
  return r.outcome;
}

}  // namespace gaitcont::internal
