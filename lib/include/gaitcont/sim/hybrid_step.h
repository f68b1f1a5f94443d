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
//
// A step of a multi-phase model (M::kNumPhases > 1, model/hybrid_model.h) runs its phases in
// turn from M's FirstPhase() (0 unless the model says otherwise), each one the loop above on
// that phase's flow and guard (sim/phase_model.h), each intermediate reset mapping one
// phase's end onto the next phase's start; times, quadratures, step counts and the monitor
// run on across the phases. Its Jacobian is the chain over the phases,
//   d x_plus / d x0 = DR_K S_K Phi_K ... DR_1 S_1 Phi_1,
// with S_k = I - f_k grad(g_k) / (grad(g_k) f_k) the saltation at phase k's guard and DR_k
// the Jacobian of its reset [Aizerman and Gantmacher 1958; Hiskens and Pai 2000]. One-phase
// models run exactly the code they ran before, so their results do not change by a bit.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include <ceres/jet.h>
#include <fmt/format.h>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/model/step_record.h"
#include "gaitcont/sim/dop853.h"
#include "gaitcont/sim/integrator_options.h"
#include "gaitcont/sim/odeint_dopri5.h"
#include "gaitcont/sim/phase_model.h"
#include "gaitcont/sim/stance_loop.h"
#include "gaitcont/sim/stance_systems.h"
#include "gaitcont/sim/step_extras.h"
#include "gaitcont/sim/stiffness_switching.h"

namespace gaitcont {

// A sampler receives the trajectory on a grid of times: it tells the next time it wants and
// takes (t, x) there. NoSampler wants none.
struct NoSampler {
  double next() const { return std::numeric_limits<double>::infinity(); }
  template <class State>
  void operator()(double, const State&) {}
};

namespace internal {

template <int Dim>
struct Steppers {
  // error_components: Dop853Options::error_components (0: all).
  static sim::Dop853Options Dop853OptionsFor(const IntegratorOptions& o, int error_components) {
    sim::Dop853Options d;
    d.rtol = o.rtol;
    d.atol = o.atol;
    d.error_components = error_components;
    // Gustafsson's predictive control: the late stance's shrinking steps without most of the
    // rejected trials that find each shrink (docs/performance.md).
    d.predictive = true;
    return d;
  }
  static sim::Dop853<Dim> MakeDop853(const IntegratorOptions& o, int error_components) {
    return sim::Dop853<Dim>(Dop853OptionsFor(o, error_components));
  }
  template <int N, int Blocks, bool Sensitivities>
  static sim::StiffnessSwitching<Dim, N, Blocks, Sensitivities> MakeSwitching(
      const IntegratorOptions& o, int error_components) {
    // The stiff method's local tolerances a tenth of DOP853's: at the same ones its global error
    // over a stiff stance reached ten times theirs (the 61 x 51 scan's multipliers moved by up
    // to 1.2e-9 against DOP853 alone; with a tenth, 2.9e-11; docs/performance.md).
    sim::ExtrapolationOptions e;
    e.rtol = 0.1 * o.rtol;
    e.atol = 0.1 * o.atol;
    e.error_components = error_components;
    return sim::StiffnessSwitching<Dim, N, Blocks, Sensitivities>(
        Dop853OptionsFor(o, error_components), e);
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
                              Sampler& sampler, typename Sys::S* s_end) {
  auto run = [&](auto& stepper) {
    using Loop = StanceLoop<M, std::remove_reference_t<decltype(stepper)>, Sys, Sampler>;
    return Loop(model, sys, stepper, options, extras, sampler).Run(s0, s_end);
  };
  if (options.method == IntegrationMethod::kDop853) {
    constexpr int kErrorComponents = [] {
      if constexpr (requires { Sys::kErrorComponents; }) {
        return Sys::kErrorComponents;
      } else {
        return 0;
      }
    }();
    const int error_components = options.sensitivity_error_control ? 0 : kErrorComponents;
    if (options.stiff_switching) {
      auto stepper = Steppers<Sys::kDim>::template MakeSwitching<M::kStateDim, Sys::kImplicitBlocks,
                                                                 Sys::kSensitivities>(
          options, error_components);
      return run(stepper);
    }
    auto stepper = Steppers<Sys::kDim>::MakeDop853(options, error_components);
    return run(stepper);
  }
  auto stepper = Steppers<Sys::kDim>::MakeDopri5(options);
  return run(stepper);
}

// d x_plus / d x0 of one phase (or of a one-phase step) from its variational solution Phi at
// the guard state x_minus: the reset's Jacobian (by Jets) times the saltation matrix.
template <class M>
Eigen::Matrix<double, M::kStateDim, M::kStateDim> GuardResetJacobian(
    const M& model, const typename M::State& x_minus,
    const Eigen::Matrix<double, M::kStateDim, M::kStateDim>& Phi) {
  constexpr int N = M::kStateDim;
  using Mat = Eigen::Matrix<double, N, N>;
  using State = typename M::State;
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
  return DR * to_guard;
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
    rec->strike_rate = model.GuardGradient(x_end).dot(model.template Flow<double>(x_end));
    if (!internal::AllFinite<M::kStateDim>(x_plus)) {
      rec->outcome = StepOutcome::kNonFinite;
      rec->strike_rate = 0.0;
      rec->message = "the impact map returned a non-finite state";
    }
    return;
  }
  rec->x_plus = x_end;
  if (end.outcome == StepOutcome::kNoHeelStrike) {
    rec->message = fmt::format("no heel strike within the time limit of {} s", end.t);
  } else if (end.outcome == StepOutcome::kNonFinite && end.non_finite_flow) {
    rec->message = fmt::format("the model's flow is not finite at t = {:.6g}", end.t);
  } else if (end.outcome == StepOutcome::kNonFinite) {
    rec->message = fmt::format("the state became non-finite at t = {:.6g}", end.t);
  } else if (end.outcome == StepOutcome::kIntegratorFailure &&
             end.steps > internal::kMaxIntegrationSteps) {
    // The whole step budget spent before the heel strike: the gait stalls, as a walker that
    // creeps towards a standstill does; a physical end, named as the time limit's.
    rec->outcome = StepOutcome::kNoHeelStrike;
    rec->message =
        fmt::format("no heel strike within {} integrator steps (t = {:.6g} s): the gait stalls",
                    internal::kMaxIntegrationSteps, end.t);
  } else if (end.outcome == StepOutcome::kIntegratorFailure) {
    rec->message =
        fmt::format("the integrator gave up at t = {:.6g} after {} steps", end.t, end.steps);
  } else if (end.outcome == StepOutcome::kInterrupted) {
    rec->message = fmt::format("interrupted at t = {:.6g}", end.t);
  } else {
    rec->message = fmt::format("{} at t = {:.6g}", model.FailureText(end.failure_index), end.t);
    if (end.anticipated) {
      rec->message += fmt::format(
          " (anticipated: the failure function at {:.3g} and heading for 0 while the step "
          "size collapsed)",
          end.failure_value);
    }
  }
}

// ---- Multi-phase steps (M::kNumPhases > 1) ----

// A sampler seen from inside one phase, whose clock starts at the phase's start `offset`.
template <class Sampler>
struct OffsetSampler {
  Sampler* sampler;
  double offset;
  double next() const { return sampler->next() - offset; }
  template <class State>
  void operator()(double t, const State& x) {
    (*sampler)(t + offset, x);
  }
};

// What the phases of one step did together.
struct PhasedEnd {
  StanceEnd end;              // totals: time, steps, evaluations; outcome of the last phase run
  int last_phase = 0;         // the phase the step ended in
  bool reset_failed = false;  // an intermediate reset returned a non-finite state
};

// Runs the phases of one step from s0 (the state, then Sys's extra components). Between
// phases the model's reset maps the state components; the extra ones are handed on by
// `between` (quadratures run on; the variational solution is folded into a Jacobian).
template <class M, template <class> class System, class Sampler, class Between>
PhasedEnd RunPhases(const M& model, const typename System<PhaseModel<M>>::S& s0,
                    const IntegratorOptions& options, const StepExtras& extras, Sampler& sampler,
                    typename System<PhaseModel<M>>::S* s_end, Between&& between) {
  constexpr int N = M::kStateDim;
  using State = typename M::State;
  PhasedEnd out;
  StanceEnd& total = out.end;
  typename System<PhaseModel<M>>::S s = s0;
  for (int p = FirstPhase(model); p < NumPhases<M>(); ++p) {
    const PhaseModel<M> phase(model, p);
    System<PhaseModel<M>> sys{&phase};
    IntegratorOptions o = options;
    o.max_time = options.max_time - total.t;
    OffsetSampler<Sampler> at{&sampler, total.t};
    const StanceEnd e = RunStanceWithMethod(phase, sys, s, o, extras, at, s_end);
    total.outcome = e.outcome;
    total.failure_index = e.failure_index;
    total.anticipated = e.anticipated;
    total.non_finite_flow = e.non_finite_flow;
    total.failure_value = e.failure_value;
    total.t += e.t;
    total.steps += e.steps;
    total.rhs += e.rhs;
    total.invariant_drift = std::max(total.invariant_drift, e.invariant_drift);
    if (e.min_monitor < total.min_monitor) {
      total.min_monitor = e.min_monitor;
      total.min_monitor_step = e.min_monitor_step;
    }
    out.last_phase = p;
    if (e.outcome != StepOutcome::kHeelStrike || p + 1 == NumPhases<M>()) break;
    // The intermediate reset (e.g. knee strike), then the next phase from its image.
    const State x_minus = Eigen::Map<const State>(s_end->data());
    const State x_plus = phase.template Reset<double>(x_minus);
    if (!AllFinite<N>(x_plus)) {
      total.outcome = StepOutcome::kNonFinite;
      out.reset_failed = true;
      break;
    }
    s = *s_end;
    for (int i = 0; i < N; ++i) s[i] = x_plus[i];
    between(phase, x_minus, &s);
  }
  return out;
}

// The step's record from the phases' totals: as for one phase, with the phase named when
// the step ended before its last phase.
template <class M>
void FillPhasedRecord(const M& model, const typename M::State& x0, const typename M::State& x_end,
                      const PhasedEnd& run, StepRecord* rec) {
  FillRecord(PhaseModel<M>(model, run.last_phase), x0, x_end, run.end, rec);
  if (run.reset_failed) {
    rec->x_plus = x_end;
    rec->message = fmt::format(
        "the reset ending phase {} returned a non-finite state at "
        "t = {:.6g}",
        PhaseName(model, run.last_phase), run.end.t);
  } else if (!rec->ok() && run.last_phase + 1 < NumPhases<M>()) {
    rec->message += fmt::format(" (in phase {})", PhaseName(model, run.last_phase));
  }
}

template <class M, class Sampler>
StepRecord SimulatePhasedStep(const M& model, const typename M::State& x0,
                              const IntegratorOptions& options, const StepExtras& extras,
                              Sampler* sampler) {
  using S = typename QuadratureSystem<PhaseModel<M>>::S;
  S s0{}, s_end{};
  for (int i = 0; i < M::kStateDim; ++i) s0[i] = x0[i];
  // Quadratures run on across the phases: nothing to do between them.
  auto keep = [](const PhaseModel<M>&, const typename M::State&, S*) {};
  NoSampler none;
  const PhasedEnd run =
      sampler != nullptr
          ? RunPhases<M, QuadratureSystem>(model, s0, options, extras, *sampler, &s_end, keep)
          : RunPhases<M, QuadratureSystem>(model, s0, options, extras, none, &s_end, keep);
  StepRecord rec;
  const typename M::State x_end = Eigen::Map<const typename M::State>(s_end.data());
  FillPhasedRecord(model, x0, x_end, run, &rec);
  for (int i = 0; i < M::kQuadratureDim; ++i) rec.input_work += s_end[M::kStateDim + i];
  return rec;
}

template <class M>
StepRecord SimulatePhasedStepWithJacobian(
    const M& model, const typename M::State& x0, const IntegratorOptions& options,
    Eigen::Matrix<double, M::kStateDim, M::kStateDim>* jacobian) {
  constexpr int N = M::kStateDim;
  using S = typename VariationalSystem<PhaseModel<M>>::S;
  using Mat = Eigen::Matrix<double, N, N>;
  using State = typename M::State;
  S s0{}, s_end{};
  for (int i = 0; i < N; ++i) s0[i] = x0[i];
  Eigen::Map<Mat>(s0.data() + N).setIdentity();
  // Between phases: fold the phase's Phi, saltation and reset into the chain, restart Phi.
  Mat chain = Mat::Identity();
  auto fold = [&chain](const PhaseModel<M>& phase, const State& x_minus, S* s) {
    Eigen::Map<Mat> Phi(s->data() + N);
    chain = GuardResetJacobian(phase, x_minus, Mat(Phi)) * chain;
    Phi.setIdentity();
  };
  NoSampler none;
  const PhasedEnd run = RunPhases<M, VariationalSystem>(model, s0, options, {}, none, &s_end, fold);
  StepRecord rec;
  const State x_minus = Eigen::Map<const State>(s_end.data());
  FillPhasedRecord(model, x0, x_minus, run, &rec);
  if (!rec.ok()) return rec;
  const Mat Phi = Eigen::Map<const Mat>(s_end.data() + N);
  *jacobian = GuardResetJacobian(PhaseModel<M>(model, run.last_phase), x_minus, Phi) * chain;
  if (!jacobian->allFinite()) {
    rec.outcome = StepOutcome::kNonFinite;
    rec.message = "the step's Jacobian is not finite (a guard hit tangentially?)";
  }
  return rec;
}

// One step of a one-phase model (SimulateStep below).
template <class M, class Sampler>
StepRecord SimulateOnePhaseStep(const M& model, const typename M::State& x0,
                                const IntegratorOptions& options, const StepExtras& extras,
                                Sampler* sampler) {
  using Sys = internal::QuadratureSystem<M>;
  Sys sys{&model};
  typename Sys::S s0{}, s_end{};
  for (int i = 0; i < M::kStateDim; ++i) s0[i] = x0[i];
  NoSampler none;
  const internal::StanceEnd end =
      sampler != nullptr
          ? internal::RunStanceWithMethod(model, sys, s0, options, extras, *sampler, &s_end)
          : internal::RunStanceWithMethod(model, sys, s0, options, extras, none, &s_end);
  StepRecord rec;
  const typename M::State x_end = Eigen::Map<const typename M::State>(s_end.data());
  internal::FillRecord(model, x0, x_end, end, &rec);
  for (int i = 0; i < M::kQuadratureDim; ++i) rec.input_work += s_end[M::kStateDim + i];
  return rec;
}

// One step of a one-phase model with its variational equations (SimulateStepWithJacobian).
template <class M>
StepRecord SimulateOnePhaseStepWithJacobian(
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
      internal::RunStanceWithMethod(model, sys, s0, options, {}, none, &s_end);
  StepRecord rec;
  const State x_minus = Eigen::Map<const State>(s_end.data());
  internal::FillRecord(model, x0, x_minus, end, &rec);
  if (!rec.ok()) return rec;
  const Mat Phi = Eigen::Map<const Mat>(s_end.data() + N);
  *jacobian = internal::GuardResetJacobian(model, x_minus, Phi);
  if (!jacobian->allFinite()) {
    rec.outcome = StepOutcome::kNonFinite;
    rec.message = "the step's Jacobian is not finite (guard hit tangentially?)";
  }
  return rec;
}

}  // namespace internal

// Integrates one step from x0; the sampler (if any) receives the trajectory on its grid.
template <HybridModel M, class Sampler = NoSampler>
StepRecord SimulateStep(const M& model, const typename M::State& x0,
                        const IntegratorOptions& options, const StepExtras& extras = {},
                        Sampler* sampler = nullptr) {
  if constexpr (NumPhases<M>() > 1) {
    return internal::SimulatePhasedStep(model, x0, options, extras, sampler);
  } else {
    return internal::SimulateOnePhaseStep(model, x0, options, extras, sampler);
  }
}

// Integrates one step with its variational equations. On a heel strike (the last phase's
// reset), *jacobian receives d x_plus / d x0 (state to state, resets included); the record
// has no quadratures.
template <HybridModel M>
StepRecord SimulateStepWithJacobian(const M& model, const typename M::State& x0,
                                    const IntegratorOptions& options,
                                    Eigen::Matrix<double, M::kStateDim, M::kStateDim>* jacobian) {
  if constexpr (NumPhases<M>() > 1) {
    return internal::SimulatePhasedStepWithJacobian(model, x0, options, jacobian);
  } else {
    return internal::SimulateOnePhaseStepWithJacobian(model, x0, options, jacobian);
  }
}

// One phase of a step from x0, for analyses of a multi-phase model's events: x_minus is the
// state at the phase's guard, x_plus its image under the phase's reset.
template <HybridModel M>
StepRecord SimulatePhase(const M& model, int phase, const typename M::State& x0,
                         const IntegratorOptions& options) {
  const internal::PhaseModel<M> pm(model, phase);
  using Sys = internal::QuadratureSystem<internal::PhaseModel<M>>;
  Sys sys{&pm};
  typename Sys::S s0{}, s_end{};
  for (int i = 0; i < M::kStateDim; ++i) s0[i] = x0[i];
  NoSampler none;
  const internal::StanceEnd end =
      internal::RunStanceWithMethod(pm, sys, s0, options, {}, none, &s_end);
  StepRecord rec;
  const typename M::State x_end = Eigen::Map<const typename M::State>(s_end.data());
  internal::FillRecord(pm, x0, x_end, end, &rec);
  return rec;
}

}  // namespace gaitcont
