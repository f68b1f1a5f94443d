#include "gaitcont/model/step_outcome.h"

#include <ostream>

namespace gaitcont {

std::ostream& operator<<(std::ostream& os, StepOutcome outcome) { return os << outcome.name(); }

}  // namespace gaitcont
