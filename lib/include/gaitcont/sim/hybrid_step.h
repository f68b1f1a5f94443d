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
#include <type_traits>

#include <ceres/jet.h>
#include <fmt/format.h>

#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/sim/dop853.h"
#include "gaitcont/sim/integrator_options.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/sim/odeint_dopri5.h"
#include "gaitcont/sim/stance_loop.h"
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
  auto run = [&](auto& stepper) {
    using Loop = StanceLoop<M, std::remove_reference_t<decltype(stepper)>, Sys, Sampler>;
    return Loop(model, sys, stepper, options, extras, refine_step, sampler).Run(s0, s_end);
  };
  if (options.method == IntegrationMethod::kDop853) {
    auto stepper = Steppers<Sys::kDim>::MakeDop853(options);
    return run(stepper);
  }
  auto stepper = Steppers<Sys::kDim>::MakeDopri5(options);
  return run(stepper);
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
