// Reports of gaits and walks as text a person reads. The JSON a program parses is written by
// io/json.h from the same results.
#pragma once

#include <string>

#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/walk.h"

namespace gaitcont {

// How a gait was computed, as echoed by its reports (text and JSON).
struct GaitRunInfo {
  std::string solver;   // "newton" / "ceres"
  std::string floquet;  // "fd" / "exact" / "both"
};

std::string GaitReportText(const ReturnMap& map, const GaitResult& gait, const GaitRunInfo& info);

std::string WalkReportText(const ReturnMap& map, const WalkResult& walk);

// "name = value unit" lines of the map's parameters.
std::string ParametersText(const ReturnMap& map);

}  // namespace gaitcont
