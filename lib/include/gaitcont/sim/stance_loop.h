// The stance loop of one step, shared by SimulateStep and SimulateStepWithJacobian
// (sim/hybrid_step.h): integrator steps until the guard is crossed, a failure function
// reaches zero, the integrator gives up, an interrupt is requested or time runs out.
//
// Each integrator step is checked in the order of its named parts: the stepper's own
// failure, an interrupt, non-finite states, then the first event inside the step (located on
// the dense output), on which the loop lands with one exact step; after a step without an
// event, the time limit, then a failure whose zero is anticipated (sim/failure_approach.h:
// the stiff or collapsing approach to a singular failure ends there, with that failure's
// outcome, instead of after tens of thousands of right-hand sides).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/model/step_outcome.h"
#include "gaitcont/sim/failure_approach.h"
#include "gaitcont/sim/integrator_options.h"
#include "gaitcont/sim/step_extras.h"

namespace gaitcont::internal {

inline constexpr long kMaxIntegrationSteps = 200000;
// How close in time (relative to max(1, t)) a failure function must extrapolate to 0 for an
// integrator breakdown to count as that failure: the step size collapses to round-off
// (~1e-14 t) a few steps before a singular failure's zero, far inside this window.
inline constexpr double kSingularFailureWindow = 1e-9;
// Bits of Brent's search for the guard's extremum inside a step: Boost's most for a double
// (half its mantissa), so the extremum's time is found to about 2^-25 of t and its value,
// whose sign is all that is used, to (2^-25 t)^2 |g''| / 2, far below any tolerance.
inline constexpr int kExtremumBits = 26;

template <int N, class S>
bool AllFinite(const S& s) {
  for (int i = 0; i < N; ++i) {
    if (!std::isfinite(s[i])) return false;
  }
  return true;
}

// What the stance loop found.
struct StanceEnd {
  StepOutcome outcome = StepOutcome::kHeelStrike;
  int failure_index = -1;
  double t = 0.0;
  long steps = 0;
  long rhs = 0;
  double invariant_drift = 0.0;
  double min_monitor = std::numeric_limits<double>::infinity();
  long min_monitor_step = 0;
  // kNonFinite where the model's flow, not the state, is NaN or infinite.
  bool non_finite_flow = false;
  // For a failure ended early (its zero anticipated, not reached): the failure's value there.
  bool anticipated = false;
  double failure_value = 0.0;
};

// What ends the stance inside one integrator step.
enum class StanceEvent {
  kNone,     // nothing: the stance goes on
  kGuard,    // heel strike: the guard crossed upwards while armed
  kFailure,  // a failure function of the model reached zero
};

struct StepEvent {
  StanceEvent kind = StanceEvent::kNone;
  int failure = -1;  // for kFailure: which failure function
  // The earliest root found in the step; kept when it lies past the time limit (kind then
  // kNone), where it still bounds the monitor's refined search.
  double t = std::numeric_limits<double>::infinity();
};

template <class M, class Stepper, class Sys, class Sampler>
class StanceLoop {
 public:
  using S = typename Sys::S;
  using State = typename M::State;

  StanceLoop(const M& model, Sys& sys, Stepper& stepper, const IntegratorOptions& options,
             const StepExtras& extras, Sampler& sampler)
      : model_(model),
        sys_(sys),
        stepper_(stepper),
        options_(options),
        extras_(extras),
        sampler_(sampler) {}

  // Runs the stance from the augmented state s0; on return *s_end holds the augmented state
  // at the end (landed exactly on the event or the time limit).
  StanceEnd Run(const S& s0, S* s_end) {
    stepper_.Initialize(sys_, 0.0, s0);
    const State x0 = StateOf(s0);
    inv0_ = extras_.track_invariant ? model_.Invariant(x0) : 0.0;
    inv_scale_ = std::max(1.0, std::abs(inv0_));
    g_prev_ = model_.Guard(x0);
    end_.min_monitor = model_.Monitor(x0);
    if (FailedAtStart(x0)) {
      *s_end = s0;
    } else {
      while (!Advance(s_end)) {
      }
    }
    end_.rhs = stepper_.rhs_evaluations();
    if (extras_.refine_monitor_min) {
      RefineMonitorMin(&at_min_);
      RefineMonitorMin(&after_min_);
    }
    return end_;
  }

 private:
  static constexpr int N = M::kStateDim;
  static constexpr int F = M::kNumFailures;

  static State StateOf(const S& s) { return State(Eigen::Map<const State>(s.data())); }

  // A start on a failure's zero (e.g. thetadot_H = 0, where the seed's flow is 0/0) has
  // failed before the first step.
  bool FailedAtStart(const State& x0) {
    const std::array<double, F> fv = model_.FailureValues(x0);
    for (int k = 0; k < F; ++k) approach_[k].Start(fv[k]);
    for (int k = 0; k < F; ++k) {
      if (fv[k] <= 0.0) {
        end_.outcome = model_.FailureOutcome(k);
        end_.failure_index = k;
        return true;
      }
    }
    return false;
  }

  // One integrator step and what it ended; true when the stance is over.
  bool Advance(S* s_end) {
    const bool stepped = stepper_.Step(sys_);
    ++end_.steps;
    if (!stepped || end_.steps > kMaxIntegrationSteps) {
      EndOnStepperFailure(s_end);
      return true;
    }
    if (InterruptRequested()) {
      end_.outcome = StepOutcome::kInterrupted;
      end_.t = stepper_.t();
      *s_end = stepper_.x();
      return true;
    }
    const S& s = stepper_.x();
    if (!AllFinite<Sys::kDim>(s)) {
      end_.outcome = StepOutcome::kNonFinite;
      end_.t = stepper_.t_prev();
      *s_end = stepper_.x_prev();
      end_.non_finite_flow = !AllFinite<N>(model_.template Flow<double>(StateOf(*s_end)));
      return true;
    }
    const double t0 = stepper_.t_prev(), t1 = stepper_.t();
    const State x = StateOf(s);
    const std::array<double, F> fv = model_.FailureValues(x);
    const StepEvent event = FirstEventIn(t0, t1, x, fv);
    const long step_index = end_.steps;
    // The step's span up to its event (and the time limit), where a refined monitor minimum
    // is searched.
    const double t_hi = std::min({t1, event.t, options_.max_time});
    if (extras_.refine_monitor_min && step_index == end_.min_monitor_step + 1) {
      Keep(&after_min_, t0, t_hi);
    }
    if (event.kind != StanceEvent::kNone) {
      LandOnEvent(event, t0, step_index, s_end);
      return true;
    }
    while (sampler_.next() <= std::min(t1, options_.max_time)) Sample(sampler_.next());
    RecordMonitor(model_.Monitor(x), step_index, t0, t_hi);
    if (extras_.track_invariant) {
      end_.invariant_drift =
          std::max(end_.invariant_drift, std::abs(model_.Invariant(x) - inv0_) / inv_scale_);
    }
    if (t1 >= options_.max_time) {
      EndAtTimeLimit(t0, t1, s, s_end);
      return true;
    }
    return options_.anticipate_failures && EndOnAnticipatedFailure(t1, fv, step_index, s, s_end);
  }

  // A failure whose zero the trend of its values anticipates ends the step where it stands.
  bool EndOnAnticipatedFailure(double t1, const std::array<double, F>& fv, long step_index,
                               const S& s, S* s_end) {
    for (int k = 0; k < F; ++k) {
      if (!approach_[k].Update(t1, fv[k], step_index)) continue;
      end_.outcome = model_.FailureOutcome(k);
      end_.failure_index = k;
      end_.anticipated = true;
      end_.failure_value = fv[k];
      end_.t = t1;
      *s_end = s;
      return true;
    }
    return false;
  }

  // The stepper gave up (or took too many steps); it stays at its last accepted state.
  void EndOnStepperFailure(S* s_end) {
    const bool finite = AllFinite<N>(stepper_.x());
    end_.outcome = finite ? StepOutcome::kIntegratorFailure : StepOutcome::kNonFinite;
    end_.t = finite ? stepper_.t() : stepper_.t_prev();
    *s_end = finite ? stepper_.x() : stepper_.x_prev();
    if (!finite) return;
    // A flow that is NaN or infinite at the state reached (a model's defect, or a region where
    // it is undefined) makes every trial step non-finite until the stepper gives up.
    if (!AllFinite<N>(model_.template Flow<double>(StateOf(stepper_.x())))) {
      end_.outcome = StepOutcome::kNonFinite;
      end_.non_finite_flow = true;
      return;
    }
    // A failure that makes the vector field singular (the seed's UVPDW law at
    // thetadot_H = 0) collapses the step size just before its function reaches 0: it is the
    // cause when, extrapolated along the last accepted step, it reaches 0 within
    // kSingularFailureWindow. Reported at the time reached (that close to the zero).
    const std::array<double, F> fv = model_.FailureValues(StateOf(stepper_.x()));
    const std::array<double, F> fv0 = model_.FailureValues(StateOf(stepper_.x_prev()));
    const double dt = stepper_.t() - stepper_.t_prev();
    const double window = kSingularFailureWindow * std::max(1.0, std::abs(stepper_.t()));
    for (int k = 0; k < F; ++k) {
      const double drop = fv0[k] - fv[k];
      if (fv[k] > 0.0 && drop > 0.0 && fv[k] * dt <= drop * window) {
        end_.outcome = model_.FailureOutcome(k);
        end_.failure_index = k;
        return;
      }
    }
  }

  // The root of fun on [t0, t1] (fa, fb of opposite signs) by TOMS 748 to the event time
  // tolerance.
  template <class Fun>
  double Locate(Fun&& fun, double t0, double t1, double fa, double fb) const {
    // A step too short to advance t in floating point (odeint's DOPRI5 next to a singular
    // vector field) has its event at t0; toms748 would throw on the empty bracket.
    if (!(t1 > t0)) return t0;
    boost::uintmax_t iters = 100;
    const double tol = options_.event_time_tolerance;
    auto r = boost::math::tools::toms748_solve(
        fun, t0, t1, fa, fb, [tol](double a, double b) { return std::abs(b - a) <= tol; }, iters);
    return 0.5 * (r.first + r.second);
  }

  // The first root in the step among the failures and the guard, x the state at t1.
  StepEvent FirstEventIn(double t0, double t1, const State& x, const std::array<double, F>& fv) {
    StepEvent e;
    for (int k = 0; k < F; ++k) {
      if (fv[k] > 0.0) continue;
      const std::array<double, F> fv0 = model_.FailureValues(StateOf(stepper_.x_prev()));
      double tk = t0;
      if (fv0[k] > 0.0) {
        tk = Locate(
            [&](double t) {
              stepper_.Interpolate(sys_, t, s_tmp_);
              return model_.FailureValues(StateOf(s_tmp_))[k];
            },
            t0, t1, fv0[k], fv[k]);
      }
      if (tk < e.t) {
        e.t = tk;
        e.kind = StanceEvent::kFailure;
        e.failure = k;
      }
    }
    const double g = model_.Guard(x);
    auto guard = [&](double t) {
      stepper_.Interpolate(sys_, t, s_tmp_);
      return model_.Guard(StateOf(s_tmp_));
    };
    double a = t0, b = t1, ga = g_prev_, gb = g;
    if ((g_prev_ < 0.0 && g >= 0.0) || HiddenGuardCrossing(x, guard, &a, &b, &ga, &gb)) {
      const double tg = Locate(guard, a, b, ga, gb);
      stepper_.Interpolate(sys_, tg, s_tmp_);
      if (tg <= e.t && model_.GuardArmed(StateOf(s_tmp_))) {
        e.t = tg;
        e.kind = StanceEvent::kGuard;
        e.failure = -1;
      }
    }
    g_prev_ = g;
    // Nothing after the time limit counts: the step then ends at max_time.
    if (e.t > options_.max_time) e.kind = StanceEvent::kNone;
    return e;
  }

  // An upward crossing of the guard hidden inside the step, whose ends lie on one side of 0:
  // next to a grazing heel strike the swing foot comes up out of the ground line and strikes
  // again within one step (a dip of the guard below 0), or touches it and lifts off (a bump
  // above 0). The guard's rates at the step's ends, from the stepper's end derivatives, show
  // an extremum inside; it is found on the dense output (Brent), and when it lies across 0 the
  // upward root is bracketed between it and the step's end (dip) or start (bump): *a, *b with
  // guard values *ga < 0 <= *gb. Checked only where the guard is armed at an end of the step.
  template <class Guard>
  bool HiddenGuardCrossing(const State& x, Guard& guard, double* a, double* b, double* ga,
                           double* gb) {
    const double t0 = *a, t1 = *b, g0 = *ga, g1 = *gb;
    const bool dip = g0 >= 0.0 && g1 >= 0.0;
    const bool bump = g0 < 0.0 && g1 < 0.0;
    if (!(dip || bump) || !(t1 > t0)) return false;
    const State x0 = StateOf(stepper_.x_prev());
    if (!model_.GuardArmed(x) && !model_.GuardArmed(x0)) return false;
    // A dip turns up by the step's end (a bump down), and went down at its start (up).
    const double r1 = model_.GuardGradient(x).dot(StateOf(stepper_.Dxdt(sys_)));
    if (dip ? !(r1 > 0.0) : !(r1 < 0.0)) return false;
    const double r0 = model_.GuardGradient(x0).dot(StateOf(stepper_.DxdtPrev(sys_)));
    if (dip ? !(r0 < 0.0) : !(r0 > 0.0)) return false;
    const double sign = dip ? 1.0 : -1.0;  // Brent minimises sign * guard
    const auto m = boost::math::tools::brent_find_minima([&](double t) { return sign * guard(t); },
                                                         t0, t1, kExtremumBits);
    const double tm = m.first, gm = sign * m.second;
    if (dip && gm < 0.0) {
      *a = tm;
      *ga = gm;
      return true;
    }
    if (bump && gm >= 0.0) {
      *b = tm;
      *gb = gm;
      return true;
    }
    return false;
  }

  // An integrator step kept for the monitor's refined minimum: a copy of the stepper, whose
  // dense output covers [t0, t1].
  struct KeptStep {
    std::optional<Stepper> stepper;
    double t0 = 0.0, t1 = 0.0;
    long rhs_at_copy = 0;
    bool valid = false;
  };

  void Keep(KeptStep* k, double t0, double t1) {
    k->stepper = stepper_;
    k->t0 = t0;
    k->t1 = t1;
    k->rhs_at_copy = stepper_.rhs_evaluations();
    k->valid = true;
  }

  // The monitor's minimum searched on a kept step's dense output (Brent, 40 bits); the
  // right-hand sides its dense output needs are counted with the stance's.
  void RefineMonitorMin(KeptStep* k) {
    if (!k->valid) return;
    Stepper& st = *k->stepper;
    auto r = boost::math::tools::brent_find_minima(
        [&](double t) {
          st.Interpolate(sys_, t, s_tmp_);
          return model_.Monitor(StateOf(s_tmp_));
        },
        k->t0, k->t1, 40);
    if (r.second < end_.min_monitor) end_.min_monitor = r.second;
    end_.rhs += st.rhs_evaluations() - k->rhs_at_copy;
  }

  // Lands on the event with one exact step from the step's start (the interpolant is of
  // lower order than the step), then polishes the heel-strike time by Newton on the guard.
  void LandOnEvent(const StepEvent& e, double t0, long step_index, S* s_end) {
    double te = e.t;
    stepper_.SingleStep(sys_, t0, stepper_.x_prev(), te - t0, *s_end);
    if (e.kind == StanceEvent::kGuard) {
      for (int it = 0; it < 3; ++it) {
        const State xe = StateOf(*s_end);
        const double gdot = model_.GuardGradient(xe).dot(model_.template Flow<double>(xe));
        const double dt = -model_.Guard(xe) / gdot;
        if (!std::isfinite(dt) || std::abs(dt) > 1e-8 * std::max(1.0, te)) break;
        te += dt;
        stepper_.SingleStep(sys_, t0, stepper_.x_prev(), te - t0, *s_end);
        if (std::abs(dt) <= options_.event_time_tolerance) break;
      }
      end_.outcome = StepOutcome::kHeelStrike;
    } else {
      end_.outcome = model_.FailureOutcome(e.failure);
      end_.failure_index = e.failure;
    }
    end_.t = te;
    while (sampler_.next() < te) Sample(sampler_.next());
    RecordMonitor(model_.Monitor(StateOf(*s_end)), step_index, t0, e.t);
  }

  // Lands on the time limit with one exact step, as on an event.
  void EndAtTimeLimit(double t0, double t1, const S& s, S* s_end) {
    end_.outcome = StepOutcome::kNoHeelStrike;
    end_.t = options_.max_time;
    if (t1 > options_.max_time) {
      stepper_.SingleStep(sys_, t0, stepper_.x_prev(), options_.max_time - t0, *s_end);
    } else {
      *s_end = s;
    }
  }

  void Sample(double ts) {
    stepper_.Interpolate(sys_, ts, s_tmp_);
    sampler_(ts, StateOf(s_tmp_));
  }

  // The monitor at a step's end (the step spanning [t0, t_hi] up to its event). With
  // extras.refine_monitor_min, the step with the smallest value and the one after it are kept:
  // the minimum lies in one of them.
  void RecordMonitor(double mon, long step_index, double t0, double t_hi) {
    if (mon < end_.min_monitor) {
      end_.min_monitor = mon;
      end_.min_monitor_step = step_index;
      if (extras_.refine_monitor_min) {
        Keep(&at_min_, t0, t_hi);
        after_min_.valid = false;
      }
    }
  }

  const M& model_;
  Sys& sys_;
  Stepper& stepper_;
  const IntegratorOptions& options_;
  const StepExtras& extras_;
  Sampler& sampler_;
  KeptStep at_min_, after_min_;

  StanceEnd end_;
  double inv0_ = 0.0;
  double inv_scale_ = 1.0;
  double g_prev_ = 0.0;
  std::array<FailureApproach, F> approach_{};
  S s_tmp_;
};

}  // namespace gaitcont::internal
