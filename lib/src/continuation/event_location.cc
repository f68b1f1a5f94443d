// Events along a branch: sign changes of the test functions (fold, period doubling,
// Neimark-Sacker; continuation/bifurcation.h) between accepted points, located by the
// Illinois variant of regula falsi on the arclength of the step, each trial point corrected
// onto the branch; and the physical ends of a branch, where the step starts to fail (controller
// singularity, fall, no heel strike), located by bisection between the last good point and
// the failing one, or by extrapolation where the heel strike turns tangential (grazing).
#include "continuer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitcont/continuation/grazing.h"

namespace gaitcont::internal {

namespace {

// A Neimark-Sacker point has a complex pair on the unit circle; the location leaves the
// modulus within about the test function's slope times the bracket of 1e-10 of 1.
constexpr double kNeimarkSackerModulusTolerance = 1e-4;

bool SignChange(double a, double b) { return (a < 0 && b >= 0) || (a >= 0 && b < 0); }

}  // namespace

// Detects and locates the events between base and next (at distance s_next), in the
// order met; true when one of them is in stop_at and ended the leg.
bool Continuer::HandleEvents(const Point& base, const Point& next, double s_next, Leg* leg) {
  if (!o_.detect_bifurcations) return false;
  std::vector<BranchEvent> found;
  for (int k = 0; k < kTests; ++k) {
    if (SignChange(base.tests[k], next.tests[k])) {
      BranchEvent e;
      if (Locate(base, next, s_next, k, &e)) found.push_back(std::move(e));
    }
  }
  std::sort(found.begin(), found.end(), [](const BranchEvent& a, const BranchEvent& b) {
    return std::abs(a.arclength) < std::abs(b.arclength);
  });
  const int position = static_cast<int>(leg->points.size()) + 1;
  for (auto& e : found) {
    const bool stop = std::find(o_.stop_at.begin(), o_.stop_at.end(), e.type) != o_.stop_at.end();
    leg->events.push_back({e, position});
    if (stop) {
      BranchEvent end = std::move(e);
      const BranchEventType type = end.type;
      end.type = BranchEventType::kEnd;
      end.termination = BranchTermination::kStopEvent;
      end.message = fmt::format("stopped at the {} (stop_at)", ToString(type));
      leg->termination = BranchTermination::kStopEvent;
      leg->message = fmt::format("stopped at the {} at {} = {}", ToString(type), o_.parameter,
                                 FormatDouble(end.parameter));
      leg->events.push_back({std::move(end), position});
      return true;
    }
  }
  return false;
}

BranchEvent Continuer::EventAt(BranchEventType type, const Point& pt) {
  BranchEvent e;
  e.type = type;
  e.parameter = pt.p;
  e.z = pt.y.head(n_);
  e.figures = Figures(pt);
  e.multipliers = pt.multipliers;
  e.stable = !pt.multipliers.empty() && pt.multipliers.front().abs < 1.0;
  e.critical = CriticalMultiplier(type, pt.multipliers);
  e.arclength = pt.arclength;
  return e;
}

// Locates the zero of test k between base (s = 0) and next (s = s1) by the Illinois
// method on s; false when the sign change is not an event of that kind.
bool Continuer::Locate(const Point& base, const Point& next, double s1, int k, BranchEvent* out) {
  double a = 0.0, b = s1, ga = base.tests[k], gb = next.tests[k];
  Point best = std::abs(ga) < std::abs(gb) ? base : next;
  int side = 0;
  const double tol = o_.event_tolerance;
  int iterations = 0;
  for (; iterations < 60 && std::abs(b - a) * sigma_ > tol && ga != 0 && gb != 0; ++iterations) {
    double s = (a * gb - b * ga) / (gb - ga);
    if (!(s > a && s < b)) s = 0.5 * (a + b);
    Point pt;
    Failure f;
    if (!PointAt(base, s, &pt, &f)) {
      s = 0.5 * (a + b);
      if (!PointAt(base, s, &pt, &f)) break;
    }
    const double g = pt.tests[k];
    if (std::abs(g) <= std::abs(best.tests[k])) best = pt;
    if ((g < 0) == (gb < 0)) {
      b = s;
      gb = g;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = s;
      ga = g;
      if (side == +1) gb *= 0.5;
      side = +1;
    }
  }
  const BranchEventType type = kTestTypes[k];
  BranchEvent e = EventAt(type, best);
  e.test_value = best.tests[k];
  // The parameter is within the bracket of s (|dp/ds| <= 1 in the metric); at a fold the
  // parameter's error is of second order in it.
  e.bracket = (ga == 0 || gb == 0) ? 0.0 : std::abs(b - a) * sigma_;
  e.located = e.bracket <= tol;
  if (!e.located) {
    e.message =
        fmt::format("not located: bracket {:.2e} after {} iterations", e.bracket, iterations);
  }
  if (type == BranchEventType::kNeimarkSacker) {
    // A neutral saddle (two real multipliers with product 1) also changes this sign.
    if (!(e.critical.im > 0.0 && std::abs(e.critical.abs - 1.0) < kNeimarkSackerModulusTolerance)) {
      return false;
    }
  }
  *out = std::move(e);
  return true;
}

// A failing step at distance h from base: bisection with a moving base (each success
// becomes the base, so a failure is always a short, accurate predictor away from a point on
// the branch), then a verification step well beyond the located boundary. When that step
// succeeds the first failure came from the predictor, not from the branch: not ended, and
// `last` is the verification point.
Continuer::Boundary Continuer::LocateBoundary(const Point& base, double h, const Failure& failure) {
  Boundary b;
  b.last = base;
  b.failure = failure;
  double d = h;
  const double tol = o_.end_tolerance > 0 ? o_.end_tolerance : o_.event_tolerance;
  while (d * sigma_ > tol) {
    const double half = 0.5 * d;
    Point pt;
    Failure f;
    if (PointAt(b.last, half, &pt, &f)) {
      b.last = std::move(pt);
      b.moved = true;
      d -= half;
    } else {
      d = half;
      b.failure = f;
    }
  }
  Point pt;
  Failure f;
  const double probe = 4.0 * std::max(d, tol / sigma_);
  if (PointAt(b.last, probe, &pt, &f)) {
    b.last = std::move(pt);
    b.moved = true;
    return b;
  }
  if (f.kind == Failure::kStep) b.failure = f;
  b.ended = true;
  b.bracket = d * sigma_;
  return b;
}

// The end of a leg at `last`, beyond which the step fails (within `bracket`): named by the
// failure when it is physical, else an `end` with kStepFailed.
void Continuer::EndPhysical(Leg* leg, const Point& last, double bracket, const Failure& failure) {
  const BranchEventType type =
      failure.physical() ? EventTypeOfFailure(failure.outcome) : BranchEventType::kEnd;
  BranchEvent e = EventAt(type, last);
  e.bracket = bracket;
  e.located = true;
  e.outcome = failure.outcome;
  e.termination = type == BranchEventType::kEnd ? BranchTermination::kStepFailed
                                                : BranchTermination::kPhysicalEnd;
  e.message =
      fmt::format("{}; the last gait has period {:.6g} and {} minimum {:.3g}", failure.message,
                  e.figures.period, map_->monitor().symbol, e.figures.monitor_min);
  leg->termination = e.termination;
  leg->message = fmt::format("the step fails beyond {} = {} (bracket {:.1e}): {}", o_.parameter,
                             FormatDouble(e.parameter), e.bracket, e.message);
  leg->events.push_back({std::move(e), static_cast<int>(leg->points.size()) + 1});
}

// The gait figures extrapolated to the grazing with the estimate's weights; the invariant's
// drift is the largest of the nodes'.
GaitFigures Continuer::ExtrapolatedFigures(const GrazingEstimate& g,
                                           const std::vector<const Point*>& points) {
  double GaitFigures::*const smooth[] = {
      &GaitFigures::period,     &GaitFigures::step_length,         &GaitFigures::speed,
      &GaitFigures::alpha,      &GaitFigures::specific_resistance, &GaitFigures::monitor_min,
      &GaitFigures::input_work, &GaitFigures::impact_energy_loss};
  GaitFigures out;
  for (int k = 0; k < GrazingEstimate::kNodes; ++k) {
    const GaitFigures f = Figures(*points[g.node[k]]);
    for (double GaitFigures::*field : smooth) out.*field += g.weight[k] * f.*field;
    out.invariant_drift = std::max(out.invariant_drift, f.invariant_drift);
  }
  return out;
}

// The heel strike of the leg's last gaits turns tangential (continuation/grazing.h), and
// either the failing step `failure` ran past the last gait's strike time (the swing foot
// missed the ground: a physical failure of the map, not of the corrector), or, without a
// failure, the step length h (in q) has shrunk below kGrazingStall of the distance to the
// grazing (the tangent turns ever faster as the strike rate falls). The event lies where the
// strike rates extrapolate to 0, inside the interval and the parameter's range, with z and
// the figures extrapolated alike; its multipliers are the last gait's (they grow like 1 / rate
// towards the grazing).
bool Continuer::EndGrazing(Leg* leg, const Point& start, const Point& last, const Failure* failure,
                           double h) {
  if (failure != nullptr &&
      (!(failure->kind == Failure::kStep || failure->kind == Failure::kCorrector) ||
       !IsPhysicalFailure(failure->outcome) || !(failure->time > last.record.duration))) {
    return false;
  }
  std::vector<double> p, rate;
  std::vector<const Point*> points;
  const std::size_t n = leg->points.size() + 1;
  p.reserve(n);
  rate.reserve(n);
  points.reserve(n);
  auto add = [&](const Point& pt) {
    p.push_back(pt.p);
    rate.push_back(pt.record.strike_rate);
    points.push_back(&pt);
  };
  add(start);
  for (const Point& pt : leg->points) add(pt);
  const std::optional<GrazingEstimate> g = EstimateGrazing(p, rate);
  if (!g) return false;
  const double q = g->parameter / sigma_;
  if (!(q >= qlo_ && q <= qhi_) || !info_.Admits(g->parameter)) return false;
  if (failure == nullptr && !(h * sigma_ < kGrazingStall * std::abs(g->parameter - last.p))) {
    return false;
  }
  BranchEvent e = EventAt(BranchEventType::kPhysicalEnd, last);
  const GaitFigures last_figures = e.figures;
  e.parameter = g->parameter;
  e.z = g->Extrapolate([&](int i) { return SectionVector(points[i]->y.head(n_)); });
  e.figures = ExtrapolatedFigures(*g, points);
  e.bracket = g->error;
  e.located = g->error <= (o_.end_tolerance > 0 ? o_.end_tolerance : o_.event_tolerance);
  e.outcome = StepOutcome::kGrazing;
  e.termination = BranchTermination::kPhysicalEnd;
  const std::string beyond =
      failure != nullptr
          ? "beyond it the swing foot misses the ground: " + failure->message
          : fmt::format("the continuation's steps shrink to {:.1e} there", h * sigma_);
  e.message = fmt::format(
      "the heel strike turns tangential (its rate extrapolated to 0 from {} gaits, within "
      "{:.1e}); the last gait computed at {} = {} strikes at {:.2g} of the fastest strike's "
      "rate since the start and has period {:.6g} and {} minimum {:.3g}; {}",
      GrazingEstimate::kNodes, g->error, o_.parameter, FormatDouble(last.p), g->last_fraction,
      last_figures.period, map_->monitor().symbol, last_figures.monitor_min, beyond);
  leg->termination = e.termination;
  leg->message =
      fmt::format("the branch ends by grazing at {} = {} (extrapolated, within {:.1e}): {}",
                  o_.parameter, FormatDouble(e.parameter), e.bracket, e.message);
  leg->events.push_back({std::move(e), static_cast<int>(leg->points.size()) + 1});
  return true;
}

}  // namespace gaitcont::internal
