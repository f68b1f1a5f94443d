// The command-line forms of grids, name lists and bounds, parsed into the core's types.
// Every parser throws std::invalid_argument starting with `field` (the flag or argument the
// text came from) and naming the bad part and what is allowed.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/optimize/gait_optimizer.h"
#include "gaitcont/scan/grid.h"

namespace gaitcont {

// Parses `NAME=LO:HI:N[,NAME=LO:HI:N...]`. Throws std::invalid_argument starting with
// `field` and naming the bad part, its value and what is allowed: malformed item, empty or
// repeated name, non-finite LO or HI, N not an integer in 1..100000, LO > HI (or LO == HI)
// with N > 1, more than 6 axes or more than 1e8 points.
Grid ParseGrid(std::string_view spec, std::string_view field = "--grid");

// Command-line forms. "psi,R" -> {"psi", "R"}: names separated by commas, none empty, none
// repeated. Throws std::invalid_argument naming `field`.
std::vector<std::string> ParseNameList(std::string_view text, std::string_view field);
// "psi=-0.3:0.3,R=0:0.5" -> bounds by name. Throws std::invalid_argument naming `field`.
std::vector<OptimizationVariable> ParseBounds(std::string_view text, std::string_view field);
}  // namespace gaitcont
