// One direction of a branch (a leg): the steps from the start, each predicted, corrected and
// accepted or rejected; the step length, which grows after quick corrections and shrinks after
// slow or failed ones and when the tangent turns by more than max_turn; the last point
// exactly on a bound of the interval; and how the leg ends, recorded in one place (RunLeg).
#include "continuer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "gaitcont/poincare/gait.h"

namespace gaitcont::internal {

void Continuer::RunLeg(const Point& start, int sign, Leg* leg) {
  sign_ = sign;
  leg_start_ = &start;
  leg_start_tp_ = std::abs(start.tangent[n_]);
  const GaitFigures f0 = FiguresOf(start.record);
  start_speed_ = std::abs(f0.speed);
  start_step_length_ = std::abs(f0.step_length);
  Walk w;
  w.base = start;
  w.h = h0_;
  StepResult r;
  do {
    r = TakeStep(&w, leg);
  } while (r.kind == StepResult::kGoOn);
  // A stop event's end is recorded by HandleEvents, where it is located.
  // A located end whose failing step missed the heel strike of gaits striking nearly
  // tangentially is the grazing beyond them (EndGrazing).
  if (r.kind == StepResult::kEnded) {
    End(leg, w.base, r.termination, std::move(r.message));
  } else if (r.kind == StepResult::kPhysicalEnd && !EndGrazing(leg, start, w.base, &r.failure)) {
    EndPhysical(leg, w.base, r.bracket, r.failure);
  }
  leg_start_ = nullptr;
}

// One attempt at a step of length w->h from w->base.
Continuer::StepResult Continuer::TakeStep(Walk* w, Leg* leg) {
  if (static_cast<int>(leg->points.size()) >= o_.max_points) {
    StepResult r;
    r.kind = StepResult::kEnded;
    r.termination = BranchTermination::kMaxPoints;
    r.message = fmt::format("{} points accepted (max_points)", o_.max_points);
    return r;
  }
  // Steps that have stalled next to a grazing: the leg ends there, by extrapolation.
  if (w->h < kGrazingStall * hmax_ && EndGrazing(leg, *leg_start_, w->base, nullptr, w->h)) {
    StepResult r;
    r.kind = StepResult::kStopped;
    return r;
  }
  Point next;
  std::optional<double> bound;
  Failure f;
  if (!Advance(*w, &next, &bound, &f)) {
    ++summary_->rejected_steps;
    return AfterFailure(w, f, leg);
  }
  return AfterPoint(w, std::move(next), bound, leg);
}

// The corrected point a step of length w.h from w.base reaches; *bound is its q when it lies
// on a bound of the interval.
bool Continuer::Advance(const Walk& w, Point* next, std::optional<double>* bound, Failure* f) {
  const Point& base = w.base;
  // A step whose predictor leaves the interval goes to the bound instead.
  BVec d, c;
  Directions(base, &d, &c);
  const double q_pred = base.y[n_] + w.h * d[n_];
  if (q_pred > qhi_ || q_pred < qlo_) {
    const double qb = q_pred > qhi_ ? qhi_ : qlo_;
    if (!PointAtBound(base, base.y + w.h * d, qb, next, f)) return false;
    *bound = qb;
    return true;
  }
  if (PointAt(base, w.h, next, f, w.has_prev ? &w.prev : nullptr)) return true;
  // The corrector left the parameter's allowed range next to a bound of the interval
  // (which is inside it): end on that bound.
  if (f->kind != Failure::kRange) return false;
  const double nearest = base.y[n_] - qlo_ < qhi_ - base.y[n_] ? qlo_ : qhi_;
  if (std::abs(nearest - base.y[n_]) > w.h) return false;
  BVec beyond = base.y;
  beyond[n_] = nearest;
  if (!PointAtBound(base, beyond, nearest, next, f)) return false;
  *bound = nearest;
  return true;
}

// A step that found no point. A failing step (the map's) is followed to the boundary of the
// branch, which may end the leg; any other failure halves the step, down to min_step.
Continuer::StepResult Continuer::AfterFailure(Walk* w, const Failure& f, Leg* leg) {
  StepResult r;
  // A step that missed the heel strike next to a grazing ends the leg there, by extrapolation:
  // no corrector gets close to a tangential strike, the map's derivative growing like 1 over
  // the strike rate (continuation/grazing.h).
  if (EndGrazing(leg, *leg_start_, w->base, &f)) {
    r.kind = StepResult::kStopped;
    return r;
  }
  if (f.kind == Failure::kStep) {
    const Boundary b = LocateBoundary(w->base, w->h, f);
    if (b.moved) {
      if (HandleEvents(w->base, b.last, Distance(w->base, b.last), leg)) {
        r.kind = StepResult::kStopped;
        return r;
      }
      Accept(b.last, leg);
      w->base = leg->points.back();
      w->has_prev = false;
    }
    if (b.ended) {
      r.kind = StepResult::kPhysicalEnd;
      r.bracket = b.bracket;
      r.failure = b.failure;
      return r;
    }
    w->h = std::max(hmin_, 0.5 * w->h);
    return r;
  }
  w->h *= 0.5;
  if (w->h < hmin_) {
    // Natural continuation fails next to a fold, where the branch turns back in p: the
    // tangent's p-component has fallen toward 0 (from the leg's start).
    const bool natural = o_.method == ContinuationMethod::kNaturalParameter;
    const double tp = std::abs(w->base.tangent[n_]);
    r.kind = StepResult::kEnded;
    if (natural && (tp < 0.1 || tp < 0.25 * leg_start_tp_)) {
      r.termination = BranchTermination::kTurningPoint;
      r.message = fmt::format(
          "fold near {} = {}: the branch turns back (tangent p-component {:.2g}, {:.2g} at the "
          "start), which natural-parameter continuation cannot pass; pseudo-arclength "
          "(arclength) passes it",
          o_.parameter, FormatDouble(w->base.p), tp, leg_start_tp_);
    } else {
      r.termination = BranchTermination::kStepTooSmall;
      r.message = fmt::format("no correction at steps down to {} (min_step): {}",
                              FormatDouble(hmin_ * sigma_), f.message);
    }
  }
  return r;
}

// A corrected point `next` (on the bound with q = *bound, if any): accepted with the events
// between w->base and it, or rejected when the step turned too fast.
Continuer::StepResult Continuer::AfterPoint(Walk* w, Point next, std::optional<double> bound,
                                            Leg* leg) {
  StepResult r;
  const bool natural = o_.method == ContinuationMethod::kNaturalParameter;
  const Point& base = w->base;
  // Reject steps that turn too fast (or, in natural continuation, reverse in p).
  const double cosine = std::clamp(next.tangent.dot(base.tangent), -1.0, 1.0);
  const bool reversed = natural && next.tangent[n_] * base.tangent[n_] < 0;
  if ((std::acos(cosine) > o_.max_turn || reversed) && w->h > hmin_) {
    ++summary_->rejected_steps;
    w->h = std::max(hmin_, 0.5 * w->h);
    return r;
  }
  if (reversed) {
    r.kind = StepResult::kEnded;
    r.termination = BranchTermination::kTurningPoint;
    r.message = fmt::format(
        "fold near {} = {}: the branch turns back, which natural-parameter continuation "
        "cannot pass; pseudo-arclength (arclength) passes it",
        o_.parameter, FormatDouble(base.p));
    return r;
  }
  // A gait that has degenerated to standing still ends the leg at the last proper gait.
  if (const auto why = Degenerate(next)) {
    r.kind = StepResult::kEnded;
    r.termination = BranchTermination::kDegenerateGait;
    r.message = *why;
    return r;
  }
  // A corrected point past a bound: the last point exactly on it.
  if (!bound && (next.y[n_] > qhi_ || next.y[n_] < qlo_)) {
    const double qb = next.y[n_] > qhi_ ? qhi_ : qlo_;
    Point bound_point;
    Failure f;
    if (!PointAtBound(base, next.y, qb, &bound_point, &f)) {
      w->h *= 0.5;
      ++summary_->rejected_steps;
      if (w->h < hmin_) {
        r.kind = StepResult::kEnded;
        r.termination = BranchTermination::kStepTooSmall;
        r.message = "no correction onto the interval's bound: " + f.message;
      }
      return r;
    }
    next = std::move(bound_point);
    bound = qb;
  } else if (!bound && (next.y[n_] == qhi_ || next.y[n_] == qlo_)) {
    bound = next.y[n_];
  }
  if (HandleEvents(base, next, Distance(base, next), leg)) {
    r.kind = StepResult::kStopped;
    return r;
  }
  w->prev = std::move(w->base);
  w->has_prev = true;
  Accept(std::move(next), leg);
  w->base = leg->points.back();
  if (bound) {
    r.kind = StepResult::kEnded;
    r.termination =
        *bound == o_.to / sigma_ ? BranchTermination::kReachedTo : BranchTermination::kReachedFrom;
    r.message = fmt::format("reached {} = {}", o_.parameter, FormatDouble(Param(*bound)));
    return r;
  }
  AdaptStep(w->base.iterations, &w->h);
  return r;
}

// Step control on the corrector's effort.
void Continuer::AdaptStep(int iterations, double* h) const {
  if (iterations <= 2) {
    *h = std::min(hmax_, 1.5 * *h);
  } else if (iterations >= 5) {
    *h = std::max(hmin_, 0.6 * *h);
  }
}

void Continuer::Accept(Point pt, Leg* leg) {
  leg->points.push_back(std::move(pt));
  if (o_.progress) {
    const Point& p = leg->points.back();
    ContinuationProgress pr;
    pr.label = o_.label;
    pr.points = static_cast<int>(leg->points.size());
    pr.parameter = p.p;
    pr.max_multiplier_abs = p.multipliers.empty() ? 0.0 : p.multipliers.front().abs;
    pr.stable = !p.multipliers.empty() && pr.max_multiplier_abs < 1.0;
    const GaitFigures f = FiguresOf(p.record);
    pr.speed = f.speed;
    pr.period = f.period;
    o_.progress(pr);
  }
}

std::optional<std::string> Continuer::Degenerate(const Point& pt) const {
  const double frac = o_.degenerate_fraction;
  if (!(frac > 0) || !pt.record.ok()) return std::nullopt;
  const GaitFigures f = FiguresOf(pt.record);
  const bool slow = start_speed_ > 0 && std::abs(f.speed) < frac * start_speed_;
  const bool short_step =
      start_step_length_ > 0 && std::abs(f.step_length) < frac * start_step_length_;
  if (!slow && !short_step) return std::nullopt;
  return fmt::format(
      "degenerate gait at {} = {}: the walker stands still (speed {:.3g}, step length {:.3g}; "
      "below {:g} of the start's {:.3g} and {:.3g})",
      o_.parameter, FormatDouble(pt.p), f.speed, f.step_length, frac, start_speed_,
      start_step_length_);
}

void Continuer::End(Leg* leg, const Point& last, BranchTermination t, std::string message) {
  const BranchEventType type =
      t == BranchTermination::kTurningPoint ? BranchEventType::kFold : BranchEventType::kEnd;
  BranchEvent e = EventAt(type, last);
  e.termination = t;
  e.message = message;
  // A fold met by natural continuation lies within about the last failed step beyond.
  e.located = t != BranchTermination::kTurningPoint;
  if (!e.located) e.bracket = hmin_ * sigma_;
  leg->events.push_back({std::move(e), static_cast<int>(leg->points.size()) + 1});
  leg->termination = t;
  leg->message = std::move(message);
}

}  // namespace gaitcont::internal
