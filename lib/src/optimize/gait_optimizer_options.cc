// The options of the gait optimiser (optimize/gait_optimizer.h): the objectives' names, the
// default gait solver, the check of the options, and the variables from the model's.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont {

std::string_view ToString(GaitObjective objective) {
  switch (objective) {
    case GaitObjective::kSpeed:
      return "speed";
    case GaitObjective::kStabilityMargin:
      return "stability_margin";
    case GaitObjective::kSpecificResistance:
      return "specific_resistance";
  }
  return "unknown";
}

GaitObjective GaitObjectiveFromString(std::string_view name) {
  for (GaitObjective o : {GaitObjective::kSpeed, GaitObjective::kStabilityMargin,
                          GaitObjective::kSpecificResistance}) {
    if (name == ToString(o)) return o;
  }
  throw std::invalid_argument(fmt::format(
      "objective '{}' is not allowed: one of speed, stability_margin, specific_resistance", name));
}

FixedPointOptions GaitOptimizationOptions::DefaultGaitSolver() {
  FixedPointOptions o;
  o.solver = FixedPointSolverType::kNewton;
  o.jacobian = JacobianMethod::kFiniteDifference;
  return o;
}

bool GaitOptimizationOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (objective == GaitObjective::kSpecificResistance &&
      !(std::isfinite(target_speed) && target_speed > 0.0))
    return fail(fmt::format(
        "target_speed = {} is out of range: the specific_resistance objective needs a finite "
        "target speed > 0 (m/s)",
        FormatDouble(target_speed)));
  if (!(std::isfinite(speed_tolerance) && speed_tolerance > 0.0))
    return fail(
        fmt::format("speed_tolerance = {} is out of range: allowed a finite number > 0 (m/s)",
                    FormatDouble(speed_tolerance)));
  if (!(margin >= 0.0 && margin < 1.0))
    return fail(
        fmt::format("margin = {} is out of range: allowed 0 <= margin < 1", FormatDouble(margin)));
  if (min_monitor &&
      (std::isnan(*min_monitor) || *min_monitor == std::numeric_limits<double>::infinity()))
    return fail(fmt::format(
        "min_monitor = {} is out of range: allowed a finite number (or -inf: no constraint)",
        FormatDouble(*min_monitor)));
  if (cache_size < 1 || cache_size > 100000)
    return fail(fmt::format("cache_size = {} is out of range: allowed 1..100000", cache_size));
  std::string inner;
  if (!optimizer.IsValid(&inner)) return fail("optimizer." + inner);
  if (!gait_solver.IsValid(&inner)) return fail("gait_solver." + inner);
  return true;
}

std::vector<OptimizationVariable> DesignVariablesOf(const ReturnMap& map) {
  std::vector<OptimizationVariable> out;
  for (const DesignVariable& v : map.design_variables()) {
    out.push_back({std::string(v.name), v.lower, v.upper});
  }
  return out;
}

std::vector<OptimizationVariable> ResolveVariables(const ReturnMap& map,
                                                   const std::vector<std::string>& names_given,
                                                   const std::vector<OptimizationVariable>& bounds,
                                                   std::string_view names_field,
                                                   std::string_view bounds_field) {
  const auto defaults = DesignVariablesOf(map);
  std::vector<std::string> names = names_given;
  if (names.empty()) {
    if (defaults.empty()) {
      throw std::invalid_argument(
          fmt::format("{}: none given, and {} proposes no design variables: name them with bounds",
                      names_field, map.model_name()));
    }
    for (const auto& d : defaults) names.push_back(d.name);
  }
  for (const auto& b : bounds) {
    if (std::find(names.begin(), names.end(), b.name) == names.end()) {
      throw std::invalid_argument(fmt::format("{}: '{}' is not among the optimised variables ({})",
                                              bounds_field, b.name, fmt::join(names, ", ")));
    }
  }
  std::vector<OptimizationVariable> vars;
  for (const auto& name : names) {
    auto given = std::find_if(bounds.begin(), bounds.end(),
                              [&](const OptimizationVariable& b) { return b.name == name; });
    if (given != bounds.end()) {
      vars.push_back(*given);
      continue;
    }
    auto def = std::find_if(defaults.begin(), defaults.end(),
                            [&](const OptimizationVariable& b) { return b.name == name; });
    if (def == defaults.end()) {
      std::vector<std::string> known;
      for (const auto& d : defaults) known.push_back(d.name);
      throw std::invalid_argument(
          fmt::format("{}: no bounds for '{}': give them as {}=LOWER:UPPER ({} proposes bounds {})",
                      bounds_field, name, name, map.model_name(),
                      known.empty() ? "for none of its parameters"
                                    : "only for " + fmt::format("{}", fmt::join(known, ", "))));
    }
    vars.push_back(*def);
  }
  return vars;
}

}  // namespace gaitcont
