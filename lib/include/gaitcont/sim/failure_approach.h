// Watches one failure function over the accepted steps of a stance for the approach to a
// zero that the integrator would only crawl to: a vector field singular at the failure's zero
// (the seed's UVPDW law at thetadot_H = 0) makes the stance stiff or collapses the step size
// next to it, and the zero is then reached (or the step size underflows) only after tens of
// thousands of right-hand sides. The stance loop (sim/stance_loop.h) ends such a step early
// with the failure's own outcome.
//
// Model-agnostic: it sees only the failure values at the ends of accepted steps. In the small
// regime (the value below kSmall of its largest over the stance) it records where it entered
// that regime and the steps at which the running minimum halves from there, and it
// anticipates the zero on kHalvings successive halvings that show one of two approaches:
//  - a stiff crawl: each halving after the first takes at least kCrawlSteps accepted steps
//    (the step size has collapsed against the failure's own time scale) and the rate of fall
//    does not slow down (each halving's mean slope at least kSteadyRatio of the previous
//    one): the value heads for 0 linearly in time (the step size shrinking with it) or faster;
//  - a collapse: the rate of fall grows by at least kCollapseRatio per halving (a linear
//    approach keeps it, a decay towards a positive value or towards 0 asymptotically halves
//    it, the square-root approach of a 1/f vector field doubles it).
// A value that levels off, turns round, or decays exponentially never shows either and is
// left to the integrator. Measured on 186,200 seed-walker steps (psi x R x start grid, the
// benchmarks' tolerances, docs/performance.md): no step that struck the ground or ran to the
// time limit was ended early.
#pragma once

#include <algorithm>
#include <array>
#include <limits>

namespace gaitcont::internal {

class FailureApproach {
 public:
  // Below this fraction of its largest value over the stance, a failure value is small.
  static constexpr double kSmall = 1e-2;
  // Successive halvings of the running minimum that must show the approach.
  static constexpr int kHalvings = 2;
  static constexpr long kCrawlSteps = 20;
  static constexpr double kSteadyRatio = 0.8;
  static constexpr double kCollapseRatio = 1.5;

  // The value at the stance's start.
  void Start(double f0) {
    f_max_ = f0;
    n_ = 0;
  }

  // The value f at the end of accepted step `step` (at time t); true when its zero is
  // anticipated.
  bool Update(double t, double f, long step) {
    f_max_ = std::max(f_max_, f);
    if (!(f > 0.0) || f > kSmall * f_max_) {
      n_ = 0;
      return false;
    }
    // (Re)start the record on entering the small regime or after a clear rise.
    if (n_ == 0 || f > 2.0 * f_min_) {
      n_ = 1;
      mark_[0] = {t, f, step};
      f_min_ = f;
      return false;
    }
    f_min_ = std::min(f_min_, f);
    if (f_min_ > 0.5 * mark_[n_ - 1].f) return false;
    if (n_ == kMarks) {
      std::copy(mark_.begin() + 1, mark_.end(), mark_.begin());
      --n_;
    }
    mark_[n_++] = {t, f_min_, step};
    if (n_ < kMarks) return false;
    bool crawl = true, collapse = true;
    for (int j = 1; j + 1 < kMarks; ++j) {
      const double s1 = Slope(mark_[j - 1], mark_[j]);
      const double s2 = Slope(mark_[j], mark_[j + 1]);
      if (!(s2 >= kSteadyRatio * s1) || mark_[j + 1].step - mark_[j].step < kCrawlSteps) {
        crawl = false;
      }
      if (!(s2 >= kCollapseRatio * s1)) collapse = false;
    }
    return crawl || collapse;
  }

 private:
  static constexpr int kMarks = kHalvings + 1;
  struct Mark {
    double t = 0.0;
    double f = 0.0;
    long step = 0;
  };
  static double Slope(const Mark& a, const Mark& b) { return (a.f - b.f) / (b.t - a.t); }

  double f_max_ = 0.0;
  double f_min_ = std::numeric_limits<double>::infinity();
  int n_ = 0;
  std::array<Mark, kMarks> mark_{};
};

}  // namespace gaitcont::internal
