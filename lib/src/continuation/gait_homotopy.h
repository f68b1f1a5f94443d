// Internal to the gait finder (continuation/gait_finder.cc): the homotopy from reference
// gaits to the requested parameters (gait_homotopy.cc).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/reference_gait.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont::internal {

using Values = std::vector<std::pair<std::string, double>>;
using Choices = std::vector<std::pair<std::string, std::string>>;

// A reference gait solved at its own parameters.
struct ReferenceSolve {
  bool ok = false;
  SectionVector z;
  std::string message;
  long map_evaluations = 0;
};

// A gait followed along a path of parameter sets (FollowPath).
struct Followed {
  bool ok = false;
  SectionVector z;
  std::string message;  // why not, or the folds passed
  std::string end;      // GaitAttempt::end
  long map_evaluations = 0;
};

// The map's numeric parameters and choices, by name.
Values NumericValues(const ReturnMap& map);
Choices ChoiceValues(const ReturnMap& map);

// The values of `values` for the names of `like` (a reference lists every parameter of the
// model; the target's map may have more, e.g. a decorator's own).
Values Restrict(const Values& values, const Values& like);

// A period-1 gait of `map` (||P(z) - z|| small) is not a period-k gait for k > 1.
bool IsLowerPeriod(const ReturnMap& base, const SectionVector& z);

// The map whose fixed points are the period-k gaits.
std::unique_ptr<ReturnMap> PeriodMap(const ReturnMap& map, int period);

// The reference's fixed point, solved once per process for each model, reference, integrator
// and tolerance (a scan or a study asks for it thousands of times).
ReferenceSolve SolveReference(const ReturnMap& target, const ReferenceGait& ref,
                              const FixedPointOptions& user);

// The continuation in lambda of a homotopy leg from the gait z0.
ContinuationOptions HomotopyOptions(const SectionVector& z0, const GaitFinderOptions& options);

// Follows the gait z0 at the parameters `from` (the target's choices) to the target's
// parameters along `waypoints` (each a full parameter set; the last is the target's).
Followed FollowPath(const ReturnMap& target, const Values& from, const SectionVector& z0,
                    const std::vector<Values>& waypoints, const GaitFinderOptions& options);

// The paths tried from `from` to `to`: the straight line, then one parameter at a time, the
// smallest relative change first.
std::vector<std::vector<Values>> Paths(const Values& from, const Values& to);

}  // namespace gaitcont::internal
