// DOP853 where the stance is not stiff, the linearly implicit extrapolation
// (sim/linearly_implicit_extrapolation.h) where it is: one stepper with the interface the
// stance loop uses (sim/stance_loop.h), each query answered by the method that took the last
// step. Where a method's first step after a switch fails, the other, which still holds the
// last step, goes on alone for the rest of the stance. The Jacobians of the stiff method
// (Jets: 1 a step, 1 + N with sensitivities) are counted apart from the right-hand sides.
//
// To the stiff method: when DOP853's stiffness indicator (h |lambda| of its accepted steps)
// stays above kStiffIndicator for kStiffSteps steps in a row, i.e. the step is held at the
// explicit method's stability bound (about 6 on the real axis) by a fast decay, not by
// accuracy. Back to DOP853: when the stiff step h and the Jacobian's norm (a bound on its
// spectral radius) have h ||J||_inf below kExplicitBound, where DOP853 would be stable with the
// same step at less than half the evaluations (12 a step against 29). A stance that is never stiff
// (the Table I gait) runs DOP853's steps alone, to the bit.
#ifndef GAITCONT_SIM_STIFFNESS_SWITCHING_H_
#define GAITCONT_SIM_STIFFNESS_SWITCHING_H_

#include "gaitcont/sim/dop853.h"
#include "gaitcont/sim/linearly_implicit_extrapolation.h"

namespace gaitcont::sim {

template <int Dim, int N, int Blocks, bool Sensitivities = false>
class StiffnessSwitching {
 public:
  using State = std::array<double, Dim>;
  using Implicit = LinearlyImplicitExtrapolation<Dim, N, Blocks, Sensitivities>;

  // DOP853's indicator near its stability bound (6.1), for this many accepted steps in a row.
  static constexpr double kStiffIndicator = 3.0;
  static constexpr int kStiffSteps = 3;
  // h ||J||_inf below which DOP853 takes the stiff method's step stably.
  static constexpr double kExplicitBound = 2.0;

  StiffnessSwitching(const Dop853Options& explicit_options,
                     const ExtrapolationOptions& implicit_options)
      : explicit_(explicit_options), implicit_(implicit_options) {}

  template <class F>
  void Initialize(F& f, double t0, const State& x0) {
    explicit_.Initialize(f, t0, x0);
    stiff_ = settled_ = false;
    stiff_run_ = 0;
    rhs_before_ = jacobians_before_ = switches_ = 0;
  }

  template <class F>
  bool Step(F& f) {
    if (!stiff_ && stiff_run_ >= kStiffSteps && !settled_) {
      rhs_before_ += explicit_.rhs_evaluations();
      implicit_.Initialize(f, explicit_.t(), explicit_.x(), 2.0 * explicit_.last_step());
      stiff_ = true;
      ++switches_;
      if (implicit_.Step(f)) return true;
      // The stiff method failed at once: DOP853, which still holds its last step, goes on
      // alone (its state is where the switch was made).
      rhs_before_ += implicit_.rhs_evaluations() - explicit_.rhs_evaluations();
      jacobians_before_ += implicit_.jacobian_evaluations();
      stiff_ = false;
      settled_ = true;
    } else if (stiff_ && ExplicitWouldDo() && !settled_) {
      rhs_before_ += implicit_.rhs_evaluations();
      jacobians_before_ += implicit_.jacobian_evaluations();
      explicit_.Initialize(f, implicit_.t(), implicit_.x(), implicit_.step_size());
      stiff_ = false;
      stiff_run_ = 0;
      ++switches_;
      if (ExplicitStep(f)) return true;
      // DOP853 failed at once: the stiff method, which still holds its last step, goes on.
      rhs_before_ += explicit_.rhs_evaluations() - implicit_.rhs_evaluations();
      jacobians_before_ -= implicit_.jacobian_evaluations();
      stiff_ = true;
      settled_ = true;
    }
    return stiff_ ? implicit_.Step(f) : ExplicitStep(f);
  }

  double t() const { return stiff_ ? implicit_.t() : explicit_.t(); }
  double t_prev() const { return stiff_ ? implicit_.t_prev() : explicit_.t_prev(); }
  const State& x() const { return stiff_ ? implicit_.x() : explicit_.x(); }
  const State& x_prev() const { return stiff_ ? implicit_.x_prev() : explicit_.x_prev(); }
  template <class F>
  const State& Dxdt(F& f) {
    return stiff_ ? implicit_.Dxdt(f) : explicit_.Dxdt(f);
  }
  template <class F>
  const State& DxdtPrev(F& f) {
    return stiff_ ? implicit_.DxdtPrev(f) : explicit_.DxdtPrev(f);
  }
  template <class F>
  void Interpolate(F& f, double t, State& out) {
    if (stiff_) {
      implicit_.Interpolate(f, t, out);
    } else {
      explicit_.Interpolate(f, t, out);
    }
  }
  template <class F>
  void SingleStep(F& f, double t0, const State& x0, double h, State& out) {
    if (stiff_) {
      implicit_.SingleStep(f, t0, x0, h, out);
    } else {
      explicit_.SingleStep(f, t0, x0, h, out);
    }
  }
  long rhs_evaluations() const {
    return rhs_before_ + (stiff_ ? implicit_.rhs_evaluations() : explicit_.rhs_evaluations());
  }
  long jacobian_evaluations() const {
    return jacobians_before_ + (stiff_ ? implicit_.jacobian_evaluations() : 0);
  }
  int switches() const { return switches_; }
  bool stiff() const { return stiff_; }

 private:
  // A DOP853 step, counted in the run of steps at its stability bound.
  template <class F>
  bool ExplicitStep(F& f) {
    if (!explicit_.Step(f)) return false;
    stiff_run_ = explicit_.StiffnessIndicator() > kStiffIndicator ? stiff_run_ + 1 : 0;
    return true;
  }

  bool ExplicitWouldDo() const {
    const double norm = implicit_.last_jacobian().cwiseAbs().rowwise().sum().maxCoeff();
    return std::abs(implicit_.step_size()) * norm < kExplicitBound;
  }

  Dop853<Dim> explicit_;
  Implicit implicit_;
  bool stiff_ = false;
  // A switch whose first step failed: the method that held the last step goes on alone.
  bool settled_ = false;
  int stiff_run_ = 0;
  long rhs_before_ = 0, jacobians_before_ = 0;
  int switches_ = 0;
};

}  // namespace gaitcont::sim

#endif  // GAITCONT_SIM_STIFFNESS_SWITCHING_H_
