// Private to the gait optimiser (not installed): the words and numbers its messages and
// reports share (gait_optimizer.cc, gait_optimizer_report.cc).
#pragma once

#include <string>
#include <vector>

#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont::internal {

// The objective as a person reads it: "fastest stable gait", ...
std::string ObjectiveTitle(GaitObjective objective);
// "psi = 0.1, R = 0.3".
std::string PointText(const std::vector<OptimizationVariable>& vars, const std::vector<double>& x);
// The multipliers of a gait, "+0.5, -0.1+0.2i"; "(not available)" without them.
std::string MultipliersLine(const GaitResult& g);

}  // namespace gaitcont::internal
