// One phase of a multi-phase hybrid model (model/hybrid_model.h) seen through the one-phase
// interface the stance loop, the variational equations and the record filling use.
//
// A model with M::kNumPhases = K > 1 takes the phase index as the last argument of its
// phase-dependent members: Flow<T>(x, p), Guard(x, p), GuardGradient(x, p), GuardArmed(x, p),
// Reset<T>(x, p) must take it (model/hybrid_model.h checks); FailureValues, Integrands,
// Invariant, Monitor and FlowWithIntegrands may take it. PhaseModel forwards the phase
// wherever the model accepts it and the state alone otherwise, so it also presents a
// one-phase model (as phase 0) unchanged. Phase p's guard ends the phase; Reset(x, p) maps
// its end state to the start state of phase p + 1, and the last phase's reset is the step's
// impact map.
//
// The phase is a runtime index rather than a template parameter: a model's switch on it is
// one predictable branch per right-hand side, and the driver (sim/hybrid_step.h) stays one
// loop over phases instead of a recursion over types. One-phase models never see this
// adapter: the step runs them directly, as before multi-phase steps existed.
#pragma once

#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/model/step_record.h"

namespace gaitcont::internal {

template <class M>
class PhaseModel {
 public:
  static constexpr int kStateDim = M::kStateDim;
  static constexpr int kQuadratureDim = M::kQuadratureDim;
  static constexpr int kNumFailures = M::kNumFailures;
  using State = typename M::State;

  PhaseModel(const M& model, int phase) : m_(&model), phase_(phase) {}
  int phase() const { return phase_; }
  const M& model() const { return *m_; }

  template <class T>
  Eigen::Matrix<T, kStateDim, 1> Flow(const Eigen::Matrix<T, kStateDim, 1>& x) const {
    if constexpr (requires { m_->template Flow<T>(x, phase_); }) {
      return m_->template Flow<T>(x, phase_);
    } else {
      return m_->template Flow<T>(x);
    }
  }
  template <class T>
  Eigen::Matrix<T, kStateDim, 1> Reset(const Eigen::Matrix<T, kStateDim, 1>& x) const {
    if constexpr (requires { m_->template Reset<T>(x, phase_); }) {
      return m_->template Reset<T>(x, phase_);
    } else {
      return m_->template Reset<T>(x);
    }
  }
  double Guard(const State& x) const {
    if constexpr (requires { m_->Guard(x, phase_); }) {
      return m_->Guard(x, phase_);
    } else {
      return m_->Guard(x);
    }
  }
  auto GuardGradient(const State& x) const {
    if constexpr (requires { m_->GuardGradient(x, phase_); }) {
      return m_->GuardGradient(x, phase_);
    } else {
      return m_->GuardGradient(x);
    }
  }
  bool GuardArmed(const State& x) const {
    if constexpr (requires { m_->GuardArmed(x, phase_); }) {
      return m_->GuardArmed(x, phase_);
    } else {
      return m_->GuardArmed(x);
    }
  }

  auto FailureValues(const State& x) const {
    if constexpr (requires { m_->FailureValues(x, phase_); }) {
      return m_->FailureValues(x, phase_);
    } else {
      return m_->FailureValues(x);
    }
  }
  StepOutcome FailureOutcome(int k) const { return m_->FailureOutcome(k); }
  const char* FailureText(int k) const { return m_->FailureText(k); }
  template <class X>
  auto Integrands(const X& x) const {
    if constexpr (requires { m_->Integrands(x, phase_); }) {
      return m_->Integrands(x, phase_);
    } else {
      return m_->Integrands(x);
    }
  }
  template <class X, class Q>
  requires(
      requires(const M& m, const X& x, Q* q) { m.FlowWithIntegrands(x, q, 0); } ||
      requires(const M& m, const X& x, Q* q) {
        m.FlowWithIntegrands(x, q);
      }) auto FlowWithIntegrands(const X& x, Q* q) const {
    if constexpr (requires { m_->FlowWithIntegrands(x, q, phase_); }) {
      return m_->FlowWithIntegrands(x, q, phase_);
    } else {
      return m_->FlowWithIntegrands(x, q);
    }
  }
  double Invariant(const State& x) const {
    if constexpr (requires { m_->Invariant(x, phase_); }) {
      return m_->Invariant(x, phase_);
    } else {
      return m_->Invariant(x);
    }
  }
  double Monitor(const State& x) const {
    if constexpr (requires { m_->Monitor(x, phase_); }) {
      return m_->Monitor(x, phase_);
    } else {
      return m_->Monitor(x);
    }
  }
  StepFigures Figures(const State& x_start, const State& x_minus, const State& x_plus) const {
    return m_->Figures(x_start, x_minus, x_plus);
  }

 private:
  const M* m_;
  int phase_;
};

}  // namespace gaitcont::internal
