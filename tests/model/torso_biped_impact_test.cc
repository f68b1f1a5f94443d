// The heel strike of the seed walker (model/torso_biped_impact.h, Eqs. 10-19 of [UVPDW])
// against the constraints written out here and an independent derivation from momentum
// balance: the bodies' velocities come from differentiating their positions (Jets), and two
// angular momenta that the impulses cannot change give the post-impact rates.

#include "gaitcont/model/torso_biped_impact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gaitcont/model/torso_biped_model.h"
#include "gaitcont/sim/hybrid_step.h"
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
using gaitcont::test_util::Values;

// The impact is a linear solve on O(1..10) numbers: round-off with a margin for the 16x16
// saddle-point system's conditioning.
constexpr double kImpactTolerance = 1e-12;
// Random pre-impact states per parameter set for the properties, and for the energy bound.
constexpr int kSamples = 40;
constexpr int kEnergySamples = 2000;

template <class S>
using V2 = Eigen::Matrix<S, 2, 1>;

// A pre-impact state on the guard: theta2 = -theta1 = -alpha, the legs apart.
Eigen::Vector4d RandomPreImpact(StateGenerator* gen) {
  const double alpha = gen->Uniform(0.05, 0.6);
  return Eigen::Vector4d(alpha, -alpha, gen->Uniform(0.2, 2.5), gen->Uniform(-1.5, 2.5));
}

// Positions of the three CoMs, stacked [leg1 leg2 torso] (6), as functions of the two leg
// angles (torso by the BHM). `rolling` 0: leg 1's foot rolls from the origin (the stance
// before impact); 1: leg 2's foot rolls from where it touched down at `th_star` (after).
template <class S>
Eigen::Matrix<S, 6, 1> Positions(const TorsoBipedParams& p, const Eigen::Matrix<S, 2, 1>& th,
                                 int rolling, const Eigen::Vector2d& th_star) {
  using std::cos;
  using std::sin;
  const double R = p.R, aR = p.a - p.R, lR = p.a + p.b - p.R;
  const S th3 = (th[0] + th[1]) / 2.0 + p.psi;
  const V2<S> e1(sin(th[0]), cos(th[0])), e2(sin(th[1]), cos(th[1]));
  V2<S> c1, c2, hip;  // foot-circle centres and the hip
  if (rolling == 0) {
    c1 = V2<S>(R * th[0], S(R));
    hip = c1 + lR * e1;
    c2 = hip - lR * e2;
  } else {
    // Where leg 2's circle centre was at impact, then rolling: x advances by R dth2.
    const double x_touch = R * th_star[0] + lR * (std::sin(th_star[0]) - std::sin(th_star[1]));
    c2 = V2<S>(x_touch + R * (th[1] - th_star[1]), S(R));
    hip = c2 + lR * e2;
    c1 = hip - lR * e1;
  }
  Eigen::Matrix<S, 6, 1> r;
  r << c1 + aR * e1, c2 + aR * e2, hip + p.l_T * V2<S>(sin(th3), cos(th3));
  return r;
}

Eigen::Vector2d Hip(const TorsoBipedParams& p, double th1) {
  return Eigen::Vector2d(p.R * th1 + (p.l() - p.R) * std::sin(th1),
                         p.R + (p.l() - p.R) * std::cos(th1));
}

// The bodies' motion at one instant: positions, velocities, angular rates [leg1 leg2 torso].
struct Motion {
  Eigen::Matrix<double, 6, 1> r, v;
  Eigen::Vector3d w;
};

Motion MotionOf(const TorsoBipedParams& p, const Eigen::Vector2d& th, const Eigen::Vector2d& thd,
                int rolling, const Eigen::Vector2d& th_star) {
  Motion m;
  auto pos = [&](const auto& q) {
    using S = typename std::decay_t<decltype(q)>::Scalar;
    return Positions<S>(p, q, rolling, th_star);
  };
  m.r = pos(th);
  m.v = JetJacobian<2>(pos, th) * thd;  // velocities by differentiating the positions
  m.w << thd[0], thd[1], (thd[0] + thd[1]) / 2;
  return m;
}

double Cross(const Eigen::Vector2d& d, const Eigen::Vector2d& v) {
  // y-component of d x v in the (x, z) plane; positive for a forward (theta-increasing) turn.
  return d[1] * v[0] - d[0] * v[1];
}

// Angular momentum of body i (0, 1 legs; 2 torso) about the point A.
double BodyMomentum(const TorsoBipedParams& p, const Motion& m, int i, const Eigen::Vector2d& A) {
  const double mass = i < 2 ? p.m : p.m_T;
  const double inertia = i < 2 ? p.I : p.I_T;
  return mass * Cross(m.r.segment<2>(2 * i) - A, m.v.segment<2>(2 * i)) + inertia * m.w[i];
}

double Kinetic(const TorsoBipedParams& p, const Motion& m) {
  double K = 0;
  for (int i = 0; i < 3; ++i) {
    const double mass = i < 2 ? p.m : p.m_T;
    const double inertia = i < 2 ? p.I : p.I_T;
    K += 0.5 * mass * m.v.segment<2>(2 * i).squaredNorm() + 0.5 * inertia * m.w[i] * m.w[i];
  }
  return K;
}

// The two quantities no impulse changes:
//  - the total angular momentum about the new contact point (the ground point below the
//    swing foot-circle centre): the ground's impulse acts there, the rest are internal;
//  - 2 H_leg1 + H_torso about the hip: the hip pin's impulses have no moment about it, the
//    BHM's impulsive torques are lambda on each leg and -2 lambda on the torso (J_H^T), and
//    leg 1 leaves the ground.
Eigen::Vector2d ConservedMomenta(const TorsoBipedParams& p, const Motion& m,
                                 const Eigen::Vector2d& contact, const Eigen::Vector2d& hip) {
  const double total = BodyMomentum(p, m, 0, contact) + BodyMomentum(p, m, 1, contact) +
                       BodyMomentum(p, m, 2, contact);
  return Eigen::Vector2d(total, 2 * BodyMomentum(p, m, 0, hip) + BodyMomentum(p, m, 2, hip));
}

// Post-impact rates [thd1+, thd2+] (legs' old labels) from momentum balance.
Eigen::Vector2d MomentumBalanceImpact(const TorsoBipedParams& p, const Eigen::Vector4d& x) {
  const Eigen::Vector2d th = x.head<2>();
  const Eigen::Vector2d hip = Hip(p, th[0]);
  const Eigen::Vector2d contact(hip[0] - (p.l() - p.R) * std::sin(th[1]), 0.0);
  const Eigen::Vector2d before =
      ConservedMomenta(p, MotionOf(p, th, x.tail<2>(), 0, th), contact, hip);
  Eigen::Matrix2d A;  // linear in the post-impact rates
  for (int j = 0; j < 2; ++j) {
    A.col(j) = ConservedMomenta(p, MotionOf(p, th, Eigen::Vector2d::Unit(j), 1, th), contact, hip);
  }
  return A.partialPivLu().solve(before);
}

// After ImpactSaddlePoint all seven rows of Eq. (19) hold, written out from Eqs. (12)-(18);
// and qdot+ is the motion of the bodies with leg 2 rolling.
TEST(TorsoBipedImpact, SaddlePointSatisfiesTheSevenConstraints) {
  StateGenerator gen(31);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    const double lR = p.l() - p.R;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d x = RandomPreImpact(&gen);
      Vec9<double> qd;
      const Eigen::Vector4d xp = ImpactSaddlePoint<double>(p, x, &qd);
      const double th1 = x[0], th2 = x[1];
      Eigen::Matrix<double, 7, 1> residual;
      residual << qd[0] + lR * qd[2] * std::cos(th1) - qd[6],  // Eq. (12)
          qd[1] - lR * qd[2] * std::sin(th1) - qd[7],          // Eq. (13)
          qd[3] + lR * qd[5] * std::cos(th2) - qd[6],          // Eq. (14)
          qd[4] - lR * qd[5] * std::sin(th2) - qd[7],          // Eq. (15)
          qd[3] - p.R * qd[5],                                 // Eq. (16)
          qd[4],                                               // Eq. (17)
          qd[2] + qd[5] - 2 * qd[8];                           // Eq. (18)
      EXPECT_TRUE(MatricesNear(residual, Eigen::Matrix<double, 7, 1>::Zero(), kImpactTolerance,
                               name + " J_I qdot+"));
      EXPECT_EQ(xp[0], x[0]);
      EXPECT_EQ(xp[1], x[1]);
      EXPECT_EQ(xp[2], qd[2]);
      EXPECT_EQ(xp[3], qd[5]);
    }
  }
}

// The null-space Impact equals the saddle point (relabelled), and both equal the momentum
// balance derived here; the relabelled state is back on the section (theta2 = -theta1).
TEST(TorsoBipedImpact, ThreeDerivationsAgree) {
  StateGenerator gen(32);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d x = RandomPreImpact(&gen);
      const Eigen::Vector4d xp = Impact<double>(p, x);
      EXPECT_TRUE(MatricesNear(xp, Relabel<double>(ImpactSaddlePoint<double>(p, x)),
                               kImpactTolerance, name + " null space vs saddle point"));
      const Eigen::Vector2d w = MomentumBalanceImpact(p, x);
      EXPECT_TRUE(MatricesNear(xp, Eigen::Vector4d(x[1], x[0], w[1], w[0]), kImpactTolerance,
                               name + " vs momentum balance"));
      EXPECT_EQ(xp[1], -xp[0]) << name;
    }
  }
}

// The bodies do not jump: with leg 2 on the ground (theta2 = -theta1) the post-impact
// kinematics place every body where the pre-impact kinematics do. This is what makes the
// momentum-balance oracle valid.
TEST(TorsoBipedImpact, OracleKinematicsAreContinuousAtTheGuard) {
  StateGenerator gen(33);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d x = RandomPreImpact(&gen);
      const Eigen::Vector2d th = x.head<2>();
      EXPECT_TRUE(MatricesNear(Positions<double>(p, th, 1, th), Positions<double>(p, th, 0, th),
                               1e-15, name));
    }
  }
}

// The impact takes energy, never gives it: kinetic energy after <= before over many random
// pre-impact states, and the loss is the kinetic energy of the velocity jump (Carnot's
// theorem for a plastic impact: Mbar (qdot+ - qdot-) is orthogonal to every admissible qdot+).
// The library's KineticEnergy of the relabelled state is the bodies' energy after impact.
TEST(TorsoBipedImpact, NeverAddsEnergyAndLosesTheJumpsEnergy) {
  StateGenerator gen(34);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    double max_gain = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < kEnergySamples; ++k) {
      const Eigen::Vector4d x = RandomPreImpact(&gen);
      const Eigen::Vector2d th = x.head<2>();
      const Eigen::Vector4d xp = Impact<double>(p, x);
      const Motion before = MotionOf(p, th, x.tail<2>(), 0, th);
      const Motion after = MotionOf(p, th, Eigen::Vector2d(xp[3], xp[2]), 1, th);
      const double K0 = Kinetic(p, before), K1 = Kinetic(p, after);
      Motion jump = before;
      jump.v -= after.v;
      jump.w -= after.w;
      ASSERT_LE(K1, K0 * (1 + kImpactTolerance)) << name << " x- = " << x.transpose();
      max_gain = std::max(max_gain, (K1 - K0) / K0);
      EXPECT_NEAR(K0 - K1, Kinetic(p, jump), kImpactTolerance * K0) << name;
      EXPECT_NEAR(KineticEnergy<double>(p, x), K0, kImpactTolerance * K0) << name;
      EXPECT_NEAR(KineticEnergy<double>(p, xp), K1, kImpactTolerance * K0) << name;
    }
    RecordProperty(name + "_max_relative_energy_change", fmt::format("{:.3e}", max_gain));
  }
}

// On a real heel strike (the guard located by the simulation) the same holds.
TEST(TorsoBipedImpact, AtASimulatedHeelStrike) {
  const TorsoBiped model(TorsoBipedParams{});
  const StepRecord r = SimulateStep(model, model.Embed(model.DefaultStart()), IntegratorOptions{});
  ASSERT_TRUE(r.ok()) << r.message;
  const Eigen::Vector4d x = r.x_minus;
  const Eigen::Vector4d xp = r.x_plus;
  EXPECT_TRUE(MatricesNear(xp, Relabel<double>(ImpactSaddlePoint<double>(model.params(), x)),
                           kImpactTolerance, "saddle point"));
  const Eigen::Vector2d w = MomentumBalanceImpact(model.params(), x);
  EXPECT_TRUE(MatricesNear(xp.tail<2>(), Eigen::Vector2d(w[1], w[0]), kImpactTolerance,
                           "momentum balance"));
  // Back on the section to the guard's tolerance (the heel strike is located to ~1e-14).
  EXPECT_NEAR(xp[1], -xp[0], 1e-12);
  EXPECT_LT(r.figures.energy_plus, r.figures.energy_minus);
}

// The reset's Jets (used for the exact Floquet multipliers) carry the impact's derivative:
// against central differences of the double impact, off the guard too (the map is smooth).
TEST(TorsoBipedImpact, JetDerivativeMatchesCentralDifferences) {
  StateGenerator gen(35);
  for (const auto& named : AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d x = RandomPreImpact(&gen) + Eigen::Vector4d(0.0, 0.05, 0.0, 0.0);
      auto impact = [&](const auto& xs) {
        using S = typename std::decay_t<decltype(xs)>::Scalar;
        return Impact<S>(p, xs);
      };
      // Jet arithmetic orders some operations differently: a few ulps.
      EXPECT_TRUE(MatricesNear(Values(impact(Lift<Jet4>(x))), impact(x), 1e-14, name));
      EXPECT_TRUE(MatricesNear(JetJacobian<4>(impact, x), Flavour<double>::Jacobian<4>(impact, x),
                               Flavour<double>::kDerivativeTolerance, name));
    }
  }
}

}  // namespace
}  // namespace gaitcont::torso_biped
