// The seed model on a slope in its compass-gait limit (R = 0, I = I_T = 0, l_T = 0: the torso
// is a point mass m_T = m_H at the hip, the bisecting hip carries no inertia) is the
// compass-gait biped of Goswami, Thuilot and Espiau [Goswami96]. Checked against
//  - an independent compass-gait model written from the textbook equations
//    (examples/own_model/compass_gait.h, the model of the plugin example)
//    (data/benchmarks/compass_gait.yaml, conventions: M(q) qdd + C(q, qd) qd = tau_g in
//    Goswami's angles, the impact from the two angular-momentum balances), equation by
//    equation and gait by gait;
//  - the values of compass_gait.yaml (mostly `reproduced`, some `unverified`: said so below);
//  - the slope's frame conversion: a link's angle from the true vertical is theta + gamma.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ceres/jet.h>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchmarks.h"
#include "examples/own_model/compass_gait.h"
#include "gaitcont/model/torso_biped_impact.h"
#include "gaitcont/model/torso_biped_model.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/model_return_map.h"
#include "model/test_util.h"

namespace gaitcont {
namespace {

using ::gaitcont::test_util::MatricesNear;
using ::gaitcont::testing::BenchmarkValue;
using ::gaitcont::testing::Complexes;
using ::gaitcont::testing::Doubles;
using ::gaitcont::testing::MultiplierError;

constexpr double kSlope = 3.0 * std::numbers::pi / 180;  // compass_gait.yaml: phi_deg 3.0
constexpr double kRtol = 1e-12;
constexpr double kAtol = 1e-14;
// Two codings of the same equations agree to round-off: |qdd| ~ 10 rad/s^2 at 1e-15 relative.
constexpr double kEquationTolerance = 1e-12;
// The tolerance asked between the seed model and the independent compass gait (both
// integrated at kRtol; measured 1e-13 in the fixed points).
constexpr double kIndependentTolerance = 1e-9;
// Newton stops at ||P(z) - z|| <= 1e-12 (rates ~1 rad/s); with |1 - mu| >= 0.8 the fixed
// point is within ~2e-12 of the map's own.
constexpr double kResidualTolerance = 1e-12;
// compass_gait.yaml's reproduced states and times: 10 decimals printed (5e-11 rounding) from
// an RK4 whose two step sizes agree to 1e-10: 2e-10 covers both.
constexpr double kReproducedTenDigits = 2e-10;
// Its reproduced multipliers: 6 decimals printed (5e-7 rounding) from central differences
// with delta = 1e-6: checked at 1e-6.
constexpr double kReproducedSixDigits = 1e-6;
// Four printed decimals (the Spong-style state): half a unit of the last digit.
constexpr double kFourDecimals = 5e-5;

// ---------------------------------------------------------------------------------------
// The independent compass gait (examples/own_model/compass_gait.h, the model of the plugin
// example), in Goswami's / Spong's coordinates (compass_gait.yaml, angles_reproduction):
// q = [q_st, q_sw] from the TRUE vertical.

using CompassGaitParams = own_model::CompassGaitParams;
using GoswamiCompassGait = own_model::CompassGait;
static_assert(own_model::kDefaultSlope == kSlope);

// ---------------------------------------------------------------------------------------
// The seed model's compass-gait limit, and the conversion between the two coordinate sets:
// theta (from the slope normal, leaning forward positive) = -q - gamma.

TorsoBipedParams CompassLimit(double g = 9.81) {
  TorsoBipedParams p;
  p.m = 5.0;
  p.m_T = 10.0;  // the hip mass m_H: a point torso at the hip
  p.I = 0.0;
  p.I_T = 0.0;
  p.a = 0.5;
  p.b = 0.5;
  p.l_T = 0.0;
  p.R = 0.0;
  p.psi = 0.0;
  p.gamma = kSlope;
  p.g = g;
  p.control = Control::kPassive;
  return p;
}

Eigen::Vector4d ToGoswami(const Eigen::Vector4d& theta, double gamma) {
  return {-theta[0] - gamma, -theta[1] - gamma, -theta[2], -theta[3]};
}
Eigen::Vector4d FromGoswami(const Eigen::Vector4d& q, double gamma) {
  return {-q[0] - gamma, -q[1] - gamma, -q[2], -q[3]};
}
// Section coordinates (theta1, thetadot1, thetadot2) <-> (q_st, qdot_st, qdot_sw).
SectionVector SeedSectionFromGoswami(const SectionVector& zq, double gamma) {
  SectionVector z(3);
  z << -zq[0] - gamma, -zq[1], -zq[2];
  return z;
}

IntegratorOptions Accurate() {
  IntegratorOptions o;
  o.rtol = kRtol;
  o.atol = kAtol;
  return o;
}

template <class M>
ModelReturnMap<M> MakeMap(const typename M::Params& p) {
  ModelReturnMap<M> map(p);
  map.set_integrator(Accurate());
  return map;
}

FixedPointSummary Solve(const ReturnMap& map, const SectionVector& guess) {
  FixedPointOptions o;
  o.jacobian = JacobianMethod::kExact;
  o.residual_tolerance = kResidualTolerance;
  o.initial_guess = guess;
  return FindFixedPoint(map, o);
}

// A rough post-impact start near the 3-degree gait (not a published number): the stance leg
// 0.25 rad behind the normal, rates of the order of sqrt(g/l).
SectionVector RoughSeedGuess() {
  SectionVector z(3);
  z << -0.25, 1.0, 0.3;
  return z;
}

TEST(CompassGait, DegenerateLimitsAreAccepted) {
  EXPECT_NO_THROW(TorsoBiped{CompassLimit()});
  EXPECT_NO_THROW(ModelReturnMap<TorsoBiped>{CompassLimit()});
}

TEST(CompassGait, SlopeFrameConversion) {
  // Angles are from the slope normal; the true vertical is at theta = -gamma (a link's angle
  // from the true vertical is theta + gamma). With point feet, a walker standing with both
  // legs truly vertical and at rest is in equilibrium; one standing along the slope normal
  // topples forward (downhill, theta increasing).
  const TorsoBiped w(CompassLimit());
  const Eigen::Vector4d upright(-kSlope, -kSlope, 0.0, 0.0);
  EXPECT_TRUE(MatricesNear(w.Flow<double>(upright), Eigen::Vector4d::Zero(), 1e-15, "upright"));
  const Eigen::Vector4d normal(0.0, 0.0, 0.0, 0.0);
  const Eigen::Vector4d f = w.Flow<double>(normal);
  EXPECT_GT(f[2], 0.0);
  // The independent model in Goswami's coordinates: q = -theta - gamma, so the vertical is
  // q = 0 and the slope-normal stance is q = -gamma; it must topple the same way (qdd < 0).
  const GoswamiCompassGait cg(CompassGaitParams{});
  EXPECT_TRUE(MatricesNear(cg.Flow<double>(ToGoswami(upright, kSlope)), Eigen::Vector4d::Zero(),
                           1e-15, "upright, Goswami"));
  EXPECT_LT(cg.Flow<double>(ToGoswami(normal, kSlope))[2], 0.0);
  // The heel-strike conditions coincide: theta1 + theta2 = 0 <=> q_st + q_sw + 2 gamma = 0.
  const Eigen::Vector4d strike(0.27, -0.27, 1.5, 1.8);
  EXPECT_NEAR(cg.Guard(ToGoswami(strike, kSlope)), w.Guard(strike), 1e-15);
}

TEST(CompassGait, EquationsAgreeWithTheIndependentModel) {
  // The seed's stance flow and impact in the compass-gait limit against Goswami's equations,
  // at seeded random states: qdd = -thetadd, and the impacts agree after conversion.
  const TorsoBiped w(CompassLimit());
  const GoswamiCompassGait cg(CompassGaitParams{});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), rate(-2.0, 2.0);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector4d x(angle(rng), angle(rng), rate(rng), rate(rng));
    const Eigen::Vector4d fs = w.Flow<double>(x);
    const Eigen::Vector4d fq = cg.Flow<double>(ToGoswami(x, kSlope));
    EXPECT_TRUE(MatricesNear(Eigen::Vector4d(-fq[0], -fq[1], -fq[2], -fq[3]), fs,
                             kEquationTolerance, "flow"));
    // A pre-impact state on the guard: theta2 = -theta1 with theta1 > 0.
    const double th = std::abs(angle(rng)) + 0.05;
    const Eigen::Vector4d xm(th, -th, rate(rng), rate(rng));
    const Eigen::Vector4d ps = w.Reset<double>(xm);
    const Eigen::Vector4d pq = FromGoswami(cg.Reset<double>(ToGoswami(xm, kSlope)), kSlope);
    EXPECT_TRUE(MatricesNear(pq, ps, kEquationTolerance, "impact"));
  }
}

// The 3-degree gait of both models, solved from rough starts.
struct BothGaits {
  ModelReturnMap<TorsoBiped> seed;
  ModelReturnMap<GoswamiCompassGait> goswami;
  FixedPointSummary s, q;
};

BothGaits SolveBoth(double g) {
  CompassGaitParams cp;
  cp.g = g;
  BothGaits b{MakeMap<TorsoBiped>(CompassLimit(g)), MakeMap<GoswamiCompassGait>(cp), {}, {}};
  b.s = Solve(b.seed, RoughSeedGuess());
  SectionVector zq(3);
  const SectionVector zs = RoughSeedGuess();
  zq << -zs[0] - kSlope, -zs[1], -zs[2];
  b.q = Solve(b.goswami, zq);
  return b;
}

TEST(CompassGait, SeedGaitEqualsTheIndependentCompassGait) {
  const BothGaits b = SolveBoth(9.81);
  ASSERT_TRUE(b.s.IsSolutionUsable()) << b.s.FullReport();
  ASSERT_TRUE(b.q.IsSolutionUsable()) << b.q.FullReport();
  const SectionVector zq_as_seed = SeedSectionFromGoswami(b.q.z, kSlope);
  EXPECT_TRUE(MatricesNear(b.s.z, zq_as_seed, kIndependentTolerance, "fixed points"));
  EXPECT_NEAR(b.s.record.duration, b.q.record.duration, kIndependentTolerance);
  const FloquetResult fs = ComputeFloquet(b.seed, b.s.z, FloquetMethod::kExact);
  const FloquetResult fq = ComputeFloquet(b.goswami, b.q.z, FloquetMethod::kExact);
  ASSERT_TRUE(fs.ok && fq.ok);
  std::vector<std::complex<double>> mq;
  for (const auto& m : fq.multipliers) mq.emplace_back(m.re, m.im);
  EXPECT_LE(MultiplierError(fs.multipliers, mq), kIndependentTolerance);
  std::printf("[ measured ] seed vs independent: |z| %.1e, |T| %.1e, multipliers %.1e\n",
              (b.s.z - zq_as_seed).lpNorm<Eigen::Infinity>(),
              std::abs(b.s.record.duration - b.q.record.duration),
              MultiplierError(fs.multipliers, mq));
}

TEST(CompassGait, PsiHasNoEffectWithAPointTorsoAtTheHip) {
  // l_T = 0 and I_T = 0: the bisecting hip mechanism carries no inertia, and the torso offset
  // psi multiplies only m_T l_T terms (exactly 0): the gait is identical to the last bit.
  TorsoBipedParams p = CompassLimit();
  const auto a = MakeMap<TorsoBiped>(p);
  p.psi = 0.4;
  const auto b = MakeMap<TorsoBiped>(p);
  const FixedPointSummary sa = Solve(a, RoughSeedGuess());
  const FixedPointSummary sb = Solve(b, RoughSeedGuess());
  ASSERT_TRUE(sa.IsSolutionUsable() && sb.IsSolutionUsable());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sa.z[i], sb.z[i]) << i;
  EXPECT_EQ(sa.record.duration, sb.record.duration);
  const FloquetResult fa = ComputeFloquet(a, sa.z, FloquetMethod::kExact);
  const FloquetResult fb = ComputeFloquet(b, sb.z, FloquetMethod::kExact);
  EXPECT_TRUE(MatricesNear(fa.jacobian, fb.jacobian, 0.0, "DP with psi = 0 and 0.4"));
}

TEST(CompassGait, GaitMatchesTheBenchmarkValues) {
  const BothGaits b = SolveBoth(9.81);
  ASSERT_TRUE(b.s.IsSolutionUsable()) << b.s.FullReport();
  const YAML::Node v = BenchmarkValue("compass_gait.yaml", "fixed_point_3deg_reproduced");
  // Status `reproduced`: computed for the yaml by an independent RK4 code, not published.
  ASSERT_EQ(v["status"].as<std::string>(), "reproduced");
  ASSERT_EQ(v["phi_deg"].as<double>(), 3.0);
  // Our post-impact and pre-impact states in Goswami's coordinates.
  const Eigen::Vector4d post = ToGoswami(Eigen::Vector4d(b.seed.Embed(b.s.z)), kSlope);
  const Eigen::Vector4d pre = ToGoswami(Eigen::Vector4d(b.s.record.x_minus), kSlope);
  const std::vector<double> post_ref = Doubles(v["post_impact_g_9_81"]);
  const std::vector<double> pre_ref = Doubles(v["pre_impact_g_9_81"]);
  EXPECT_TRUE(MatricesNear(post, Eigen::Vector4d(post_ref.data()), kReproducedTenDigits, "post"));
  EXPECT_TRUE(MatricesNear(pre, Eigen::Vector4d(pre_ref.data()), kReproducedTenDigits, "pre"));
  EXPECT_NEAR(b.s.record.figures.alpha, v["half_interleg_angle_rad"].as<double>(),
              kReproducedTenDigits);
  EXPECT_NEAR(b.s.record.duration, v["step_period_s"]["g_9_81"].as<double>(), kReproducedTenDigits);
  // One-step multipliers (reproduced, 6 digits): the complex pair and the real one; the
  // yaml's fourth (structural, 4-D section) is absent from our 3-D section.
  const FloquetResult f = ComputeFloquet(b.seed, b.s.z, FloquetMethod::kExact);
  ASSERT_TRUE(f.ok);
  std::vector<std::complex<double>> ref;
  for (const auto& m : Complexes(v["multipliers_one_step_map"])) {
    if (std::abs(m) > 0) ref.push_back(m);
  }
  ASSERT_EQ(ref.size(), 3u);
  EXPECT_LE(MultiplierError(f.multipliers, ref), kReproducedSixDigits);
  EXPECT_TRUE(f.stable());
  // Goswami's printed |eigenvalues| 0.332 (x2), 0.014 (unverified; only consistent with the
  // two-step map, yaml caution 4): the squared pair modulus 0.3363 agrees to the yaml's 2%;
  // the real one (0.0173 against 0.014, 24% off) is not a usable reference.
  const YAML::Node gv = BenchmarkValue("compass_gait.yaml", "goswami_eigenvalues_3deg");
  EXPECT_EQ(gv["status"].as<std::string>(), "unverified");
  const double pair_two_step = f.multipliers[0].abs * f.multipliers[0].abs;
  EXPECT_NEAR(pair_two_step, Doubles(gv["abs_eigenvalues"])[0], 0.02 * pair_two_step);
  // The digitized figures of RR-2996 (unverified, +-2%): T = 0.735 s, alpha = 15.5 deg.
  const YAML::Node dg =
      BenchmarkValue("compass_gait.yaml", "goswami_gait_quantities_3deg_digitized");
  EXPECT_NEAR(b.s.record.duration, dg["step_period_s"].as<double>(), 0.02 * 0.735);
  EXPECT_NEAR(b.s.record.figures.alpha * 180 / std::numbers::pi,
              dg["half_interleg_angle_deg"].as<double>(), 0.02 * 15.5);
  std::printf(
      "[ measured ] 3 deg, g = 9.81: |post - yaml| = %.1e, |pre - yaml| = %.1e, "
      "|T - yaml| = %.1e, |alpha - yaml| = %.1e, multipliers %.1e; T = %.10f, "
      "two-step pair %.4f\n",
      (post - Eigen::Vector4d(post_ref.data())).lpNorm<Eigen::Infinity>(),
      (pre - Eigen::Vector4d(pre_ref.data())).lpNorm<Eigen::Infinity>(),
      std::abs(b.s.record.duration - v["step_period_s"]["g_9_81"].as<double>()),
      std::abs(b.s.record.figures.alpha - v["half_interleg_angle_rad"].as<double>()),
      MultiplierError(f.multipliers, ref), b.s.record.duration, pair_two_step);
}

TEST(CompassGait, GaitMatchesTheSpongStyleStateAtG98) {
  // [0.2187, -0.3234, -1.0918, -0.3772] at g = 9.8 (TheCoolKidsTable/CompassGait, attributed
  // to Spong et al. 2007; status unverified, reproduced exactly in the yaml) and the yaml's
  // 10-digit reproduction at g = 9.8.
  const BothGaits b = SolveBoth(9.8);
  ASSERT_TRUE(b.s.IsSolutionUsable()) << b.s.FullReport();
  const Eigen::Vector4d post = ToGoswami(Eigen::Vector4d(b.seed.Embed(b.s.z)), kSlope);
  const YAML::Node sp = BenchmarkValue("compass_gait.yaml", "fixed_point_3deg_spong_style");
  EXPECT_EQ(sp["status"].as<std::string>(), "unverified");
  ASSERT_EQ(sp["g"].as<double>(), 9.8);
  EXPECT_TRUE(MatricesNear(post, Eigen::Vector4d(Doubles(sp["state"]).data()), kFourDecimals,
                           "Spong-style state"));
  const YAML::Node v = BenchmarkValue("compass_gait.yaml", "fixed_point_3deg_reproduced");
  EXPECT_TRUE(MatricesNear(post, Eigen::Vector4d(Doubles(v["post_impact_g_9_8"]).data()),
                           kReproducedTenDigits, "post, g = 9.8"));
  EXPECT_NEAR(b.s.record.duration, v["step_period_s"]["g_9_8"].as<double>(), kReproducedTenDigits);
  // Angles, alpha and multipliers do not depend on g (yaml: conventions.gravity).
  const BothGaits c = SolveBoth(9.81);
  ASSERT_TRUE(c.s.IsSolutionUsable());
  EXPECT_NEAR(b.s.z[0], c.s.z[0], 1e-11);
  EXPECT_NEAR(b.s.z[1] / std::sqrt(9.8), c.s.z[1] / std::sqrt(9.81), 1e-11);
  std::printf(
      "[ measured ] 3 deg, g = 9.8: |post - Spong-style| = %.1e, |post - yaml| = %.1e\n",
      (post - Eigen::Vector4d(Doubles(sp["state"]).data())).lpNorm<Eigen::Infinity>(),
      (post - Eigen::Vector4d(Doubles(v["post_impact_g_9_8"]).data())).lpNorm<Eigen::Infinity>());
}

}  // namespace
}  // namespace gaitcont
