// Private to the continuation (not installed): how a branch or a curve names a failed step.
#pragma once

#include <string>

#include "gaitcont/model/step_outcome.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont::internal {

// The outcome and message of a failed step as the continuation names it: an integrator that
// ran out of steps before the heel strike is the same stall as a step that does not strike
// within the time limit (the gait slows down without bound), so both are kNoHeelStrike; any
// other outcome and message as the record has them.
StepOutcome NamedOutcome(const StepRecord& record, std::string* message);

}  // namespace gaitcont::internal
