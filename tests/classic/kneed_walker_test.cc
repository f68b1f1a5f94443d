// The kneed passive walker (model/kneed_walker.h) validated by its physics, the multi-phase
// step of the core (sim/hybrid_step.h) with it:
//  - the energy the knee strike and the heel strike take equals the potential energy the
//    slope releases per step, on the periodic gait;
//  - each impact keeps the angular momenta no impulse acts on [McGeer 1990; Hsu Chen 2007];
//  - with the knee locked it is the compass gait of compass_gait.yaml;
//  - the exact multipliers (variational equations, saltation at both guards, the resets'
//    Jacobians chained) agree with Ridders' and plain central differences;
//  - the multi-phase step equals its phases run one by one;
//  - the values of kneed_walker.yaml (reproduced by this code: no published digits were
//    found offline).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "benchmarks.h"
#include "gaitcont/model/kneed_walker.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/model_return_map.h"
#include "gaitcont/poincare/ridders_jacobian.h"
#include "model/test_util.h"

namespace gaitcont {
namespace {

using ::gaitcont::test_util::MatricesNear;
using ::gaitcont::testing::BenchmarkValue;
using ::gaitcont::testing::Complexes;
using ::gaitcont::testing::Doubles;
using ::gaitcont::testing::MultiplierError;

using State = KneedWalker::State;

constexpr double kRtol = 1e-12;
constexpr double kAtol = 1e-14;
// Energy balance per step, relative to the energy released: the fixed point is periodic to
// ||P(z) - z|| <= 1e-12 (rates ~1 rad/s, energies ~1 J per rad/s), each phase conserves
// energy to the integration's 1e-12, and the balance subtracts energies ~10x the released
// ~0.07 J: ~1e-11 relative, inside the 1e-10 asked.
constexpr double kEnergyBalance = 1e-10;
// An impact solves a 2x2 linear system for the post-impact rates: the momenta it keeps agree
// to round-off, a few 1e-16 of the momenta times the system's condition (< 1e3 here).
constexpr double kMomentumTolerance = 1e-13;
// The compass-gait values of compass_gait.yaml: its 10-decimal states from an RK4 whose two
// step sizes agree to 1e-10 (as in compass_gait_test.cc), its 6-decimal multipliers.
constexpr double kReproducedTenDigits = 2e-10;
constexpr double kReproducedSixDigits = 1e-6;
// Exact multipliers against Ridders' extrapolated differences: the map is smooth to the
// integration's ~1e-12, which Ridders divides by its large first step (0.1): ~1e-10 in DP,
// measured ~1e-10 (printed); 1e-8 leaves room across compilers and libms. Against plain
// central differences (step 0.05 cbrt(rtol) = 5e-6, noise 1e-12 / 5e-6 = 2e-7, truncation
// h^2 |P'''| ~ 3e-11): 1e-6.
constexpr double kRiddersTolerance = 1e-8;
constexpr double kCentralTolerance = 1e-6;
// The multi-phase step and its phases run one by one perform the same operations on the
// same numbers except for the time offset of the second phase's time limit: bit for bit.
constexpr double kSamePhases = 0.0;
// The gait's values in kneed_walker.yaml: printed to 10 significant digits.
constexpr double kYamlDigits = 1e-9;

IntegratorOptions Accurate() {
  IntegratorOptions o;
  o.rtol = kRtol;
  o.atol = kAtol;
  return o;
}

ModelReturnMap<KneedWalker> MakeMap(const KneedWalkerParams& p) {
  ModelReturnMap<KneedWalker> map(p);
  map.set_integrator(Accurate());
  return map;
}

FixedPointSummary Solve(const ReturnMap& map, std::optional<SectionVector> guess = {}) {
  FixedPointOptions o;
  o.jacobian = JacobianMethod::kExact;
  o.residual_tolerance = 1e-12;
  o.initial_guess = std::move(guess);
  return FindFixedPoint(map, o);
}

// The default walker's gait, found by walking from the default start and Newton.
struct DefaultGait {
  ModelReturnMap<KneedWalker> map = MakeMap(KneedWalkerParams{});
  FixedPointSummary fp = Solve(map);
};
const DefaultGait& Gait() {
  static const DefaultGait gait;
  return gait;
}

// The events of one step from x0: the knee strike's and the heel strike's records.
struct Impacts {
  StepRecord knee, heel;
};
Impacts PhasesOf(const KneedWalker& w, const State& x0) {
  Impacts r;
  r.knee = SimulatePhase(w, KneedWalker::kFreeKnee, x0, Accurate());
  r.heel = SimulatePhase(w, KneedWalker::kLockedKnee, State(r.knee.x_plus), Accurate());
  return r;
}

TEST(KneedWalker, FindsItsGaitByWalkingFromTheDefaultStart) {
  const DefaultGait& g = Gait();
  ASSERT_TRUE(g.fp.IsSolutionUsable()) << g.fp.FullReport();
  const StepRecord r = g.map.Evaluate(g.fp.z, StepExtras{});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LE((r.z_next - g.fp.z).lpNorm<Eigen::Infinity>(), 1e-11);
  std::printf("[ measured ] gait z* = (%.10f, %.10f, %.10f), T = %.10f s, alpha = %.10f\n",
              g.fp.z[0], g.fp.z[1], g.fp.z[2], r.duration, r.figures.alpha);
  // The gait finder gets there from the parameters alone (References, DefaultStart).
  const GaitResult gr = SolveGait(g.map, GaitOptions{});
  ASSERT_TRUE(gr.fixed_point.IsSolutionUsable()) << gr.fixed_point.FullReport();
  EXPECT_LE((gr.fixed_point.z - g.fp.z).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(KneedWalker, EnergyLostAtTheImpactsEqualsThePotentialEnergyReleased) {
  const DefaultGait& g = Gait();
  ASSERT_TRUE(g.fp.IsSolutionUsable()) << g.fp.FullReport();
  const KneedWalker& w = g.map.model();
  const Impacts im = PhasesOf(w, w.Embed(g.fp.z));
  ASSERT_TRUE(im.knee.ok() && im.heel.ok()) << im.knee.message << im.heel.message;
  const double knee_loss = w.KineticEnergy(im.knee.x_minus) - w.KineticEnergy(im.knee.x_plus);
  const double heel_loss = w.KineticEnergy(im.heel.x_minus) - w.KineticEnergy(im.heel.x_plus);
  EXPECT_GT(knee_loss, 0.0);
  EXPECT_GT(heel_loss, 0.0);
  const KneedWalkerParams& p = w.params();
  // The new contact lies d down the slope, d sin(gamma) lower: M g d sin(gamma) released.
  const double d = w.SwingFootProgress(im.heel.x_minus);
  const double released = p.total_mass() * p.g * d * std::sin(p.gamma);
  const double rel = std::abs(knee_loss + heel_loss - released) / released;
  EXPECT_LE(rel, kEnergyBalance);
  std::printf(
      "[ measured ] knee strike %.12f J, heel strike %.12f J, released %.12f J: "
      "relative balance %.1e\n",
      knee_loss, heel_loss, released, rel);
  // Each phase conserves the mechanical energy.
  StepExtras extras;
  extras.track_invariant = true;
  const StepRecord r = SimulateStep(w, w.Embed(g.fp.z), Accurate(), extras);
  EXPECT_LE(r.invariant_drift, 1e-10);
  // The step's figures see the heel strike's loss.
  EXPECT_NEAR(r.impact_energy_loss(), heel_loss, 1e-14);
}

TEST(KneedWalker, ImpactsKeepTheAngularMomenta) {
  const DefaultGait& g = Gait();
  ASSERT_TRUE(g.fp.IsSolutionUsable());
  const KneedWalker& w = g.map.model();
  const Impacts im = PhasesOf(w, w.Embed(g.fp.z));
  ASSERT_TRUE(im.knee.ok() && im.heel.ok());
  const std::array<double, 3> foot{0.0, 0.0, 0.0};
  auto near = [](double a, double b) {
    return std::abs(a - b) <= kMomentumTolerance * std::max(1.0, std::abs(a));
  };
  // Knee strike: the whole walker about the stance foot; the swing leg about the hip; the
  // configuration unchanged, thigh and shank at one rate after it.
  const State km = im.knee.x_minus, kp = im.knee.x_plus;
  const double all_m = w.AngularMomentum(km, {0, 1, 2, 3, 4}, foot);
  const double all_p = w.AngularMomentum(kp, {0, 1, 2, 3, 4}, foot);
  const double sw_m = w.AngularMomentum(km, {3, 4}, w.Hip());
  const double sw_p = w.AngularMomentum(kp, {3, 4}, w.Hip());
  EXPECT_PRED2(near, all_m, all_p);
  EXPECT_PRED2(near, sw_m, sw_p);
  EXPECT_EQ(kp.head<3>(), km.head<3>());
  EXPECT_EQ(kp[4], kp[5]);
  EXPECT_GT(km[5] - km[4], 0.0);  // the shank passes the thigh: q3' > q2' at the strike
  // Heel strike: the whole walker about the new contact (the old swing foot, then the new
  // stance foot); the trailing leg (old stance leg, then new swing leg) about the hip.
  const State hm = im.heel.x_minus, hp = im.heel.x_plus;
  EXPECT_PRED2(near, w.AngularMomentum(hm, {0, 1, 2, 3, 4}, w.SwingFoot()),
               w.AngularMomentum(hp, {0, 1, 2, 3, 4}, foot));
  EXPECT_PRED2(near, w.AngularMomentum(hm, {0, 1}, w.Hip()),
               w.AngularMomentum(hp, {3, 4}, w.Hip()));
  std::printf("[ measured ] knee strike: H_foot %.15f -> %.15f, H_swing/hip %.15f -> %.15f\n",
              all_m, all_p, sw_m, sw_p);
}

// Compass gait: m = 5 kg at a = b = 0.5 m, m_H = 10 kg, l = 1 m, phi = 3 deg, g = 9.81
// (compass_gait.yaml). The leg's mass as the thigh's at the knee, a massless shank, the knee
// locked: phase 1 alone, the compass gait's flow and impact.
KneedWalkerParams CompassGait() {
  KneedWalkerParams p;
  p.m_H = 10.0;
  p.m_t = 5.0;
  p.m_s = 0.0;
  p.l_t = 0.5;
  p.l_s = 0.5;
  p.c_t = 0.5;
  p.c_s = 0.0;
  p.gamma = 3.0 * std::numbers::pi / 180;
  p.g = 9.81;
  p.knee_locked = true;
  return p;
}

TEST(KneedWalker, WithTheKneeLockedIsTheCompassGait) {
  const auto map = MakeMap(CompassGait());
  SectionVector guess(3);
  guess << 0.2, -1.0, -0.4;
  const FixedPointSummary fp = Solve(map, guess);
  ASSERT_TRUE(fp.IsSolutionUsable()) << fp.FullReport();
  const YAML::Node v = BenchmarkValue("compass_gait.yaml", "fixed_point_3deg_reproduced");
  const std::vector<double> post = Doubles(v["post_impact_g_9_81"]);
  const std::vector<double> pre = Doubles(v["pre_impact_g_9_81"]);
  const State x = map.Embed(fp.z);
  // [q_st, q_sw, qdot_st, qdot_sw]: the kneed walker's q1, q2 (= q3), q1', q2' (= q3').
  EXPECT_TRUE(MatricesNear(Eigen::Vector4d(x[0], x[1], x[3], x[4]), Eigen::Vector4d(post.data()),
                           kReproducedTenDigits, "post-impact"));
  const StepRecord r = map.Evaluate(fp.z, StepExtras{});
  ASSERT_TRUE(r.ok());
  const Eigen::Vector4d x_pre(r.x_minus[0], r.x_minus[1], r.x_minus[3], r.x_minus[4]);
  EXPECT_TRUE(MatricesNear(x_pre, Eigen::Vector4d(pre.data()), kReproducedTenDigits, "pre"));
  EXPECT_NEAR(r.duration, v["step_period_s"]["g_9_81"].as<double>(), kReproducedTenDigits);
  EXPECT_NEAR(r.figures.alpha, v["half_interleg_angle_rad"].as<double>(), kReproducedTenDigits);
  const FloquetResult f = ComputeFloquet(map, fp.z, FloquetMethod::kExact);
  ASSERT_TRUE(f.ok) << f.message;
  // The 3-D section has the three non-structural multipliers of the 4x4 one-step map.
  std::vector<std::complex<double>> ref = Complexes(v["multipliers_one_step_map"]);
  ref.pop_back();  // the structural zero
  EXPECT_LE(MultiplierError(f.multipliers, ref), kReproducedSixDigits);
  std::printf("[ measured ] locked knee vs compass gait: |z| %.1e, multipliers %.1e\n",
              (Eigen::Vector4d(x[0], x[1], x[3], x[4]) - Eigen::Vector4d(post.data()))
                  .lpNorm<Eigen::Infinity>(),
              MultiplierError(f.multipliers, ref));
}

TEST(KneedWalker, ExactMultipliersAgreeWithFiniteDifferences) {
  const DefaultGait& g = Gait();
  ASSERT_TRUE(g.fp.IsSolutionUsable());
  const FloquetResult exact = ComputeFloquet(g.map, g.fp.z, FloquetMethod::kExact);
  const FloquetResult central = ComputeFloquet(g.map, g.fp.z, FloquetMethod::kFiniteDifference);
  const FloquetResult ridders = ComputeFloquetRidders(g.map, g.fp.z);
  ASSERT_TRUE(exact.ok && central.ok && ridders.ok)
      << exact.message << central.message << ridders.message;
  const double dr = (exact.jacobian - ridders.jacobian).lpNorm<Eigen::Infinity>();
  const double dc = (exact.jacobian - central.jacobian).lpNorm<Eigen::Infinity>();
  EXPECT_LE(dr, kRiddersTolerance);
  EXPECT_LE(dc, kCentralTolerance);
  std::vector<std::complex<double>> mr;
  for (const auto& m : ridders.multipliers) mr.emplace_back(m.re, m.im);
  EXPECT_LE(MultiplierError(exact.multipliers, mr), kRiddersTolerance);
  std::printf("[ measured ] |DP exact - Ridders| %.1e, |DP exact - central| %.1e; multipliers", dr,
              dc);
  for (const auto& m : exact.multipliers) std::printf(" (%.10f, %.10f)", m.re, m.im);
  std::printf("\n");
}

TEST(KneedWalker, TheStepIsItsPhasesInTurn) {
  const DefaultGait& g = Gait();
  ASSERT_TRUE(g.fp.IsSolutionUsable());
  const KneedWalker& w = g.map.model();
  const State x0 = w.Embed(g.fp.z);
  const Impacts im = PhasesOf(w, x0);
  const StepRecord r = SimulateStep(w, x0, Accurate());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatricesNear(r.x_minus, im.heel.x_minus, kSamePhases, "x_minus"));
  EXPECT_TRUE(MatricesNear(r.x_plus, im.heel.x_plus, kSamePhases, "x_plus"));
  EXPECT_EQ(r.duration, im.knee.duration + im.heel.duration);
  EXPECT_EQ(r.rhs_evaluations, im.knee.rhs_evaluations + im.heel.rhs_evaluations);
  // The knee strike comes first: the knee-free phase is a part of the step.
  EXPECT_GT(im.knee.duration, 0.0);
  EXPECT_LT(im.knee.duration, r.duration);
}

TEST(KneedWalker, MissingKneeStrikeIsNamed) {
  // With no time for the knee strike, the step ends in the free-knee phase and says so.
  ModelReturnMap<KneedWalker> map(KneedWalkerParams{});
  IntegratorOptions o;
  o.max_time = 0.01;
  map.set_integrator(o);
  const StepRecord r = map.Evaluate(map.DefaultStart(), StepExtras{});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("free knee"), std::string::npos) << r.message;
}

TEST(KneedWalker, RefusesASingularShank) {
  KneedWalkerParams p;
  p.m_s = 0.0;
  EXPECT_THROW(KneedWalker{p}, std::invalid_argument);
  p.knee_locked = true;
  EXPECT_NO_THROW(KneedWalker{p});
  p = KneedWalkerParams{};
  p.c_t = 0.6;
  EXPECT_THROW(KneedWalker{p}, std::invalid_argument);
}

TEST(KneedWalker, GaitMatchesTheReproducedValues) {
  const DefaultGait& g = Gait();
  ASSERT_TRUE(g.fp.IsSolutionUsable());
  const YAML::Node v = BenchmarkValue("kneed_walker.yaml", "default_gait_reproduced");
  ASSERT_EQ(v["status"].as<std::string>(), "reproduced");
  const std::vector<double> z = Doubles(v["section"]);
  EXPECT_TRUE(MatricesNear(g.fp.z, SectionVector(Eigen::Vector3d(z.data())), kYamlDigits, "z*"));
  const StepRecord r = g.map.Evaluate(g.fp.z, StepExtras{});
  EXPECT_NEAR(r.duration, v["step_period_s"].as<double>(), kYamlDigits);
  const FloquetResult f = ComputeFloquet(g.map, g.fp.z, FloquetMethod::kExact);
  ASSERT_TRUE(f.ok);
  EXPECT_LE(MultiplierError(f.multipliers, Complexes(v["multipliers"])), kYamlDigits);
}

}  // namespace
}  // namespace gaitcont
