// A step whose heel strike lands on a floor h higher than the stance foot's (h < 0: a step
// down), for the disturbance analyses of analysis/ (the gait sensitivity norm of Hobbelen
// and Wisse 2007, the largest step down and up survived).
//
// A model opts in with two members (model/hybrid_model.h, docs/writing-a-model.md):
//   double SwingFootHeight(x)                       the height of the swing foot's lowest point
//                                                   above the stance foot's ground line;
//   Eigen::Matrix<double, 1, N> SwingFootHeightGradient(x)   its exact gradient.
// The heel strike on a floor h higher is then the guard g_h(x) = h - SwingFootHeight(x)
// crossed upwards (the foot coming down onto the floor) where the model's own GuardArmed(x)
// holds; a multi-phase model's last phase (the heel strike) takes it, earlier phases keep
// their guards. The reset is the model's: the impact depends on the configuration at the
// strike, not on where the floor is. After the strike the new stance foot stands on the new
// floor, so the following steps are the model's own.
//
// The derivative of the post-impact state with respect to h (the disturbance Jacobian): the
// event time moves by dt*/dh = -(dg_h/dh) / (grad g_h . f) = -1 / (grad g_h . f), so
//   d x_plus / d h = DR(x_minus) f(x_minus) dt*/dh,
// DR the reset's Jacobian (by Jets, as in sim/hybrid_step.h) and f the last phase's flow.
#pragma once

#include <ceres/jet.h>

#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/sim/phase_model.h"

namespace gaitcont {

// Whether M declares the floor-height hook.
template <class M>
concept HasFloorHeight = requires(const M& m, const typename M::State& x) {
  { m.SwingFootHeight(x) } -> std::convertible_to<double>;
  { m.SwingFootHeightGradient(x) } -> std::convertible_to<Eigen::Matrix<double, 1, M::kStateDim>>;
};

// M with its heel strike on a floor `h` higher: everything is M's except the heel-strike guard.
template <class M>
requires HasFloorHeight<M>
class FloorStepModel : public M {
 public:
  using State = typename M::State;
  explicit FloorStepModel(const typename M::Params& p) : M(p) {}
  FloorStepModel(const M& model, double h) : M(model), h_(h) {}
  double floor_height() const { return h_; }

  double Guard(const State& x) const requires(NumPhases<M>() == 1) {
    return h_ - M::SwingFootHeight(x);
  }
  Eigen::Matrix<double, 1, M::kStateDim> GuardGradient(const State& x) const
      requires(NumPhases<M>() == 1) {
    return -M::SwingFootHeightGradient(x);
  }
  double Guard(const State& x, int phase) const requires(NumPhases<M>() > 1) {
    return phase == NumPhases<M>() - 1 ? h_ - M::SwingFootHeight(x) : M::Guard(x, phase);
  }
  Eigen::Matrix<double, 1, M::kStateDim> GuardGradient(const State& x, int phase) const
      requires(NumPhases<M>() > 1) {
    if (phase == NumPhases<M>() - 1) return -M::SwingFootHeightGradient(x);
    return M::GuardGradient(x, phase);
  }

 private:
  double h_ = 0.0;
};

// d x_plus / d h of a heel strike at x_minus on the floor of `model` (top of this file).
template <class M>
requires HasFloorHeight<M> Eigen::Matrix<double, M::kStateDim, 1> FloorHeightDerivative(
    const M& model, const typename M::State& x_minus) {
  constexpr int N = M::kStateDim;
  const internal::PhaseModel<M> last(model, NumPhases<M>() - 1);
  const typename M::State f = last.template Flow<double>(x_minus);
  const Eigen::Matrix<double, 1, N> dg = -model.SwingFootHeightGradient(x_minus);
  const double dt_dh = -1.0 / dg.dot(f);
  using Jet = ceres::Jet<double, N>;
  Eigen::Matrix<Jet, N, 1> xj;
  for (int i = 0; i < N; ++i) xj[i] = Jet(x_minus[i], i);
  const Eigen::Matrix<Jet, N, 1> rj = last.template Reset<Jet>(xj);
  Eigen::Matrix<double, N, N> DR;
  for (int i = 0; i < N; ++i) DR.row(i) = rj[i].v.transpose();
  return DR * f * dt_dh;
}

}  // namespace gaitcont
