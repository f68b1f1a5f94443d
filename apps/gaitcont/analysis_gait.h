// The gait the analysis commands (sensitivity, floor-steps) start from: found from the
// parameters alone by the gait finder, as `gaitcont gait` finds it.
#pragma once

#include <string>

#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont::cli {

// The gait of `map` (the --guess first when given). When none is found, prints why on
// stdout, prefixed with `command`, and returns a result with converged = false.
GaitResult FindAnalysisGait(const ReturnMap& map, const std::string& guess, const char* command);

}  // namespace gaitcont::cli
