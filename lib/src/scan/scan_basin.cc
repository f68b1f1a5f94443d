// A basin scan's cell: the walk from a section point to the gait (ScanSetup::WalkBasinPoint).
#include <cmath>
#include <string>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/scan/scan_setup.h"

namespace gaitcont {

ScanPoint ScanSetup::WalkBasinPoint(const ReturnMap& work, long index, bool* interrupted) const {
  ScanPoint p;
  p.index = index;
  p.coordinates = grid().Point(index);
  SectionVector z = z_star_;
  for (std::size_t k = 0; k < section_axis_.size(); ++k) z[section_axis_[k]] = p.coordinates[k];
  p.distance = (z - z_star_).lpNorm<Eigen::Infinity>();
  if (p.distance < options_.tolerance) {
    p.steps = 0;
    return p;
  }
  // Step by step rather than poincare/walk.h's Walk: the walk ends as soon as it arrives,
  // which Walk (a fixed number of steps) cannot tell.
  for (int k = 1; k <= options_.max_steps; ++k) {
    const StepRecord r = work.Evaluate(z);
    if (r.outcome == StepOutcome::kInterrupted || InterruptRequested()) {
      *interrupted = true;
      return p;
    }
    if (!r.ok()) {
      p.status = std::string(ToString(r.outcome));
      p.steps = k;  // the step that failed (not reported: the row's steps field is empty)
      return p;
    }
    z = r.z_next;
    p.distance = (z - z_star_).lpNorm<Eigen::Infinity>();
    if (!std::isfinite(p.distance)) {
      p.status = "non_finite";
      return p;
    }
    if (p.distance < options_.tolerance) {
      p.steps = k;
      return p;
    }
  }
  p.status = "not_converged";
  return p;
}

}  // namespace gaitcont
