// One step of a hybrid walker: integrate the stance flow until the guard is crossed (or a
// failure function reaches zero, or time runs out), locate the event on the stepper's dense
// output, land on it with one exact step, and apply the reset (impact + relabelling).
//
// Two flavours share one loop:
//  - SimulateStep: the state plus the model's quadratures (input work);
//  - SimulateStepWithJacobian: the state plus its sensitivity Phi = dx(t)/dx(0) from the
//    variational equations dPhi/dt = Df(x) Phi, with Df from Ceres Jets through the
//    templated flow; at the guard the saltation term (I - f grad(g) / (grad(g) f)) accounts
//    for the moving event time, and the reset's Jacobian comes from Jets through Reset.
//    This is the exact derivative of the step, to integration accuracy.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include <ceres/jet.h>
#include <fmt/format.h>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/sim/dop853.h"
#include "gaitcont/sim/integrator_options.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/sim/odeint_dopri5.h"
#include "gaitcont/sim/step_extras.h"
#include "gaitcont/model/step_record.h"

namespace gaitcont {

// A sampler receives the trajectory on a grid of times: it tells the next time it wants and
// takes (t, x) there. NoSampler wants none.
struct NoSampler {
  double next() const { return std::numeric_limits<double>::infinity(); }
  template <class State>
  void operator()(double, const State&) {}
};

namespace internal {

inline constexpr long kMaxIntegrationSteps = 200000;
// How close in time (relative to max(1, t)) a failure function must extrapolate to 0 for an
// integrator breakdown to count as that failure: the step size collapses to round-off
// (~1e-14 t) a few steps before a singular failure's zero, far inside this window.
inline constexpr double kSingularFailureWindow = 1e-9;

template <class T, int N>
using Vec = Eigen::Matrix<T, N, 1>;

// The flow with the model's quadratures appended: s = [x, q].
template <class M>
struct QuadratureSystem {
  static constexpr int N = M::kStateDim;
  static constexpr int kDim = N + M::kQuadratureDim;
  using S = std::array<double, kDim>;
  const M* model;
  void operator()(const S& s, S& ds, double) const {
    const Eigen::Map<const Vec<double, N>> x(s.data());
    if constexpr (requires(Vec<double, M::kQuadratureDim>* q) { model->FlowWithIntegrands(x, q); }) {
      // A model may compute both from one evaluation of its trigonometry.
      Vec<double, M::kQuadratureDim> q;
      Eigen::Map<Vec<double, N>>(ds.data()) = model->FlowWithIntegrands(x, &q);
      Eigen::Map<Vec<double, M::kQuadratureDim>>(ds.data() + N) = q;
    } else {
      Eigen::Map<Vec<double, N>>(ds.data()) = model->template Flow<double>(x);
      if constexpr (M::kQuadratureDim > 0) {
        Eigen::Map<Vec<double, M::kQuadratureDim>>(ds.data() + N) = model->Integrands(x);
      }
    }
  }
};

// The flow with its variational equations: s = [x, vec(Phi)] (Phi column-major).
template <class M>
struct VariationalSystem {
  static constexpr int N = M::kStateDim;
  static constexpr int kDim = N + N * N;
  using S = std::array<double, kDim>;
  using Jet = ceres::Jet<double, N>;
  const M* model;
  void operator()(const S& s, S& ds, double) const {
    Vec<Jet, N> xj;
    for (int i = 0; i < N; ++i) xj[i] = Jet(s[i], i);
    const Vec<Jet, N> fj = model->template Flow<Jet>(xj);
    Eigen::Matrix<double, N, N> Df;
    for (int i = 0; i < N; ++i) {
      ds[i] = fj[i].a;
      Df.row(i) = fj[i].v.transpose();
    }
    const Eigen::Map<const Eigen::Matrix<double, N, N>> Phi(s.data() + N);
    Eigen::Map<Eigen::Matrix<double, N, N>>(ds.data() + N) = Df * Phi;
  }
};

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
};

// The stance loop shared by both flavours. `s0` is the augmented initial state; on return
// `s_end` holds the augmented state at the end (landed exactly on the event).
template <class M, class Stepper, class Sys, class Sampler>
StanceEnd RunStance(const M& model, Sys& sys, Stepper& stepper, const typename Sys::S& s0,
                    const IntegratorOptions& options, const StepExtras& extras,
                    std::optional<long> refine_step, Sampler& sampler,
                    typename Sys::S* s_end) {
  constexpr int N = M::kStateDim;
  constexpr int F = M::kNumFailures;
  using S = typename Sys::S;
  using State = typename M::State;
  auto state_of = [](const S& s) { return State(Eigen::Map<const State>(s.data())); };

  StanceEnd end;
  stepper.Initialize(sys, 0.0, s0);
  const State x0 = state_of(s0);
  const double inv0 = extras.track_invariant ? model.Invariant(x0) : 0.0;
  const double inv_scale = std::max(1.0, std::abs(inv0));
  double g_prev = model.Guard(x0);
  end.min_monitor = model.Monitor(x0);
  // A start on a failure's zero (e.g. thetadot_H = 0, where the seed's flow is 0/0) has failed
  // before the first step.
  {
    const std::array<double, F> fv = model.FailureValues(x0);
    for (int k = 0; k < F; ++k) {
      if (fv[k] <= 0.0) {
        end.outcome = model.FailureOutcome(k);
        end.failure_index = k;
        end.rhs = stepper.rhs_evaluations();
        *s_end = s0;
        return end;
      }
    }
  }

  S s_tmp;
  for (;;) {
    const bool stepped = stepper.Step(sys);
    ++end.steps;
    if (!stepped || end.steps > kMaxIntegrationSteps) {
      // The stepper stays at its last accepted state (x(), t()).
      const bool finite = AllFinite<N>(stepper.x());
      end.outcome = finite ? StepOutcome::kIntegratorFailure : StepOutcome::kNonFinite;
      end.t = finite ? stepper.t() : stepper.t_prev();
      *s_end = finite ? stepper.x() : stepper.x_prev();
      if (finite) {
        // A failure that makes the vector field singular (the seed's UVPDW law at
        // thetadot_H = 0) collapses the step size just before its function reaches 0: it is
        // the cause when, extrapolated along the last accepted step, it reaches 0 within
        // kSingularFailureWindow. Reported at the time reached (that close to the zero).
        const std::array<double, F> fv = model.FailureValues(state_of(stepper.x()));
        const std::array<double, F> fv0 = model.FailureValues(state_of(stepper.x_prev()));
        const double dt = stepper.t() - stepper.t_prev();
        const double window = kSingularFailureWindow * std::max(1.0, std::abs(stepper.t()));
        for (int k = 0; k < F; ++k) {
          const double drop = fv0[k] - fv[k];
          if (fv[k] > 0.0 && drop > 0.0 && fv[k] * dt <= drop * window) {
            end.outcome = model.FailureOutcome(k);
            end.failure_index = k;
            break;
          }
        }
      }
      break;
    }
    if (InterruptRequested()) {
      end.outcome = StepOutcome::kInterrupted;
      end.t = stepper.t();
      *s_end = stepper.x();
      break;
    }
    const S& s = stepper.x();
    if (!AllFinite<Sys::kDim>(s)) {
      end.outcome = StepOutcome::kNonFinite;
      end.t = stepper.t_prev();
      *s_end = stepper.x_prev();
      break;
    }
    const double t0 = stepper.t_prev(), t1 = stepper.t();
    const State x = state_of(s);

    // Candidate events in this step: the first root among the failures and the guard.
    double t_event = std::numeric_limits<double>::infinity();
    int event = -2;  // -1: guard, k >= 0: failure k
    auto locate = [&](auto&& fun, double fa, double fb) {
      // A step too short to advance t in floating point (odeint's DOPRI5 next to a singular
      // vector field) has its event at t0; toms748 would throw on the empty bracket.
      if (!(t1 > t0)) return t0;
      boost::uintmax_t iters = 100;
      const double tol = options.event_time_tolerance;
      auto r = boost::math::tools::toms748_solve(
          fun, t0, t1, fa, fb, [tol](double a, double b) { return std::abs(b - a) <= tol; },
          iters);
      return 0.5 * (r.first + r.second);
    };
    const std::array<double, F> fv = model.FailureValues(x);
    for (int k = 0; k < F; ++k) {
      if (fv[k] > 0.0) continue;
      const std::array<double, F> fv0 = model.FailureValues(state_of(stepper.x_prev()));
      double tk = t0;
      if (fv0[k] > 0.0) {
        tk = locate(
            [&](double t) {
              stepper.Interpolate(sys, t, s_tmp);
              return model.FailureValues(state_of(s_tmp))[k];
            },
            fv0[k], fv[k]);
      }
      if (tk < t_event) {
        t_event = tk;
        event = k;
      }
    }
    const double g = model.Guard(x);
    if (g_prev < 0.0 && g >= 0.0) {
      const double tg = locate(
          [&](double t) {
            stepper.Interpolate(sys, t, s_tmp);
            return model.Guard(state_of(s_tmp));
          },
          g_prev, g);
      stepper.Interpolate(sys, tg, s_tmp);
      if (tg <= t_event && model.GuardArmed(state_of(s_tmp))) {
        t_event = tg;
        event = -1;
      }
    }
    g_prev = g;
    // Nothing after the time limit counts: the step then ends at max_time (below).
    if (t_event > options.max_time) event = -2;

    // Monitor minimum: at the step's end, or on the dense output in the refined steps.
    const long step_index = end.steps;
    if (refine_step && (step_index == *refine_step || step_index == *refine_step + 1)) {
      const double t_hi = std::min(t1, t_event);
      auto r = boost::math::tools::brent_find_minima(
          [&](double t) {
            stepper.Interpolate(sys, t, s_tmp);
            return model.Monitor(state_of(s_tmp));
          },
          t0, t_hi, 40);
      if (r.second < end.min_monitor) end.min_monitor = r.second;
    }

    if (event != -2) {
      // Land on the event with one exact step from the step's start (the interpolant is of
      // lower order than the step), then polish the heel-strike time by Newton on the guard.
      double te = t_event;
      stepper.SingleStep(sys, t0, stepper.x_prev(), te - t0, *s_end);
      if (event == -1) {
        for (int it = 0; it < 3; ++it) {
          const State xe = state_of(*s_end);
          const double gdot = model.GuardGradient(xe).dot(model.template Flow<double>(xe));
          const double dt = -model.Guard(xe) / gdot;
          if (!std::isfinite(dt) || std::abs(dt) > 1e-8 * std::max(1.0, te)) break;
          te += dt;
          stepper.SingleStep(sys, t0, stepper.x_prev(), te - t0, *s_end);
          if (std::abs(dt) <= options.event_time_tolerance) break;
        }
        end.outcome = StepOutcome::kHeelStrike;
      } else {
        end.outcome = model.FailureOutcome(event);
        end.failure_index = event;
      }
      end.t = te;
      while (sampler.next() < te) {
        const double ts = sampler.next();
        stepper.Interpolate(sys, ts, s_tmp);
        sampler(ts, state_of(s_tmp));
      }
      const double mon = model.Monitor(state_of(*s_end));
      if (mon < end.min_monitor) {
        end.min_monitor = mon;
        end.min_monitor_step = step_index;
      }
      break;
    }

    while (sampler.next() <= std::min(t1, options.max_time)) {
      const double ts = sampler.next();
      stepper.Interpolate(sys, ts, s_tmp);
      sampler(ts, state_of(s_tmp));
    }
    const double mon = model.Monitor(x);
    if (mon < end.min_monitor) {
      end.min_monitor = mon;
      end.min_monitor_step = step_index;
    }
    if (extras.track_invariant) {
      end.invariant_drift =
          std::max(end.invariant_drift, std::abs(model.Invariant(x) - inv0) / inv_scale);
    }
    if (t1 >= options.max_time) {
      // Land on the limit with one exact step, as on an event.
      end.outcome = StepOutcome::kNoHeelStrike;
      end.t = options.max_time;
      if (t1 > options.max_time) {
        stepper.SingleStep(sys, t0, stepper.x_prev(), options.max_time - t0, *s_end);
      } else {
        *s_end = s;
      }
      break;
    }
  }
  end.rhs = stepper.rhs_evaluations();
  return end;
}

template <int Dim>
struct Steppers {
  static sim::Dop853<Dim> MakeDop853(const IntegratorOptions& o) {
    sim::Dop853Options d;
    d.rtol = o.rtol;
    d.atol = o.atol;
    return sim::Dop853<Dim>(d);
  }
  static sim::OdeintDopri5<Dim> MakeDopri5(const IntegratorOptions& o) {
    sim::OdeintDopri5Options d;
    d.rtol = o.rtol;
    d.atol = o.atol;
    return sim::OdeintDopri5<Dim>(d);
  }
};

// Runs the stance with the stepper chosen in the options.
template <class M, class Sys, class Sampler>
StanceEnd RunStanceWithMethod(const M& model, Sys& sys, const typename Sys::S& s0,
                              const IntegratorOptions& options, const StepExtras& extras,
                              std::optional<long> refine_step, Sampler& sampler,
                              typename Sys::S* s_end) {
  if (options.method == IntegrationMethod::kDop853) {
    auto stepper = Steppers<Sys::kDim>::MakeDop853(options);
    return RunStance(model, sys, stepper, s0, options, extras, refine_step, sampler, s_end);
  }
  auto stepper = Steppers<Sys::kDim>::MakeDopri5(options);
  return RunStance(model, sys, stepper, s0, options, extras, refine_step, sampler, s_end);
}

template <class M>
void FillRecord(const M& model, const typename M::State& x0, const typename M::State& x_end,
                const StanceEnd& end, StepRecord* rec) {
  rec->outcome = end.outcome;
  rec->duration = end.t;
  rec->x_start = x0;
  rec->x_minus = x_end;
  rec->min_monitor = end.min_monitor;
  rec->invariant_drift = end.invariant_drift;
  rec->rhs_evaluations = end.rhs;
  rec->integration_steps = end.steps;
  if (end.outcome == StepOutcome::kHeelStrike) {
    const typename M::State x_plus = model.template Reset<double>(x_end);
    rec->x_plus = x_plus;
    rec->figures = model.Figures(x0, x_end, x_plus);
    if (!internal::AllFinite<M::kStateDim>(x_plus)) {
      rec->outcome = StepOutcome::kNonFinite;
      rec->message = "the impact map returned a non-finite state";
    }
    return;
  }
  rec->x_plus = x_end;
  switch (end.outcome) {
    case StepOutcome::kNoHeelStrike:
      rec->message = fmt::format("no heel strike within the time limit of {} s", end.t);
      break;
    case StepOutcome::kNonFinite:
      rec->message = fmt::format("the state became non-finite at t = {:.6g}", end.t);
      break;
    case StepOutcome::kIntegratorFailure:
      rec->message = fmt::format("the integrator gave up at t = {:.6g} after {} steps", end.t,
                                 end.steps);
      break;
    case StepOutcome::kInterrupted:
      rec->message = fmt::format("interrupted at t = {:.6g}", end.t);
      break;
    default:
      rec->message = fmt::format("{} at t = {:.6g}", model.FailureText(end.failure_index), end.t);
  }
}

}  // namespace internal

// Integrates one step from x0; the sampler (if any) receives the trajectory on its grid.
template <HybridModel M, class Sampler = NoSampler>
StepRecord SimulateStep(const M& model, const typename M::State& x0,
                        const IntegratorOptions& options, const StepExtras& extras = {},
                        Sampler* sampler = nullptr) {
  using Sys = internal::QuadratureSystem<M>;
  Sys sys{&model};
  typename Sys::S s0{}, s_end{};
  for (int i = 0; i < M::kStateDim; ++i) s0[i] = x0[i];
  NoSampler none;
  std::optional<long> refine;
  if (extras.refine_monitor_min) {
    // A first pass finds the integrator step whose end has the smallest sampled monitor; the
    // minimum lies in that step or the next, where the second pass searches the dense output.
    refine = internal::RunStanceWithMethod(model, sys, s0, options, extras, std::nullopt, none,
                                           &s_end)
                 .min_monitor_step;
  }
  const internal::StanceEnd end =
      sampler != nullptr
          ? internal::RunStanceWithMethod(model, sys, s0, options, extras, refine, *sampler,
                                          &s_end)
          : internal::RunStanceWithMethod(model, sys, s0, options, extras, refine, none, &s_end);
  StepRecord rec;
  const typename M::State x_end = Eigen::Map<const typename M::State>(s_end.data());
  internal::FillRecord(model, x0, x_end, end, &rec);
  for (int i = 0; i < M::kQuadratureDim; ++i) rec.input_work += s_end[M::kStateDim + i];
  return rec;
}

// Integrates one step with its variational equations. On a heel strike, *jacobian receives
// d x_plus / d x0 (state to state, reset included); the record has no quadratures.
template <HybridModel M>
StepRecord SimulateStepWithJacobian(
    const M& model, const typename M::State& x0, const IntegratorOptions& options,
    Eigen::Matrix<double, M::kStateDim, M::kStateDim>* jacobian) {
  constexpr int N = M::kStateDim;
  using Sys = internal::VariationalSystem<M>;
  using Mat = Eigen::Matrix<double, N, N>;
  using State = typename M::State;
  Sys sys{&model};
  typename Sys::S s0{}, s_end{};
  for (int i = 0; i < N; ++i) s0[i] = x0[i];
  Eigen::Map<Mat>(s0.data() + N).setIdentity();
  NoSampler none;
  const internal::StanceEnd end =
      internal::RunStanceWithMethod(model, sys, s0, options, {}, std::nullopt, none, &s_end);
  StepRecord rec;
  const State x_minus = Eigen::Map<const State>(s_end.data());
  internal::FillRecord(model, x0, x_minus, end, &rec);
  if (!rec.ok()) return rec;
  const Mat Phi = Eigen::Map<const Mat>(s_end.data() + N);
  // Saltation at the guard: the event time moves with x0 (d t* / d x0 = -grad g Phi / g_dot).
  const State f = model.template Flow<double>(x_minus);
  const Eigen::Matrix<double, 1, N> dg = model.GuardGradient(x_minus);
  const Mat to_guard = (Mat::Identity() - f * dg / dg.dot(f)) * Phi;
  // Jacobian of the reset by Jets.
  using Jet = ceres::Jet<double, N>;
  Eigen::Matrix<Jet, N, 1> xj;
  for (int i = 0; i < N; ++i) xj[i] = Jet(x_minus[i], i);
  const Eigen::Matrix<Jet, N, 1> rj = model.template Reset<Jet>(xj);
  Mat DR;
  for (int i = 0; i < N; ++i) DR.row(i) = rj[i].v.transpose();
  *jacobian = DR * to_guard;
  if (!jacobian->allFinite()) {
    rec.outcome = StepOutcome::kNonFinite;
    rec.message = "the step's Jacobian is not finite (guard hit tangentially?)";
  }
  return rec;
}

}  // namespace gaitcont
