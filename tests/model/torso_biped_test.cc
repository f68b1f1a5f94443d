// The equations of the seed walker [UVPDW] (model/torso_biped.h) against oracles written here:
// the body positions of docs/model.md, their velocities, the kinetic energy they give, the
// Christoffel symbols of M by differentiation, the potential's gradient, and the constrained
// 3-DOF form of Eqs. (6)-(9). Typed over double (derivatives by central differences) and
// ceres::Jet (the same templates differentiated exactly, as the variational equations do).
// The file is longer than 500 lines: the oracles of every term of Eq. (1) are written out
// beside the tests that use them.

#include "gaitcont/model/torso_biped.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gaitcont/model/torso_biped_model.h"
#include "model/test_util.h"

namespace gaitcont::torso_biped {
namespace {

using gaitcont::test_util::AllParamSets;
using gaitcont::test_util::Flavour;
using gaitcont::test_util::Jet4;
using gaitcont::test_util::JetJacobian;
using gaitcont::test_util::Lift;
using gaitcont::test_util::MatricesNear;
using gaitcont::test_util::StateGenerator;
using gaitcont::test_util::Value;
using gaitcont::test_util::Values;

// Two analytic formulas of the same quantity agree to round-off in O(1..100) entries.
constexpr double kRoundOff = 1e-13;
// Different algebraic routes to the accelerations (a 3x3 inverse with a rank-one correction
// versus a 2x2 Cramer solve) lose a few digits to M's conditioning (cond ~ 1e3).
constexpr double kAccelerationTolerance = 1e-12;
// Random states per parameter set.
constexpr int kSamples = 25;

// ---------------------------------------------------------------------------------------------
// The oracle: bodies of docs/model.md, written out here, with their velocity Jacobians
// d(velocity)/d(thetadot) by hand (checked against the positions' derivatives below).

template <class S>
using V2 = Eigen::Matrix<S, 2, 1>;

template <class S>
struct Bodies {
  V2<S> leg1, hip, leg2, torso;                    // CoMs and the hip, stance frame
  Eigen::Matrix<S, 2, 3> J_leg1, J_leg2, J_torso;  // v = J thetadot, thetadot = [thd1 thd2 thd3]
};

template <class S>
Bodies<S> StanceBodies(const TorsoBipedParams& p, const Eigen::Matrix<S, 3, 1>& th) {
  using std::cos;
  using std::sin;
  const double R = p.R, aR = p.a - p.R, lR = p.a + p.b - p.R;
  const S s1 = sin(th[0]), c1 = cos(th[0]), s2 = sin(th[1]), c2 = cos(th[1]);
  const S s3 = sin(th[2]), c3 = cos(th[2]);
  Bodies<S> b;
  // The stance foot rolls: its circle's centre is at (R th1, R).
  b.leg1 << R * th[0] + aR * s1, R + aR * c1;
  b.hip << R * th[0] + lR * s1, R + lR * c1;
  b.leg2 = b.hip - p.b * V2<S>(s2, c2);
  b.torso = b.hip + p.l_T * V2<S>(s3, c3);
  b.J_leg1.setZero();
  b.J_leg1.col(0) << R + aR * c1, -aR * s1;
  Eigen::Matrix<S, 2, 3> J_hip = Eigen::Matrix<S, 2, 3>::Zero();
  J_hip.col(0) << R + lR * c1, -lR * s1;
  b.J_leg2 = J_hip;
  b.J_leg2.col(1) << -p.b * c2, p.b * s2;
  b.J_torso = J_hip;
  b.J_torso.col(2) << p.l_T * c3, -p.l_T * s3;
  return b;
}

// Kinetic energy metric of the bodies: sum of m J^T J plus the inertias on the diagonal.
template <class S>
Eigen::Matrix<S, 3, 3> BodyMassMatrix(const TorsoBipedParams& p, const Eigen::Matrix<S, 3, 1>& th) {
  const Bodies<S> b = StanceBodies(p, th);
  Eigen::Matrix<S, 3, 3> M = p.m * b.J_leg1.transpose() * b.J_leg1 +
                             p.m * b.J_leg2.transpose() * b.J_leg2 +
                             p.m_T * b.J_torso.transpose() * b.J_torso;
  M(0, 0) += p.I;
  M(1, 1) += p.I;
  M(2, 2) += p.I_T;
  return M;
}

template <class S>
V2<S> BodyCenterOfMass(const TorsoBipedParams& p, const Eigen::Matrix<S, 3, 1>& th) {
  const Bodies<S> b = StanceBodies(p, th);
  return (p.m * b.leg1 + p.m * b.leg2 + p.m_T * b.torso) / (2 * p.m + p.m_T);
}

// Potential on the slope: gravity g (sin gamma, -cos gamma) in the slope frame.
template <class S>
S BodyPotential(const TorsoBipedParams& p, const Eigen::Matrix<S, 3, 1>& th) {
  const Bodies<S> b = StanceBodies(p, th);
  const double cg = std::cos(p.gamma), sg = std::sin(p.gamma);
  auto height = [&](const V2<S>& r) { return cg * r[1] - sg * r[0]; };
  return p.g * (p.m * height(b.leg1) + p.m * height(b.leg2) + p.m_T * height(b.torso));
}

template <class S>
Eigen::Matrix<S, 3, 1> BhmAngles(const TorsoBipedParams& p, const Eigen::Matrix<S, 2, 1>& thb) {
  return Eigen::Matrix<S, 3, 1>(thb[0], thb[1], (thb[0] + thb[1]) / 2.0 + p.psi);
}

// T of Eq. (25).
Eigen::Matrix<double, 3, 2> TMatrix() {
  Eigen::Matrix<double, 3, 2> T;
  T << 1, 0, 0, 1, 0.5, 0.5;
  return T;
}

// The constrained 3-DOF form, Eqs. (6)-(9): M thetaddot = Y_H (S u - h), with
// X_H = J_H M^-1 J_H^T (Eq. 7), Y_H = I - X_H^-1 J_H^T J_H M^-1 (Eq. 9), J_H = [1 1 -2] (Eq. 5).
template <class S>
Eigen::Matrix<S, 3, 1> ConstrainedAcceleration(const Eigen::Matrix<S, 3, 3>& M,
                                               const Eigen::Matrix<S, 3, 1>& h,
                                               const Eigen::Matrix<S, 2, 1>& u) {
  const Eigen::Matrix<S, 3, 3> Minv = M.inverse();
  const Eigen::Matrix<S, 1, 3> JH(S(1.0), S(1.0), S(-2.0));
  const S XH = (JH * Minv * JH.transpose())(0, 0);
  const Eigen::Matrix<S, 3, 3> YH =
      Eigen::Matrix<S, 3, 3>::Identity() - (JH.transpose() * JH * Minv) / XH;
  const Eigen::Matrix<S, 3, 1> Su(u[0], u[1], -u[0] - u[1]);  // Eq. (2)
  return Minv * (YH * (Su - h));
}

// The test's own UVPDW torques (Eqs. 42, 43) from the bodies' CoM velocity.
template <class S>
Eigen::Matrix<S, 2, 1> LawTorques(const TorsoBipedParams& p, const Eigen::Matrix<S, 4, 1>& x) {
  Eigen::Matrix<S, 2, 1> u(S(0.0), S(0.0));
  if (p.control == Control::kPassive) return u;
  const Eigen::Matrix<S, 3, 1> th = BhmAngles<S>(p, x.template head<2>());
  const Eigen::Matrix<S, 3, 1> thd(x[2], x[3], (x[2] + x[3]) / 2.0);
  const Bodies<S> b = StanceBodies(p, th);
  const double Mt = 2 * p.m + p.m_T;
  const S Xg_dot = (p.m * b.J_leg1 + p.m * b.J_leg2 + p.m_T * b.J_torso).row(0).dot(thd) / Mt;
  const S u42 = 2.0 * Mt * p.g * std::tan(p.phi) * Xg_dot / (x[2] - x[3]);
  if (p.control == Control::kUvpdw) {
    u[0] = u42;
  } else {
    u[1] = -u42;
  }
  return u;
}

// ---------------------------------------------------------------------------------------------

template <class T>
class TorsoBipedEquations : public ::testing::Test {};

struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return Flavour<T>::kName;
  }
};
using Scalars = ::testing::Types<double, Jet4>;
TYPED_TEST_SUITE(TorsoBipedEquations, Scalars, ScalarNames);

// Full angles: theta3 independent of the BHM (the 3-DOF equations hold for any theta3).
Eigen::Vector3d RandomAngles(StateGenerator* gen) {
  return Eigen::Vector3d(gen->Uniform(-0.8, 0.8), gen->Uniform(-0.8, 0.8), gen->Uniform(-0.8, 0.8));
}
Eigen::Vector3d RandomRates(StateGenerator* gen) {
  return Eigen::Vector3d(gen->Uniform(-2.5, 2.5), gen->Uniform(-2.5, 2.5), gen->Uniform(-2.5, 2.5));
}

// The hand-written velocity Jacobians are the derivatives of the positions: the oracle
// below rests on them.
TYPED_TEST(TorsoBipedEquations, OracleVelocitiesAreDerivativesOfPositions) {
  using T = TypeParam;
  StateGenerator gen(11);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector3d th = RandomAngles(&gen);
      const Bodies<double> b = StanceBodies<double>(p, th);
      auto positions = [&](const auto& q) {
        using S = typename std::decay_t<decltype(q)>::Scalar;
        const Bodies<S> bs = StanceBodies<S>(p, q);
        Eigen::Matrix<S, 6, 1> r;
        r << bs.leg1, bs.leg2, bs.torso;
        return r;
      };
      const Eigen::Matrix<double, 6, 3> D = Flavour<T>::template Jacobian<3>(positions, th);
      Eigen::Matrix<double, 6, 3> J;
      J << b.J_leg1, b.J_leg2, b.J_torso;
      EXPECT_TRUE(MatricesNear(J, D, Flavour<T>::kDerivativeTolerance, name));
    }
  }
}

// Eq. (1): M(theta) is the kinetic-energy metric of the bodies; symmetric; positive definite
// when every body has mass or inertia (the degenerate set has a torso with neither, so M is
// only semidefinite there while the reduced M# stays definite).
TYPED_TEST(TorsoBipedEquations, MassMatrixIsTheBodiesKineticMetricAndSpd) {
  using T = TypeParam;
  StateGenerator gen(12);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    const bool torso_has_inertia = p.m_T * p.l_T * p.l_T + p.I_T > 0;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector3d th = RandomAngles(&gen);
      const Mat3<T> MT = MassMatrix<T>(p, Lift<T>(th));
      const Eigen::Matrix3d M = Values(MT);
      EXPECT_TRUE(MatricesNear(M, BodyMassMatrix<double>(p, th), kRoundOff, name));
      EXPECT_TRUE(MatricesNear(M, MassMatrix<double>(p, th), kRoundOff, name + " T vs double"));
      EXPECT_TRUE(M.isApprox(M.transpose(), 0.0)) << name << "\n" << M;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
      if (torso_has_inertia) {
        EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << name << "\n" << M;
        EXPECT_EQ(M.llt().info(), Eigen::Success) << name;
      } else {
        EXPECT_GE(eig.eigenvalues().minCoeff(), -kRoundOff) << name << "\n" << M;
      }
    }
  }
}

// The Jet flavour also compares dM/dtheta of the library's M with that of the bodies' metric.
TEST(TorsoBipedEquationsJet, MassMatrixDerivativeMatchesBodies) {
  StateGenerator gen(13);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector3d th = RandomAngles(&gen);
      auto vec = [&](auto&& M) {
        using S = typename std::decay_t<decltype(M)>::Scalar;
        return Eigen::Matrix<S, 9, 1>(Eigen::Map<const Eigen::Matrix<S, 9, 1>>(M.data()));
      };
      const auto lib = JetJacobian<3>(
          [&](const auto& q) {
            using S = typename std::decay_t<decltype(q)>::Scalar;
            return vec(MassMatrix<S>(p, q));
          },
          th);
      const auto bodies = JetJacobian<3>(
          [&](const auto& q) {
            using S = typename std::decay_t<decltype(q)>::Scalar;
            return vec(BodyMassMatrix<S>(p, q));
          },
          th);
      EXPECT_TRUE(MatricesNear(lib, bodies, kRoundOff, name));
    }
  }
}

// Eq. (29): M# = T^T M T and h# = T^T h, and M# is the kinetic metric of the bodies moved
// by (theta1, theta2) with theta3 from the BHM; M# is positive definite for every set.
TYPED_TEST(TorsoBipedEquations, ReducedMassMatrixAndBias) {
  using T = TypeParam;
  StateGenerator gen(14);
  const Eigen::Matrix<double, 3, 2> Tm = TMatrix();
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d x = gen.Next();
      const Eigen::Vector3d th = BhmAngles<double>(p, x.head<2>());
      const Eigen::Vector3d thd = Tm * x.tail<2>();
      const Eigen::Matrix3d M = MassMatrix<double>(p, th);
      const Eigen::Matrix2d Mr = Values(ReducedMassMatrix<T>(MassMatrix<T>(p, Lift<T>(th))));
      EXPECT_TRUE(MatricesNear(Mr, Tm.transpose() * M * Tm, kRoundOff, name + " M#"));
      // The bodies as functions of the two reduced angles.
      const Eigen::Matrix<double, 3, 3> Mb = BodyMassMatrix<double>(p, th);
      EXPECT_TRUE(MatricesNear(Mr, Tm.transpose() * Mb * Tm, kRoundOff, name + " bodies"));
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Mr).eigenvalues().minCoeff(), 0.0)
          << name << "\n"
          << Mr;
      const Eigen::Vector3d h = Bias<double>(p, th, thd);
      const Eigen::Vector2d hr = Values(ReducedBias<T>(Bias<T>(p, Lift<T>(th), Lift<T>(thd))));
      EXPECT_TRUE(MatricesNear(hr, Tm.transpose() * h, kRoundOff, name + " h#"));
    }
  }
}

// Eqs. (33)-(34): the CoM of the bodies, for the BHM angles and for any theta3.
TYPED_TEST(TorsoBipedEquations, CenterOfMassIsTheBodiesMassWeightedMean) {
  using T = TypeParam;
  StateGenerator gen(15);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector3d th = RandomAngles(&gen);
      EXPECT_TRUE(MatricesNear(Values(CenterOfMass3<T>(p, Lift<T>(th))),
                               BodyCenterOfMass<double>(p, th), kRoundOff, name + " 3-DOF"));
      const Eigen::Vector3d thb = BhmAngles<double>(p, th.head<2>());
      EXPECT_TRUE(MatricesNear(Values(CenterOfMass<T>(p, T(th[0]), T(th[1]))),
                               BodyCenterOfMass<double>(p, thb), kRoundOff, name + " BHM"));
    }
  }
}

// Eqs. (35)-(39), derived from Eqs. (33)-(34): J_g against the derivative of the CoM
// (central differences for double, Jets for Jet); the 2x3 Jacobian likewise.
TYPED_TEST(TorsoBipedEquations, CenterOfMassJacobianIsItsDerivative) {
  using T = TypeParam;
  StateGenerator gen(16);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector3d th = RandomAngles(&gen);
      const Eigen::Vector2d thb = th.head<2>();
      const Eigen::Matrix2d Jg = Values(CenterOfMassJacobian<T>(p, T(thb[0]), T(thb[1])));
      const Eigen::Matrix2d Dg = Flavour<T>::template Jacobian<2>(
          [&](const auto& q) { return CenterOfMass(p, q[0], q[1]); }, thb);
      EXPECT_TRUE(MatricesNear(Jg, Dg, Flavour<T>::kDerivativeTolerance, name + " J_g"));
      const Eigen::Matrix<double, 2, 3> J3 = Values(CenterOfMassJacobian3<T>(p, Lift<T>(th)));
      const Eigen::Matrix<double, 2, 3> D3 =
          Flavour<T>::template Jacobian<3>([&](const auto& q) { return CenterOfMass3(p, q); }, th);
      EXPECT_TRUE(MatricesNear(J3, D3, Flavour<T>::kDerivativeTolerance, name + " J3"));
    }
  }
}

// The printed Eq. (38) has -M R sin(theta1) where the derivative of Eq. (34) has +: the check
// above would catch the printed form (a negative control for that oracle).
TEST(TorsoBipedEquationsPaper, PrintedEquation38HasTheSignSlip) {
  const TorsoBipedParams p;
  const double Mt = p.total_mass(), l = p.l();
  const double th1 = 0.3, th2 = -0.2, th3 = (th1 + th2) / 2 + p.psi;
  const double common =
      -(p.m_T * l + p.m * p.a + p.m * l) * std::sin(th1) - p.m_T * p.l_T / 2 * std::sin(th3);
  const double printed = (-Mt * p.R * std::sin(th1) + common) / Mt;
  const double corrected = (Mt * p.R * std::sin(th1) + common) / Mt;
  const double J21 = CenterOfMassJacobian<double>(p, th1, th2)(1, 0);
  const double fd = Flavour<double>::Jacobian<2>(
      [&](const auto& q) { return CenterOfMass(p, q[0], q[1]); }, Eigen::Vector2d(th1, th2))(1, 0);
  EXPECT_NEAR(J21, corrected, kRoundOff);
  EXPECT_NEAR(J21, fd, Flavour<double>::kDerivativeTolerance);
  // 2 R sin(theta1) = 0.18 apart: far outside any tolerance above.
  EXPECT_GT(std::abs(printed - fd), 0.1);
}

// Potential of Eq. (20) on the slope: the bodies' weights.
TYPED_TEST(TorsoBipedEquations, PotentialIsTheBodiesWeight) {
  using T = TypeParam;
  StateGenerator gen(17);
  for (auto named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    auto& p = named.params;
    for (const double gamma : {0.0, p.gamma, 0.15, -0.1}) {
      p.gamma = gamma;
      const Eigen::Vector3d th = RandomAngles(&gen);
      const double P = Value(Potential<T>(p, Lift<T>(th)));
      EXPECT_NEAR(P, BodyPotential<double>(p, th), kRoundOff * std::max(1.0, std::abs(P)))
          << name << " gamma " << gamma;
    }
  }
}

// h = C(theta, thetadot) thetadot + dP/dtheta (Eq. 1), C from the Christoffel symbols of M:
// (C thd)_k = sum_ij (dM_kj/dth_i - 1/2 dM_ij/dth_k) thd_i thd_j, with dM/dtheta by central
// differences of MassMatrix (double) or by Jets (Jet), dP/dtheta likewise of Potential;
// on level ground and on slopes.
TYPED_TEST(TorsoBipedEquations, BiasIsChristoffelTermsPlusPotentialGradient) {
  using T = TypeParam;
  StateGenerator gen(18);
  for (auto named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    auto& p = named.params;
    for (const double gamma : {0.0, 0.07, -0.12}) {
      p.gamma = gamma;
      for (int k = 0; k < kSamples; ++k) {
        const Eigen::Vector3d th = RandomAngles(&gen);
        const Eigen::Vector3d thd = RandomRates(&gen);
        const Eigen::Matrix<double, 9, 3> dM = Flavour<T>::template Jacobian<3>(
            [&](const auto& q) {
              using S = typename std::decay_t<decltype(q)>::Scalar;
              const Mat3<S> M = MassMatrix<S>(p, q);
              return Eigen::Matrix<S, 9, 1>(Eigen::Map<const Eigen::Matrix<S, 9, 1>>(M.data()));
            },
            th);
        auto dMdth = [&](int r, int c, int i) { return dM(r + 3 * c, i); };  // dM_rc / dth_i
        const Eigen::Matrix<double, 1, 3> dP = Flavour<T>::template Jacobian<3>(
            [&](const auto& q) {
              using S = typename std::decay_t<decltype(q)>::Scalar;
              return Eigen::Matrix<S, 1, 1>(Potential<S>(p, q));
            },
            th);
        Eigen::Vector3d expected = dP.transpose();
        for (int kk = 0; kk < 3; ++kk) {
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
              expected[kk] += (dMdth(kk, j, i) - 0.5 * dMdth(i, j, kk)) * thd[i] * thd[j];
            }
          }
        }
        const Eigen::Vector3d h = Values(Bias<T>(p, Lift<T>(th), Lift<T>(thd)));
        EXPECT_TRUE(MatricesNear(h, expected, Flavour<T>::kDerivativeTolerance,
                                 name + " gamma " + std::to_string(gamma)));
        // Gravity alone: h(theta, 0) = dP/dtheta.
        const Eigen::Vector3d h0 =
            Values(Bias<T>(p, Lift<T>(th), Lift<T>(Eigen::Vector3d::Zero().eval())));
        EXPECT_TRUE(MatricesNear(h0, dP.transpose(), Flavour<T>::kDerivativeTolerance,
                                 name + " dP/dtheta"));
      }
    }
  }
}

// Eqs. (6)-(9) against Eq. (29): the constrained 3-DOF accelerations computed here equal
// ReducedAcceleration, with theta3ddot = (theta1ddot + theta2ddot)/2, for random torques and
// for none. The Jet flavour also compares the derivatives w.r.t. the state (what the
// variational equations integrate). The degenerate set is left out: its M is singular
// (a torso with neither mass nor inertia), so Eq. (7) has no M^-1.
TYPED_TEST(TorsoBipedEquations, ConstrainedFormGivesTheReducedAccelerations) {
  using T = TypeParam;
  StateGenerator gen(19);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    if (name == "Degenerate") continue;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d x = gen.Next();
      for (const bool control : {false, true}) {
        const Eigen::Vector2d u = control
                                      ? Eigen::Vector2d(gen.Uniform(-20, 20), gen.Uniform(-20, 20))
                                      : Eigen::Vector2d::Zero();
        // Both sides as functions of the state, evaluated in T with the state seeded.
        auto constrained = [&](const auto& xs) {
          using S = typename std::decay_t<decltype(xs)>::Scalar;
          const Eigen::Matrix<S, 3, 1> th = BhmAngles<S>(p, xs.template head<2>());
          const Eigen::Matrix<S, 3, 1> thd(xs[2], xs[3], (xs[2] + xs[3]) / 2.0);
          return ConstrainedAcceleration<S>(MassMatrix<S>(p, th), Bias<S>(p, th, thd), Lift<S>(u));
        };
        auto reduced = [&](const auto& xs) {
          using S = typename std::decay_t<decltype(xs)>::Scalar;
          return ReducedAcceleration<S>(p, xs, Lift<S>(u));
        };
        const Eigen::Vector3d a3 = Values(constrained(Lift<T>(x)));
        const Eigen::Vector2d a2 = Values(reduced(Lift<T>(x)));
        const std::string what = name + (control ? " u random" : " u = 0");
        EXPECT_TRUE(MatricesNear(a2, a3.head<2>(), kAccelerationTolerance, what));
        EXPECT_NEAR(a3[2], (a3[0] + a3[1]) / 2,
                    kAccelerationTolerance * std::max(1.0, a3.cwiseAbs().maxCoeff()))
            << what;
        if constexpr (!std::is_same_v<T, double>) {
          // d(acceleration)/dx by both routes; the derivative entries reach O(1e3).
          EXPECT_TRUE(MatricesNear(JetJacobian<4>(reduced, x),
                                   JetJacobian<4>(constrained, x).template topRows<2>(),
                                   kAccelerationTolerance, what + " d/dx"));
        }
      }
    }
  }
}

// The model's flow under each control law is the constrained form driven by the torques of
// Eq. (42) / Eq. (43) computed here from the bodies' CoM velocity (and u = 0 when passive).
TYPED_TEST(TorsoBipedEquations, ModelFlowIsTheConstrainedFormUnderEachLaw) {
  using T = TypeParam;
  StateGenerator gen(20);
  for (auto named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    auto& p = named.params;
    if (name == "Degenerate") continue;
    for (const Control law : {Control::kPassive, Control::kUvpdw, Control::kUvpdwU2}) {
      p.control = law;
      const TorsoBiped model(p);
      for (int k = 0; k < kSamples; ++k) {
        Eigen::Vector4d x = gen.Next();
        if (std::abs(x[2] - x[3]) < 0.2) x[2] += 0.5;  // keep clear of thetadot_H = 0
        auto expected = [&](const auto& xs) {
          using S = typename std::decay_t<decltype(xs)>::Scalar;
          const Eigen::Matrix<S, 3, 1> th = BhmAngles<S>(p, xs.template head<2>());
          const Eigen::Matrix<S, 3, 1> thd(xs[2], xs[3], (xs[2] + xs[3]) / 2.0);
          const Eigen::Matrix<S, 3, 1> a = ConstrainedAcceleration<S>(
              MassMatrix<S>(p, th), Bias<S>(p, th, thd), LawTorques<S>(p, xs));
          return Eigen::Matrix<S, 4, 1>(xs[2], xs[3], a[0], a[1]);
        };
        auto flow = [&](const auto& xs) {
          using S = typename std::decay_t<decltype(xs)>::Scalar;
          return model.template Flow<S>(xs);
        };
        const std::string what = name + " " + std::string(ToString(law));
        EXPECT_TRUE(MatricesNear(Values(flow(Lift<T>(x))), Values(expected(Lift<T>(x))),
                                 kAccelerationTolerance, what));
        // The torques of the library's law are the test's.
        EXPECT_TRUE(MatricesNear(Values(HipTorques<T>(p, Lift<T>(x))),
                                 Values(LawTorques<T>(p, Lift<T>(x))), kRoundOff, what + " u"));
        if constexpr (!std::is_same_v<T, double>) {
          EXPECT_TRUE(MatricesNear(JetJacobian<4>(flow, x), JetJacobian<4>(expected, x),
                                   kAccelerationTolerance, what + " Df"));
        }
      }
    }
  }
}

// Eq. (43) is Eq. (42) with the torque on the other joint: S_bar u is the same (Eq. 31).
TEST(TorsoBipedEquationsLaws, Equation43DrivesTheSameReducedInput) {
  TorsoBipedParams p42, p43;
  p43.control = Control::kUvpdwU2;
  StateGenerator gen(21);
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::Vector4d x = gen.Next();
    const Eigen::Vector2d u42 = HipTorques<double>(p42, x), u43 = HipTorques<double>(p43, x);
    EXPECT_EQ(u42[1], 0.0);
    EXPECT_EQ(u43[0], 0.0);
    EXPECT_NEAR(u43[1], -u42[0], kRoundOff * std::max(1.0, std::abs(u42[0])));
    EXPECT_TRUE(MatricesNear(ReducedAcceleration<double>(p43, x, u43),
                             ReducedAcceleration<double>(p42, x, u42), kRoundOff));
  }
}

// Energy of Eq. (20) = kinetic energy of the bodies + potential, and KineticEnergy its part.
TYPED_TEST(TorsoBipedEquations, EnergyIsTheBodiesEnergy) {
  using T = TypeParam;
  StateGenerator gen(22);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d x = gen.Next();
      const Eigen::Vector3d th = BhmAngles<double>(p, x.head<2>());
      const Eigen::Vector3d thd(x[2], x[3], (x[2] + x[3]) / 2);
      const Bodies<double> b = StanceBodies<double>(p, th);
      const double K =
          0.5 * p.m * (b.J_leg1 * thd).squaredNorm() + 0.5 * p.m * (b.J_leg2 * thd).squaredNorm() +
          0.5 * p.m_T * (b.J_torso * thd).squaredNorm() +
          0.5 * p.I * (thd[0] * thd[0] + thd[1] * thd[1]) + 0.5 * p.I_T * thd[2] * thd[2];
      const double E = K + BodyPotential<double>(p, th);
      EXPECT_NEAR(Value(KineticEnergy<T>(p, Lift<T>(x))), K, kRoundOff * std::max(1.0, K)) << name;
      EXPECT_NEAR(Value(Energy<T>(p, Lift<T>(x))), E, kRoundOff * std::max(1.0, std::abs(E)))
          << name;
      EXPECT_TRUE(MatricesNear(Values(HipPosition<T>(p, T(x[0]))), b.hip, kRoundOff, name));
    }
  }
}

}  // namespace
}  // namespace gaitcont::torso_biped
