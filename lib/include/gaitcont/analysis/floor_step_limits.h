// The largest single step down and step up a gait survives: the biggest floor-height change
// of one heel strike (sim/floor_step.h) after which the walker, walking on, comes back to
// within `recovery_tolerance` of the gait's fixed point z* (||z_k - z*||_inf) within
// `recovery_steps` steps. Found by bisection on the height: the largest height recovered
// from, to `height_tolerance`, assuming the heights recovered from form an interval from 0
// (checked at the bracket's ends only; a gait that recovers from larger changes again past
// a failure is not seen). When no height tried is recovered from (the bisection's smallest,
// height_tolerance or less, fails too: an unstable gait, or a recovery_tolerance below the
// accuracy of z*), the direction has no limit: `ok` false and `failure` says why.
#pragma once

#include <string>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

struct FloorStepLimitOptions {
  double max_height = 0.2;           // the bracket's far end, model length unit (0 < h <= 10)
  double height_tolerance = 1e-6;    // bisection's width (1e-12 <= tol < max_height)
  int recovery_steps = 200;          // 1 .. 10^6
  double recovery_tolerance = 1e-6;  // 1e-14 .. 1e-2
  bool IsValid(std::string* why) const;
};

// One direction's limit.
struct FloorStepLimit {
  // Some height tried was recovered from. False: none was, `height` and `recovery_steps`
  // mean nothing (0), `failed_height` is the smallest height tried and `failure` the reason.
  bool ok = false;
  double height = 0.0;         // the largest change recovered from (> 0: its size)
  bool bracketed = false;      // false: max_height itself was recovered from (a lower bound)
  double failed_height = 0.0;  // the smallest change not recovered from (when bracketed)
  std::string failure;         // what happened there: "fall at step 3", "not back in 200 steps"
  int recovery_steps = 0;      // steps to return at `height`
};

struct FloorStepLimits {
  FloorStepLimit down;  // floor lower: h < 0
  FloorStepLimit up;    // floor higher: h > 0
  long walks = 0;
  bool interrupted = false;
  bool ok() const { return down.ok && up.ok; }  // a limit in both directions
};

// Whether the walk after a floor change `h` comes back to z*: the number of steps it took
// (>= 1), or 0 with `failure` saying why not.
int RecoveryAfterFloorStep(const ReturnMap& map, const SectionVector& z_star, double h,
                           const FloorStepLimitOptions& options, std::string* failure);

// Throws std::invalid_argument for bad options or a model without the floor-height hook.
FloorStepLimits LargestFloorSteps(const ReturnMap& map, const SectionVector& z_star,
                                  const FloorStepLimitOptions& options);

}  // namespace gaitcont
