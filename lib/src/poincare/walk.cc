#include "gaitcont/poincare/walk.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace gaitcont {

bool WalkOptions::IsValid(std::string* why) const {
  if (steps < 1 || steps > 100000) {
    if (why) *why = fmt::format("steps = {} is out of range: allowed 1 <= steps <= 100000", steps);
    return false;
  }
  if (!(std::isfinite(sample_dt) && sample_dt >= 1e-6 && sample_dt <= 10.0)) {
    if (why)
      *why = fmt::format("sample_dt = {} is out of range: allowed 1e-6 <= dt <= 10", sample_dt);
    return false;
  }
  return true;
}

std::optional<TrajectoryRows> TrajectoryBeyondLimit(const ReturnMap& map, const SectionVector& z0,
                                                    const WalkOptions& options) {
  const double steps = static_cast<double>(options.steps);
  if (steps * map.integrator().max_time / options.sample_dt <= kMaxTrajectoryRows) {
    return std::nullopt;
  }
  WalkOptions one = options;
  one.steps = 1;
  const WalkResult first = Walk(map, z0, one);
  TrajectoryRows r;
  r.step_duration = first.steps.empty() ? 0.0 : first.steps.front().duration;
  r.rows = steps * r.step_duration / options.sample_dt;
  if (!(r.rows > kMaxTrajectoryRows)) return std::nullopt;
  return r;
}

WalkResult Walk(const ReturnMap& map, const SectionVector& z0, const WalkOptions& options,
                const TrajectorySink* sink) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("walk options: " + why);
  WalkResult out;
  StateVector x = map.Embed(z0);
  double t_offset = 0.0, x_offset = 0.0;
  for (int k = 0; k < options.steps; ++k) {
    StepRecord r;
    if (sink != nullptr) {
      r = map.SampleStep(x, t_offset, x_offset, options.sample_dt, *sink);
    } else {
      StepExtras extras;
      extras.track_invariant = true;
      extras.refine_monitor_min = true;
      r = map.Evaluate(map.Project(x), extras);
    }
    out.total_time += r.duration;
    out.steps.push_back(r);
    if (!r.ok()) return out;
    // The configuration is continuous through the impact; the stance frame's origin moves
    // to the new contact point, so the forward position keeps its absolute value.
    x_offset += map.ProgressCoordinate(r.x_minus) - map.ProgressCoordinate(r.x_plus);
    t_offset += r.duration;
    x = r.x_plus;
  }
  out.completed = true;
  return out;
}

}  // namespace gaitcont
