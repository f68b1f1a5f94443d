// Walking several steps in a row through a return map, with the trajectory sampled on a grid.
#pragma once

#include <optional>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

struct WalkOptions {
  int steps = 10;           // steps to walk (1 .. 100000)
  double sample_dt = 0.01;  // trajectory sampling interval (model time unit), when sampled
  bool IsValid(std::string* why) const;
};

struct WalkResult {
  std::vector<StepRecord> steps;  // the completed steps, then the failed one if any
  bool completed = false;         // all requested steps ended in a heel strike
  double total_time = 0.0;
};

// Walks from section state z0. `sink` (may be null) receives the trajectory rows, time
// continuous across steps and the forward position absolute (model's trajectory_columns()).
WalkResult Walk(const ReturnMap& map, const SectionVector& z0, const WalkOptions& options,
                const TrajectorySink* sink = nullptr);

// The most trajectory rows a sampled walk is allowed (`simulate --csv` and gaitcont.simulate:
// about 2.7 GB of CSV, 1 GB in memory for the seed walker).
inline constexpr double kMaxTrajectoryRows = 1e7;

// The rows a walk of `options` from z0 would sample, from its first step's duration (walked
// once to find it), when they exceed kMaxTrajectoryRows; nullopt when they do not, and
// without walking when even steps x the step-time limit / sample_dt stays within it.
struct TrajectoryRows {
  double rows = 0.0;
  double step_duration = 0.0;
};
std::optional<TrajectoryRows> TrajectoryBeyondLimit(const ReturnMap& map, const SectionVector& z0,
                                                    const WalkOptions& options);

}  // namespace gaitcont
