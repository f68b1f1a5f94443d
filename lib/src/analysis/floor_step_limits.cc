#include "gaitcont/analysis/floor_step_limits.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "gaitcont/analysis/disturbance.h"
#include "gaitcont/common/interrupt.h"

namespace gaitcont {

bool FloorStepLimitOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string text) {
    if (why) *why = std::move(text);
    return false;
  };
  if (!(std::isfinite(max_height) && max_height > 0.0 && max_height <= 10.0)) {
    return fail(
        fmt::format("max_height = {} is out of range: allowed 0 < max_height <= 10", max_height));
  }
  if (!(std::isfinite(height_tolerance) && height_tolerance >= 1e-12 &&
        height_tolerance < max_height)) {
    return fail(fmt::format(
        "height_tolerance = {} is out of range: allowed 1e-12 <= height_tolerance < max_height",
        height_tolerance));
  }
  if (recovery_steps < 1 || recovery_steps > 1000000) {
    return fail(
        fmt::format("recovery_steps = {} is out of range: allowed 1 .. 1000000", recovery_steps));
  }
  if (!(std::isfinite(recovery_tolerance) && recovery_tolerance >= 1e-14 &&
        recovery_tolerance <= 1e-2)) {
    return fail(fmt::format("recovery_tolerance = {} is out of range: allowed 1e-14 .. 1e-2",
                            recovery_tolerance));
  }
  return true;
}

int RecoveryAfterFloorStep(const ReturnMap& map, const SectionVector& z_star, double h,
                           const FloorStepLimitOptions& options, std::string* failure) {
  Disturbance floor;
  floor.kind = Disturbance::Kind::kFloor;
  floor.name = "floor";
  // Step 0 is the disturbed one; the walk is back on the section after step 1.
  const std::vector<StepRecord> walk =
      DisturbedWalk(map, z_star, floor, h, options.recovery_steps + 1);
  for (std::size_t k = 1; k < walk.size(); ++k) {
    const StepRecord& r = walk[k];
    if (!r.ok()) break;
    if ((r.z_next - z_star).cwiseAbs().maxCoeff() <= options.recovery_tolerance) {
      return static_cast<int>(k);
    }
  }
  const StepRecord& last = walk.back();
  if (failure != nullptr) {
    *failure = last.ok() ? fmt::format("not back within {} of z* in {} steps",
                                       options.recovery_tolerance, options.recovery_steps)
                         : fmt::format("{} at step {}", ToString(last.outcome), walk.size() - 1);
  }
  return 0;
}

namespace {

FloorStepLimit Limit(const ReturnMap& map, const SectionVector& z_star, double sign,
                     const FloorStepLimitOptions& o, long* walks) {
  FloorStepLimit lim;
  std::string failure;
  ++*walks;
  const int at_max = RecoveryAfterFloorStep(map, z_star, sign * o.max_height, o, &failure);
  if (at_max > 0) {
    lim.ok = true;
    lim.height = o.max_height;
    lim.recovery_steps = at_max;
    return lim;
  }
  lim.bracketed = true;
  double lo = 0.0, hi = o.max_height;
  std::string hi_failure = failure;
  int lo_steps = 0;
  while (hi - lo > o.height_tolerance && !InterruptRequested()) {
    const double mid = 0.5 * (lo + hi);
    ++*walks;
    const int s = RecoveryAfterFloorStep(map, z_star, sign * mid, o, &failure);
    if (s > 0) {
      lo = mid;
      lo_steps = s;
    } else {
      hi = mid;
      hi_failure = failure;
    }
  }
  lim.failed_height = hi;
  lim.failure = hi_failure;
  if (lo_steps > 0) {
    lim.ok = true;
    lim.height = lo;
    lim.recovery_steps = lo_steps;
    return lim;
  }
  // lo is still the bracket's start, 0, which was never walked: no height tried was
  // recovered from, down to hi <= height_tolerance. Whether the undisturbed walk from z*
  // comes back tells an unstable or inaccurate z* from a gait that fails at any step.
  if (InterruptRequested()) return lim;
  std::string undisturbed;
  ++*walks;
  if (RecoveryAfterFloorStep(map, z_star, 0.0, o, &undisturbed) == 0) {
    lim.failure = fmt::format(
        "no height recovered from, and the undisturbed walk from z* fails too ({}): z* is "
        "not a fixed point to within recovery_tolerance = {}, or not a stable one",
        undisturbed, o.recovery_tolerance);
  } else {
    lim.failure = fmt::format("no height recovered from: the smallest tried, {:.6g}, fails: {}", hi,
                              hi_failure);
  }
  return lim;
}

}  // namespace

FloorStepLimits LargestFloorSteps(const ReturnMap& map, const SectionVector& z_star,
                                  const FloorStepLimitOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("floor steps: " + why);
  if (!map.has_floor_height()) {
    throw std::invalid_argument(
        fmt::format("model {} declares no floor-height hook (SwingFootHeight): floor steps are not "
                    "available for it",
                    map.model_name()));
  }
  if (z_star.size() != map.dim() || !z_star.allFinite()) {
    throw std::invalid_argument(
        fmt::format("fixed point: {} finite numbers are needed", map.dim()));
  }
  FloorStepLimits out;
  out.down = Limit(map, z_star, -1.0, options, &out.walks);
  out.up = Limit(map, z_star, +1.0, options, &out.walks);
  out.interrupted = InterruptRequested();
  return out;
}

}  // namespace gaitcont
