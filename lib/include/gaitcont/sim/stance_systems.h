// The systems the stance loop integrates (sim/stance_loop.h): the model's flow with its
// quadratures appended, and the flow with its variational equations; each gives the stiff
// stepper (sim/linearly_implicit_extrapolation.h) the flow's Jacobian and its layout.
#pragma once

#include <array>

#include <ceres/jet.h>
#include <Eigen/Core>

namespace gaitcont::internal {

template <class T, int N>
using Vec = Eigen::Matrix<T, N, 1>;

// The flow's Jacobian at the state held in the first M::kStateDim components of s, by Jets.
template <class M, class S>
Eigen::Matrix<double, M::kStateDim, M::kStateDim> FlowJacobian(const M& model, const S& s) {
  constexpr int N = M::kStateDim;
  using Jet = ceres::Jet<double, N>;
  Vec<Jet, N> xj;
  for (int i = 0; i < N; ++i) xj[i] = Jet(s[i], i);
  const Vec<Jet, N> fj = model.template Flow<Jet>(xj);
  Eigen::Matrix<double, N, N> J;
  for (int i = 0; i < N; ++i) J.row(i) = fj[i].v.transpose();
  return J;
}

// The flow with the model's quadratures appended: s = [x, q].
template <class M>
struct QuadratureSystem {
  static constexpr int N = M::kStateDim;
  static constexpr int kDim = N + M::kQuadratureDim;
  using S = std::array<double, kDim>;
  const M* model;
  void operator()(const S& s, S& ds, double) const {
    const Eigen::Map<const Vec<double, N>> x(s.data());
    if constexpr (requires(Vec<double, M::kQuadratureDim> * q) {
                    model->FlowWithIntegrands(x, q);
                  }) {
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
  // For the stiff stepper (sim/linearly_implicit_extrapolation.h): the flow's Jacobian at s's
  // state by Jets; the quadratures are integrated explicitly (one implicit block).
  static constexpr int kImplicitBlocks = 1;
  static constexpr bool kSensitivities = false;
  void StateJacobian(const S& s, Eigen::Matrix<double, N, N>* J) const {
    *J = FlowJacobian(*model, s);
  }
};

// The flow with its variational equations: s = [x, vec(Phi)] (Phi column-major). Without
// IntegratorOptions::sensitivity_error_control, DOP853 controls the step by the state's error
// alone (its first kErrorComponents components): Phi rides on the steps the state needs.
template <class M>
struct VariationalSystem {
  static constexpr int N = M::kStateDim;
  static constexpr int kDim = N + N * N;
  static constexpr int kErrorComponents = N;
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
  // For the stiff stepper: the state and each column of Phi are solved with the flow's
  // Jacobian, the columns' coupling to the state from its derivatives
  // (sim/linearly_implicit_extrapolation.h).
  static constexpr int kImplicitBlocks = 1 + N;
  static constexpr bool kSensitivities = true;
  void StateJacobian(const S& s, Eigen::Matrix<double, N, N>* J) const {
    *J = FlowJacobian(*model, s);
  }
};

}  // namespace gaitcont::internal
