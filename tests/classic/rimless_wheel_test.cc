// The rimless wheel against its closed forms (data/benchmarks/rimless_wheel.yaml): the return
// map, the rolling fixed point and its multiplier [Tedrake, "The Rimless Wheel"], the
// distributed-inertia wheel of Bhounsule's rimlesswheel.m, the step period by quadrature, the
// stance energy and the impact's angular momentum, and the reported failures.
#include "gaitcont/model/rimless_wheel.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ceres/jet.h>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "benchmarks.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/model_return_map.h"
#include "gaitcont/poincare/ridders_jacobian.h"

namespace gaitcont {
namespace {

using ::gaitcont::testing::BenchmarkValue;
using ::gaitcont::testing::Doubles;
using Map = ModelReturnMap<RimlessWheel>;

// Integration tolerance of these tests: local relative error 1e-13 per step. At 1e-12 the
// exact multiplier errs by 1.0e-12 (the variational equations near the slow top of the
// stance), at the 1e-12 asked of the validation (docs/validation.md); at 1e-13 by 1e-13
// (docs/validation.md).
constexpr double kRtol = 1e-13;
constexpr double kAtol = 1e-15;
// One step of the return map (and its exact derivative) is accurate to a few rtol: measured
// |P - closed form| <= 4e-15 and |DP - closed form| <= 9e-13 (at 0.99 rad/s, just above the
// vault threshold, where the stance is slowest) over 0.99..4 rad/s.
constexpr double kMapTolerance = 20 * kRtol;
// The Newton iteration stops at ||P(z) - z|| <= 1e-14; the fixed point then errs by the map's
// error divided by 1 - multiplier (= 2 at multiplier 1/2): well inside the 1e-12 asked of it.
constexpr double kResidualTolerance = 1e-14;
constexpr double kFixedPointTolerance = 1e-12;
// The exact multiplier comes from the variational equations, integrated at kRtol with the
// state: 1e-12 asked of it (measured 1e-13).
constexpr double kExactMultiplierTolerance = 1e-12;
// Central differences with h = 0.05 cbrt(rtol) = 2.3e-6 relative: the truncation error
// h^2 |P^(3)| / 6 is 3e-13 (measured 6.3e-10 at h = 1e-4, scaling as h^2), but the map's
// round-off (a few 1e-16, an ulp of P) over 2h adds ~1e-10: measured 7.5e-11 and 1.4e-10 at
// the two slopes, 1.3e-11 at best (h = 1e-5). The FD multiplier does not reach 1e-12;
// asserted at 5e-10, 3.5x the worst measured (docs/validation.md).
constexpr double kFdMultiplierTolerance = 5e-10;
// Ridders' extrapolation of the central differences (poincare/ridders_jacobian.h) from
// h = 0.1 (relative): the exact multiplier's 1e-12 for the finite-difference method too (measured
// 7e-14 and 1.9e-13 at the two slopes).
constexpr double kRiddersMultiplierTolerance = 1e-12;

IntegratorOptions Accurate() {
  IntegratorOptions o;
  o.rtol = kRtol;
  o.atol = kAtol;
  return o;
}

Map MakeMap(const RimlessWheelParams& p) {
  Map map(p);
  map.set_integrator(Accurate());
  return map;
}

// Closed forms (rimless_wheel.yaml; verified in Tedrake for r = 0, derived for r > 0).
struct ClosedForm {
  RimlessWheelParams p;
  double lambda2() const { return p.lambda_squared(); }
  double c() const { return 4 * lambda2() * std::sin(p.alpha) * std::sin(p.gamma); }
  double Map(double w) const { return p.eta() * std::sqrt(w * w + c()); }
  double MapDerivative(double w) const { return p.eta() * w / std::sqrt(w * w + c()); }
  double FixedPoint() const {
    const double eta = p.eta();
    return eta * std::sqrt(c() / (1 - eta * eta));
  }
  double TedrakeFixedPoint() const {  // cot(2 alpha) sqrt(4 (g/l) sin alpha sin gamma), r = 0
    return std::sqrt(4 * p.g / p.l * std::sin(p.alpha) * std::sin(p.gamma)) / std::tan(2 * p.alpha);
  }
  double Multiplier() const { return p.eta() * p.eta(); }
  // The slowest post-impact rate that vaults over the stance spoke (gamma < alpha).
  double Omega1() const { return std::sqrt(2 * lambda2() * (1 - std::cos(p.gamma - p.alpha))); }
  // T = int_{-alpha}^{alpha} dtheta / thetadot(theta), thetadot from the energy integral.
  double StepPeriod(double w) const {
    auto rate = [&](double th) {
      return 1.0 / std::sqrt(w * w + 2 * lambda2() *
                                         (std::cos(p.gamma - p.alpha) - std::cos(th + p.gamma)));
    };
    return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(rate, -p.alpha, p.alpha,
                                                                         15, 1e-15);
  }
};

SectionVector Z(double w) {
  SectionVector z(1);
  z << w;
  return z;
}

RimlessWheelParams ParamsOf(const YAML::Node& v) {
  RimlessWheelParams p;
  p.l = v["parameters"]["l"].as<double>();
  p.g = v["parameters"]["g"].as<double>();
  p.alpha = v["parameters"]["alpha"].as<double>();
  p.gamma = v["parameters"]["gamma"].as<double>();
  return p;
}

// P at z = (omega); through the base class, which carries the default StepExtras.
StepRecord Step(const ReturnMap& map, double w) { return map.Evaluate(Z(w)); }

FixedPointSummary Solve(const ReturnMap& map) {
  FixedPointOptions o;
  o.jacobian = JacobianMethod::kExact;
  o.residual_tolerance = kResidualTolerance;
  return FindFixedPoint(map, o);
}

TEST(RimlessWheel, DefaultsAreTedrakesFigure) {
  const YAML::Node v = BenchmarkValue("rimless_wheel.yaml", "tedrake_example_gamma_008");
  const RimlessWheelParams p;
  const RimlessWheelParams fig = ParamsOf(v);
  EXPECT_EQ(p.l, fig.l);
  EXPECT_EQ(p.g, fig.g);
  EXPECT_DOUBLE_EQ(p.alpha, fig.alpha);
  EXPECT_EQ(p.gamma, fig.gamma);
  EXPECT_EQ(p.r, 0.0);
}

TEST(RimlessWheel, ReturnMapMatchesClosedForm) {
  // omega' = cos(2 alpha) sqrt(omega^2 + 4 (g/l) sin alpha sin gamma) (Tedrake, verified), and
  // its derivative, at rates on both sides of the fixed point.
  const Map map = MakeMap({});
  const ClosedForm cf{map.model().params()};
  for (double w : {0.99, 1.05, 1.5, 2.5, 4.0}) {
    SectionMatrix DP = SectionMatrix::Zero(1, 1);  // written on success only
    const StepRecord r = map.EvaluateWithJacobian(Z(w), &DP);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR(r.z_next[0], cf.Map(w), kMapTolerance) << "omega = " << w;
    EXPECT_NEAR(DP(0, 0), cf.MapDerivative(w), kMapTolerance) << "omega = " << w;
    std::printf("[ measured ] omega %.2f: |P - closed form| = %.1e, |DP - closed form| = %.1e\n", w,
                std::abs(r.z_next[0] - cf.Map(w)), std::abs(DP(0, 0) - cf.MapDerivative(w)));
  }
}

// The rolling fixed point and its multiplier at one of Tedrake's parameter sets, by Newton
// from the default start, against the closed forms and the yaml's evaluated ones.
void CheckTedrakeExample(const std::string& name) {
  SCOPED_TRACE(name);
  const YAML::Node v = BenchmarkValue("rimless_wheel.yaml", name);
  ASSERT_EQ(v["status"].as<std::string>(), "derived");  // closed forms evaluated, not printed
  const Map map = MakeMap(ParamsOf(v));
  const ClosedForm cf{map.model().params()};
  // The general-inertia closed form reduces to Tedrake's cot(2 alpha) form at r = 0.
  EXPECT_NEAR(cf.FixedPoint(), cf.TedrakeFixedPoint(), 1e-15);

  const FixedPointSummary s = Solve(map);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  const double w = s.z[0];
  EXPECT_NEAR(w, cf.FixedPoint(), kFixedPointTolerance);
  // The yaml prints the closed form to 12 decimals: half a unit of the last digit.
  EXPECT_NEAR(w, v["omega_plus"].as<double>(), 5e-13 + kFixedPointTolerance);
  // The pre-impact rate omega*/cos(2 alpha) (derived), printed to 12 decimals.
  EXPECT_NEAR(s.record.x_minus[1], v["omega_minus"].as<double>(), 5e-13 + 2 * kFixedPointTolerance);
  EXPECT_GT(w, cf.Omega1());  // the rolling cycle exists (Tedrake's condition)
  // The step period, reproduced by RK4 for the yaml (no closed form) and printed to 9
  // decimals: half a unit of the last digit (the quadrature check is StepPeriodMatchesQuadrature).
  EXPECT_NEAR(s.record.duration, v["step_period"].as<double>(), 5e-10);

  const FloquetResult exact = ComputeFloquet(map, s.z, FloquetMethod::kExact);
  const FloquetResult fd = ComputeFloquet(map, s.z, FloquetMethod::kFiniteDifference);
  for (double h : {1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7}) {
    const FloquetResult f = ComputeFloquet(map, s.z, FloquetMethod::kFiniteDifference, h);
    std::printf("[ measured ] fd h = %.0e: |mu_fd - cos^2 2a| = %.1e\n", h,
                std::abs(f.multipliers[0].re - cf.Multiplier()));
  }
  ASSERT_TRUE(exact.ok) << exact.message;
  ASSERT_TRUE(fd.ok) << fd.message;
  EXPECT_NEAR(exact.multipliers[0].re, cf.Multiplier(), kExactMultiplierTolerance);
  EXPECT_NEAR(exact.multipliers[0].re, v["multiplier"].as<double>(), kExactMultiplierTolerance);
  EXPECT_NEAR(fd.multipliers[0].re, cf.Multiplier(), kFdMultiplierTolerance);
  // Finite differences extrapolated by Ridders' tableau reach the 1e-12 of the exact multipliers.
  for (double h0 : {3e-3, 1e-2, 3e-2, 1e-1, 3e-1}) {
    const FloquetResult f = ComputeFloquetRidders(map, s.z, h0);
    std::printf("[ measured ] ridders h0 = %.0e: |mu_fd - cos^2 2a| = %.1e (%ld maps)\n", h0,
                std::abs(f.multipliers[0].re - cf.Multiplier()), f.map_evaluations);
  }
  const FloquetResult ridders = ComputeFloquetRidders(map, s.z);
  ASSERT_TRUE(ridders.ok) << ridders.message;
  EXPECT_NEAR(ridders.multipliers[0].re, cf.Multiplier(), kRiddersMultiplierTolerance);
  std::printf("[ measured ] ridders: |mu_fd - cos^2 2a| = %.1e with %ld maps\n",
              std::abs(ridders.multipliers[0].re - cf.Multiplier()), ridders.map_evaluations);
  EXPECT_TRUE(exact.stable());
  std::printf(
      "[ measured ] %s: |z* - closed form| = %.1e, |mu_exact - cos^2 2a| = %.1e, "
      "|mu_fd - cos^2 2a| = %.1e\n",
      name.c_str(), std::abs(w - cf.FixedPoint()),
      std::abs(exact.multipliers[0].re - cf.Multiplier()),
      std::abs(fd.multipliers[0].re - cf.Multiplier()));
}

TEST(RimlessWheel, FixedPointAndMultiplierMatchClosedFormGamma008) {
  CheckTedrakeExample("tedrake_example_gamma_008");
}

TEST(RimlessWheel, FixedPointAndMultiplierMatchClosedFormGamma015) {
  CheckTedrakeExample("tedrake_example_gamma_015");
}

TEST(RimlessWheel, StepPeriodMatchesQuadrature) {
  // The step time from the energy integral, by Gauss-Kronrod quadrature (independent of the
  // integrator), at the fixed point and away from it.
  const YAML::Node v = BenchmarkValue("rimless_wheel.yaml", "tedrake_example_gamma_008");
  const Map map = MakeMap(ParamsOf(v));
  const ClosedForm cf{map.model().params()};
  for (double w : {cf.FixedPoint(), 1.8}) {
    const StepRecord r = Step(map, w);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR(r.duration, cf.StepPeriod(w), kMapTolerance) << "omega = " << w;
    std::printf("[ measured ] omega %.4f: T = %.13f, |T - quadrature| = %.1e\n", w, r.duration,
                std::abs(r.duration - cf.StepPeriod(w)));
  }
}

TEST(RimlessWheel, BhounsuleDistributedInertiaFixedPoint) {
  // Bhounsule's rimlesswheel.m (verified): q'' = lambda^2 sin(q + gamma) with lambda^2 = 2/3,
  // mu = 2/3, n = 6, gamma = 0.2, nondimensional; fixed point [-pi/6, 0.460341126609455].
  // lambda^2 = 1 / (1 + r^2/l^2) = 2/3 and mu = (r^2 + l^2 cos(pi/3)) / (r^2 + l^2) = 2/3 are
  // both r^2 = l^2 / 2 with g = l = 1.
  const YAML::Node v = BenchmarkValue("rimless_wheel.yaml", "bhounsule_code_example");
  ASSERT_EQ(v["status"].as<std::string>(), "verified");
  RimlessWheelParams p;
  p.l = 1.0;
  p.g = 1.0;
  p.r = std::sqrt(0.5);
  p.alpha = std::numbers::pi / v["parameters"]["n"].as<double>();
  p.gamma = v["parameters"]["gamma"].as<double>();
  EXPECT_NEAR(p.lambda_squared(), std::pow(v["parameters"]["lambda"].as<double>(), 2), 1e-15);
  EXPECT_NEAR(p.eta(), v["parameters"]["mu"].as<double>(), 1e-15);
  const Map map = MakeMap(p);
  const FixedPointSummary s = Solve(map);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  const std::vector<double> published = Doubles(v["fixed_point_published"]);
  // The section's angle is fixed at -alpha = -pi/n.
  EXPECT_NEAR(map.Embed(s.z)[0], published[0], 1e-15);
  // Printed with 15 digits; the published value is itself within 3e-15 of the closed form.
  EXPECT_NEAR(s.z[0], published[1], kFixedPointTolerance);
  EXPECT_NEAR(s.z[0], ClosedForm{p}.FixedPoint(), kFixedPointTolerance);
  const FloquetResult exact = ComputeFloquet(map, s.z, FloquetMethod::kExact);
  ASSERT_TRUE(exact.ok);
  // Multiplier mu^2 = 4/9 (derived in the yaml).
  EXPECT_NEAR(exact.multipliers[0].re, Doubles(v["multipliers_closed_form"])[0], 1e-12);
  EXPECT_NEAR(exact.multipliers[0].re, 4.0 / 9.0, kExactMultiplierTolerance);
  std::printf("[ measured ] Bhounsule wheel: |z* - published| = %.1e, |mu - 4/9| = %.1e\n",
              std::abs(s.z[0] - published[1]), std::abs(exact.multipliers[0].re - 4.0 / 9.0));
}

TEST(RimlessWheel, StanceConservesEnergyAndImpactAngularMomentum) {
  RimlessWheelParams p;
  p.r = 0.3;  // a hub inertia, so that the impact's two terms both matter
  const Map map = MakeMap(p);
  StepExtras extras;
  extras.track_invariant = true;
  const StepRecord r = map.Evaluate(Z(1.7), extras);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT(r.invariant_drift, kMapTolerance);
  // Energy over the whole stance, start to strike.
  const RimlessWheel& w = map.model();
  EXPECT_NEAR(w.Invariant(r.x_minus), w.Invariant(r.x_start), 10 * kMapTolerance);
  // Angular momentum about the new contact point, per unit mass. Before: the hub moves at
  // l thetadot- perpendicular to the old spoke, which makes 2 alpha with the new one; the hub
  // spins with thetadot-. After: rotation about the new contact point.
  const double l = p.l, r2 = p.r * p.r;
  const double L_minus = r2 * r.x_minus[1] + l * l * std::cos(2 * p.alpha) * r.x_minus[1];
  const double L_plus = (r2 + l * l) * r.x_plus[1];
  EXPECT_NEAR(L_plus, L_minus, 1e-14 * std::abs(L_minus));
  EXPECT_NEAR(r.x_plus[0], -p.alpha, 1e-15);
  EXPECT_NEAR(r.x_minus[0], p.alpha, 1e-15);
}

TEST(RimlessWheel, TooSlowToVaultIsAReportedFailure) {
  // Below omega_1 the wheel rolls back onto its rear spoke: a reported outcome, not a throw.
  const Map map = MakeMap({});
  const double w1 = ClosedForm{map.model().params()}.Omega1();
  const StepRecord slow = Step(map, 0.999 * w1);
  // The wheel's own failure kind (it does not fall, it rolls back), physical: it ends a branch.
  EXPECT_EQ(slow.outcome, StepOutcome(RimlessWheel::kRollsBack));
  EXPECT_EQ(slow.outcome.name(), "rolls_back");
  EXPECT_TRUE(slow.outcome.physical());
  EXPECT_FALSE(slow.outcome == StepOutcome::kFall);
  EXPECT_THAT(slow.message, ::testing::HasSubstr("rear spoke"));
  EXPECT_TRUE(Step(map, 1.001 * w1).ok());
  EXPECT_EQ(Step(map, -0.1).outcome.name(), "rolls_back");
}

// Down the slope, the rolling gait ends where its post-impact rate z*(gamma) falls to the
// vault threshold omega_1(gamma): a physical end, located at the closed-form slope. The
// points next to it are within the parameter's finite-difference step of the end, where the
// step on the far side fails: their dF/dgamma one-sided (0.0682326, 3.2e-6 short, when such
// a point ended the branch).
TEST(RimlessWheel, TheBranchEndsAtTheClosedFormSlowestSlope) {
  const RimlessWheelParams p0;
  // z*(gamma) = omega_1(gamma) by bisection on the closed forms, to round-off.
  double lo = 0.01, hi = p0.gamma;
  for (int i = 0; i < 200; ++i) {
    RimlessWheelParams p = p0;
    p.gamma = 0.5 * (lo + hi);
    const ClosedForm cf{p};
    (cf.FixedPoint() > cf.Omega1() ? hi : lo) = p.gamma;
  }
  const double gamma_min = 0.5 * (lo + hi);  // 0.0682294524523 for Tedrake's wheel
  const Map map = MakeMap(p0);
  ContinuationOptions o;
  o.parameter = "gamma";
  o.from = 0.0;
  o.to = p0.gamma;
  o.start = p0.gamma;  // the default gait, continued down the slope
  const BranchSummary b = ContinueBranch(map, o);
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  EXPECT_EQ(b.backward_termination, BranchTermination::kPhysicalEnd) << b.FullReport();
  const auto ends = b.EventsOf(BranchEventType::kPhysicalEnd);
  ASSERT_EQ(ends.size(), 1u) << b.FullReport();
  EXPECT_EQ(ends[0]->outcome.name(), "rolls_back");
  // The end is bracketed to 1e-10; the gaits next to it are integrated to rtol 1e-12 on a
  // map whose slope in gamma is finite at the end: measured 4.6e-11 from the closed form.
  EXPECT_NEAR(ends[0]->parameter, gamma_min, 1e-9) << b.FullReport();
  std::printf("[ measured ] branch end gamma %.13f, closed form %.13f\n", ends[0]->parameter,
              gamma_min);
}

TEST(RimlessWheel, NoRollingGaitIsAReportedOutcome) {
  // gamma = 0.01 < alpha = pi/8: the rolling fixed point 0.387 rad/s lies below the vault
  // threshold omega_1 = 1.19 rad/s (Tedrake's existence condition fails): walking from the
  // default start decays until the wheel stops.
  RimlessWheelParams p;
  p.gamma = 0.01;
  const ClosedForm cf{p};
  ASSERT_LT(cf.FixedPoint(), cf.Omega1());
  const Map map = MakeMap(p);
  const FixedPointSummary s = Solve(map);
  EXPECT_FALSE(s.IsSolutionUsable());
  EXPECT_EQ(s.termination, FixedPointTermination::kWarmupFailed);
  EXPECT_THAT(s.message, ::testing::HasSubstr("rear spoke"));
}

TEST(RimlessWheel, JetFlowMatchesDouble) {
  RimlessWheelParams p;
  p.r = 0.2;
  const RimlessWheel w(p);
  using Jet = ceres::Jet<double, 2>;
  const Eigen::Vector2d x(0.1, 1.3);
  const Eigen::Matrix<Jet, 2, 1> xj(Jet(x[0], 0), Jet(x[1], 1));
  const auto fj = w.Flow<Jet>(xj);
  const Eigen::Vector2d f = w.Flow<double>(x);
  EXPECT_EQ(fj[0].a, f[0]);
  EXPECT_EQ(fj[1].a, f[1]);
  EXPECT_NEAR(fj[1].v[0], p.lambda_squared() * std::cos(x[0] + p.gamma), 1e-15);
  EXPECT_EQ(fj[1].v[1], 0.0);
  EXPECT_EQ(fj[0].v[1], 1.0);
  const auto rj = w.Reset<Jet>(xj);
  EXPECT_NEAR(rj[1].v[1], p.eta(), 1e-15);
}

TEST(RimlessWheelParams, InfoDescribesTheStructDefaults) {
  const RimlessWheelParams p;
  EXPECT_NO_THROW(p.Validate());
  for (const auto& info : RimlessWheelParams::Info()) {
    EXPECT_EQ(info.default_value, p.Get(info.name)) << info.name;
    EXPECT_TRUE(info.Admits(info.default_value)) << info.name;
  }
  EXPECT_TRUE(RimlessWheelParams::Choices().empty());
}

TEST(RimlessWheelParams, RejectsBadInputNamingTheField) {
  auto expect_throw = [](const char* name, double value, const char* text) {
    RimlessWheelParams p;
    p.Set(name, value);
    try {
      p.Validate();
      ADD_FAILURE() << name << " = " << value << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(text)) << e.what();
    }
  };
  expect_throw("alpha", 0.8, "alpha = 0.8");  // cos(2 alpha) < 0 with r = 0
  expect_throw("alpha", 0.0, "alpha = 0");
  expect_throw("l", 0.0, "l = 0");
  expect_throw("g", -9.8, "g = -9.8");
  expect_throw("gamma", 1.6, "gamma = 1.6");
  expect_throw("r", -0.1, "r = -0.1");
  expect_throw("gamma", NAN, "gamma = nan");
  // With hub inertia, alpha > pi/4 is physical as long as r^2 + l^2 cos(2 alpha) > 0.
  RimlessWheelParams p;
  p.r = 1.0;
  p.alpha = 0.8;
  EXPECT_NO_THROW(p.Validate());
  EXPECT_THROW(p.Set("m", 1.0), std::invalid_argument);
  EXPECT_THROW((void)p.Get("spokes"), std::invalid_argument);
  EXPECT_THROW((void)p.GetChoice("control"), std::invalid_argument);
  // The return map rejects a bad set and stays unchanged.
  Map map = MakeMap({});
  EXPECT_THROW(map.SetParameter("alpha", 1.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(map.GetParameter("alpha"), std::numbers::pi / 8);
}

}  // namespace
}  // namespace gaitcont
