// The simplest walking model [Garcia 1998] against data/benchmarks/simplest_walker.yaml: the
// stable (long-period) and unstable (short-period) gaits at gamma = 0.009 with their
// multipliers [Bhounsule 2014; Bhounsule's simplestwalker.m 2013; Garcia's 1998 code], the
// step periods, the stable range of slopes, the small-slope asymptotics, and the model's own
// structure (post-strike states, the stance energy, the ignored scuffing root, failures).
#include "gaitcont/model/simplest_walker.h"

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
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/model_return_map.h"
#include "gaitcont/poincare/ridders_jacobian.h"

namespace gaitcont {
namespace {

using ::gaitcont::testing::BenchmarkValue;
using ::gaitcont::testing::Complexes;
using ::gaitcont::testing::Doubles;
using ::gaitcont::testing::MultiplierError;
using Map = ModelReturnMap<SimplestWalker>;

// Integration tolerance of these tests (the benchmark values are matched with the integrator at
// rtol 1e-12).
constexpr double kRtol = 1e-12;
constexpr double kAtol = 1e-14;
// Newton stops at ||P(z) - z|| <= 1e-13, a few times the map's own error at kRtol (measured
// ~1e-14 over a step of 3.9 time units); the fixed point errs by that over |1 - mu| >= 0.8.
constexpr double kResidualTolerance = 1e-13;
// The tolerance asked for Bhounsule's 15-digit values, fixed points and exact multipliers.
// Those of 2014 were reproduced independently to 8e-14 / 3.5e-12 (yaml), the 2013 code's
// differ from them by 2e-11 (its fsolve tolerance 1e-12), so 1e-10 holds with margin.
constexpr double kPublishedTolerance = 1e-10;
// Garcia's 1998 code gives its gamma = 0.009 fixed points "to 1e-10" (its comment).
constexpr double kGarciaStableTolerance = 1e-10;
// ... but its short-period (unstable, multiplier 4) values differ from Bhounsule's verified
// ones by 2.0e-10 in theta (yaml: "agrees with the accurate fixed point to 2e-10"): the
// printed digits do not meet the comment's claim, so they are checked at 3e-10.
constexpr double kGarciaUnstableTolerance = 3e-10;
// Step periods published to 4 digits (3.882, 3.096): half a unit of the last digit.
constexpr double kFourDigits = 5e-4;
// Central differences at the default h = 0.05 cbrt(rtol) = 5e-6: this map is strongly curved
// in (theta, thetadot) (its narrow basin), the truncation error of DP is 4.3e4 h^2, measured
// from h = 1e-3 down to 1e-6 (1.1e-6 at the default h); the multipliers err by 1.7e-7
// (stable) and 8.3e-7 (unstable). Asserted at the DP truncation bound's 5e-6.
constexpr double kFdMultiplierTolerance = 5e-6;
// Ridders' extrapolated differences from h = 0.1: measured 1.8e-11 on the stable gait
// (against 1.7e-7 for plain differences); asserted at 1e-10, the bound for the
// exact multipliers, a margin of 5.
constexpr double kRiddersMultiplierTolerance = 1e-10;
// The post-strike phidot is (1 - cos 2theta) thetadot exactly, so DP has rank 2 and its third
// eigenvalue is 0 to round-off times |DP| (measured below 1e-15).
constexpr double kStructuralZero = 1e-12;

IntegratorOptions Accurate() {
  IntegratorOptions o;
  o.rtol = kRtol;
  o.atol = kAtol;
  return o;
}

Map MakeMap(double gamma) {
  SimplestWalkerParams p;
  p.gamma = gamma;
  Map map(p);
  map.set_integrator(Accurate());
  return map;
}

SectionVector ToVector(const Eigen::Vector3d& z) {
  SectionVector v(3);
  v = z;
  return v;
}

FixedPointSummary Solve(const ReturnMap& map, const std::optional<SectionVector>& guess = {}) {
  FixedPointOptions o;
  o.jacobian = JacobianMethod::kExact;
  o.residual_tolerance = kResidualTolerance;
  o.initial_guess = guess;
  return FindFixedPoint(map, o);
}

double MaxAbsDiff(const StateVector& a, const std::vector<double>& b) {
  double d = 0.0;
  for (int i = 0; i < a.size(); ++i)
    d = std::max(d, std::abs(a[i] - b[static_cast<std::size_t>(i)]));
  return d;
}

std::vector<std::complex<double>> NonZero(const std::vector<std::complex<double>>& mus) {
  std::vector<std::complex<double>> out;
  for (const auto& m : mus) {
    if (std::abs(m) > 0.0) out.push_back(m);
  }
  return out;
}

TEST(SimplestWalker, PostStrikeStatesLieOnTheSection) {
  // Every post-strike state is [theta, thetadot, 2 theta, (1 - cos 2theta) thetadot]
  // (simplest_walker.yaml), the guard is 0 there, and Project/Embed invert each other on it.
  const SimplestWalker w(SimplestWalkerParams{});
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-0.4, -0.05), rate(-0.5, 0.5);
  for (int k = 0; k < 20; ++k) {
    const double th = angle(rng);
    const SimplestWalker::State x_minus(th, rate(rng), 2 * th, rate(rng));
    const SimplestWalker::State x = w.Reset<double>(x_minus);
    EXPECT_DOUBLE_EQ(x[0], -th);
    EXPECT_NEAR(x[2], 2 * x[0], 1e-16);
    EXPECT_NEAR(x[3], (1 - std::cos(2 * x[0])) * x[1], 1e-16);
    EXPECT_EQ(w.Guard(w.Embed(w.Project(x))), 0.0);
    EXPECT_NEAR((w.Embed(w.Project(x)) - x).lpNorm<Eigen::Infinity>(), 0.0, 1e-16);
  }
}

TEST(SimplestWalker, JetFlowMatchesCentralDifferences) {
  const SimplestWalker w(SimplestWalkerParams{});
  using Jet = ceres::Jet<double, 4>;
  const SimplestWalker::State x(0.13, -0.21, 0.05, 0.3);
  Eigen::Matrix<Jet, 4, 1> xj;
  for (int i = 0; i < 4; ++i) xj[i] = Jet(x[i], i);
  const Eigen::Matrix<Jet, 4, 1> fj = w.Flow<Jet>(xj);
  const double h = 1e-6;  // central differences err by h^2 |f'''| ~ 1e-12, round-off 1e-10
  for (int j = 0; j < 4; ++j) {
    SimplestWalker::State xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const SimplestWalker::State d = (w.Flow<double>(xp) - w.Flow<double>(xm)) / (2 * h);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(fj[i].a, w.Flow<double>(x)[i]);
      EXPECT_NEAR(fj[i].v[j], d[i], 1e-9) << "df" << i << "/dx" << j;
    }
  }
}

TEST(SimplestWalker, StanceConservesTheHipEnergy) {
  const Map map = MakeMap(0.009);
  StepExtras extras;
  extras.track_invariant = true;
  const StepRecord r = map.Evaluate(ToVector(map.model().DefaultStart()), extras);
  ASSERT_TRUE(r.ok()) << r.message;
  // Local error rtol per step over ~100 steps.
  EXPECT_LT(r.invariant_drift, 100 * kRtol);
  // The strike keeps the configuration; the energy it takes is thetadot-^2 sin^2(2 theta-)/2.
  const double c2 = std::cos(2 * r.x_minus[0]);
  EXPECT_NEAR(r.impact_energy_loss(), 0.5 * r.x_minus[1] * r.x_minus[1] * (1 - c2 * c2), 1e-15);
}

// Expectations on one period-one gait at gamma = 0.009.
struct GaitCheck {
  FixedPointSummary fp;
  FloquetResult exact, fd;
};

GaitCheck SolveAndFloquet(const Map& map, const std::optional<SectionVector>& guess) {
  GaitCheck g{Solve(map, guess), {}, {}};
  if (g.fp.IsSolutionUsable()) {
    g.exact = ComputeFloquet(map, g.fp.z, FloquetMethod::kExact);
    g.fd = ComputeFloquet(map, g.fp.z, FloquetMethod::kFiniteDifference);
  }
  return g;
}

TEST(SimplestWalker, StableGaitAtGamma0009MatchesBhounsuleAndGarcia) {
  const Map map = MakeMap(0.009);
  // Walking from the default start (Garcia's long-period asymptotics), then Newton.
  const GaitCheck g = SolveAndFloquet(map, std::nullopt);
  ASSERT_TRUE(g.fp.IsSolutionUsable()) << g.fp.FullReport();
  const StateVector x = map.Embed(g.fp.z);

  // Bhounsule 2014 (status unverified: the table could not be read; the values were
  // reproduced independently to 8e-14, which is what makes them a reference here).
  const YAML::Node b14 =
      BenchmarkValue("simplest_walker.yaml", "stable_gait_gamma_0009_bhounsule2014");
  EXPECT_EQ(b14["status"].as<std::string>(), "unverified");
  EXPECT_LE(MaxAbsDiff(x, Doubles(b14["fixed_point"])), kPublishedTolerance);
  // Bhounsule's simplestwalker.m, 2013 (verified).
  const YAML::Node b13 =
      BenchmarkValue("simplest_walker.yaml", "stable_gait_gamma_0009_bhounsule2013_code");
  EXPECT_EQ(b13["status"].as<std::string>(), "verified");
  EXPECT_LE(MaxAbsDiff(x, Doubles(b13["fixed_point"])), kPublishedTolerance);
  // Garcia's 1998 code (verified; theta and thetadot only).
  const YAML::Node gc =
      BenchmarkValue("simplest_walker.yaml", "stable_gait_gamma_0009_garcia1998_code");
  EXPECT_EQ(gc["status"].as<std::string>(), "verified");
  EXPECT_NEAR(x[0], gc["theta"].as<double>(), kGarciaStableTolerance);
  EXPECT_NEAR(x[1], gc["thetadot"].as<double>(), kGarciaStableTolerance);

  // Multipliers (Bhounsule 2014, unverified location, reproduced to 3.5e-12): the complex
  // pair, plus the structural zero of our 3-D section (the yaml lists the 4-D map's two).
  ASSERT_TRUE(g.exact.ok) << g.exact.message;
  ASSERT_EQ(g.exact.multipliers.size(), 3u);
  const auto published = NonZero(Complexes(b14["multipliers"]));
  ASSERT_EQ(published.size(), 2u);
  EXPECT_LE(MultiplierError({g.exact.multipliers[0], g.exact.multipliers[1]}, published),
            kPublishedTolerance);
  EXPECT_LT(g.exact.multipliers[2].abs, kStructuralZero);
  // The verdict: max |mu| = 0.589 < 1 (the structural zero does not enter it).
  EXPECT_TRUE(g.exact.stable());
  EXPECT_NEAR(g.exact.max_abs, std::abs(published[0]), kPublishedTolerance);
  EXPECT_LT(g.exact.max_abs, 1.0);

  // Finite differences: how many digits they reach (docs/validation.md).
  ASSERT_TRUE(g.fd.ok) << g.fd.message;
  const double fd_error = MultiplierError({g.fd.multipliers[0], g.fd.multipliers[1]}, published);
  std::printf(
      "[ measured ] stable gait: |z - Bhounsule 2014| = %.1e, |z - 2013 code| = %.1e, "
      "|theta - Garcia| = %.1e, |thetadot - Garcia| = %.1e\n",
      MaxAbsDiff(x, Doubles(b14["fixed_point"])), MaxAbsDiff(x, Doubles(b13["fixed_point"])),
      std::abs(x[0] - gc["theta"].as<double>()), std::abs(x[1] - gc["thetadot"].as<double>()));
  std::printf(
      "[ measured ] stable multipliers: exact error %.1e, fd error %.1e, |mu3| exact %.1e "
      "fd %.1e, max |DP_exact - DP_fd| = %.1e\n",
      MultiplierError({g.exact.multipliers[0], g.exact.multipliers[1]}, published), fd_error,
      g.exact.multipliers[2].abs, g.fd.multipliers[2].abs,
      (g.exact.jacobian - g.fd.jacobian).lpNorm<Eigen::Infinity>());
  EXPECT_LE(fd_error, kFdMultiplierTolerance);
  EXPECT_LT(g.fd.multipliers[2].abs, kFdMultiplierTolerance);
  for (double h : {1e-4, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8}) {
    const FloquetResult f = ComputeFloquet(map, g.fp.z, FloquetMethod::kFiniteDifference, h);
    std::printf("[ measured ] fd h = %.0e: multiplier error %.1e, |DP - DP_exact| = %.1e\n", h,
                MultiplierError({f.multipliers[0], f.multipliers[1]}, published),
                (f.jacobian - g.exact.jacobian).lpNorm<Eigen::Infinity>());
  }
  EXPECT_TRUE(g.fd.stable());
  // Ridders' extrapolation of the differences (poincare/ridders_jacobian.h) removes the
  // truncation error that limits the plain ones on this curved map.
  for (double h0 : {1e-1, 3e-2, 1e-2, 3e-3}) {
    const FloquetResult f = ComputeFloquetRidders(map, g.fp.z, h0);
    std::printf(
        "[ measured ] ridders h0 = %.0e: %s multiplier error %.1e, |DP - DP_exact| = %.1e (%ld "
        "maps)\n",
        h0, f.ok ? "" : f.message.c_str(),
        f.ok ? MultiplierError({f.multipliers[0], f.multipliers[1]}, published) : -1.0,
        f.ok ? (f.jacobian - g.exact.jacobian).lpNorm<Eigen::Infinity>() : -1.0, f.map_evaluations);
  }
  const FloquetResult ridders = ComputeFloquetRidders(map, g.fp.z);
  ASSERT_TRUE(ridders.ok) << ridders.message;
  EXPECT_LE(MultiplierError({ridders.multipliers[0], ridders.multipliers[1]}, published),
            kRiddersMultiplierTolerance);

  // Step period: 3.882 in Bhounsule's code (verified, 4 digits); 3.88246375285 reproduced for
  // the yaml (12 digits, RK4 at h = 5e-4 and 2.5e-4 agreeing to 3e-15 in the state).
  EXPECT_NEAR(g.fp.record.duration, b13["step_period"].as<double>(), kFourDigits);
  const YAML::Node T = BenchmarkValue("simplest_walker.yaml", "stable_gait_gamma_0009_step_period");
  EXPECT_EQ(T["status"].as<std::string>(), "reproduced");
  EXPECT_NEAR(g.fp.record.duration, T["step_period"].as<double>(), 1e-10);
  std::printf("[ measured ] stable period %.12f\n", g.fp.record.duration);
}

TEST(SimplestWalker, UnstableGaitAtGamma0009MatchesBhounsuleAndGarcia) {
  const Map map = MakeMap(0.009);
  // Newton from Garcia's short-period asymptotics (no walking: the gait is unstable).
  const GaitCheck g =
      SolveAndFloquet(map, ToVector(SimplestWalkerAsymptotics::ShortPeriod().SectionState(0.009)));
  ASSERT_TRUE(g.fp.IsSolutionUsable()) << g.fp.FullReport();
  const StateVector x = map.Embed(g.fp.z);

  const YAML::Node b13 =
      BenchmarkValue("simplest_walker.yaml", "unstable_gait_gamma_0009_bhounsule2013_code");
  EXPECT_EQ(b13["status"].as<std::string>(), "verified");
  EXPECT_LE(MaxAbsDiff(x, Doubles(b13["fixed_point"])), kPublishedTolerance);
  const YAML::Node gc =
      BenchmarkValue("simplest_walker.yaml", "unstable_gait_gamma_0009_garcia1998_code");
  EXPECT_EQ(gc["status"].as<std::string>(), "verified");
  EXPECT_NEAR(x[0], gc["theta"].as<double>(), kGarciaUnstableTolerance);
  EXPECT_NEAR(x[1], gc["thetadot"].as<double>(), kGarciaUnstableTolerance);
  EXPECT_NEAR(g.fp.record.duration, b13["step_period"].as<double>(), kFourDigits);

  // Multipliers 4.003864358929642 and 0.459589589797698 (Bhounsule 2014, unverified location,
  // reproduced to 1.1e-13), real, plus the structural zero.
  const YAML::Node b14 =
      BenchmarkValue("simplest_walker.yaml", "unstable_gait_gamma_0009_bhounsule2014");
  EXPECT_EQ(b14["status"].as<std::string>(), "unverified");
  const auto published = NonZero(Complexes(b14["multipliers"]));
  ASSERT_EQ(published.size(), 2u);
  ASSERT_TRUE(g.exact.ok) << g.exact.message;
  EXPECT_LE(MultiplierError({g.exact.multipliers[0], g.exact.multipliers[1]}, published),
            kPublishedTolerance);
  EXPECT_EQ(g.exact.multipliers[0].im, 0.0);
  EXPECT_EQ(g.exact.multipliers[1].im, 0.0);
  EXPECT_LT(g.exact.multipliers[2].abs, kStructuralZero);
  EXPECT_FALSE(g.exact.stable());
  EXPECT_GT(g.exact.max_abs, 1.0);
  ASSERT_TRUE(g.fd.ok) << g.fd.message;
  const double fd_error = MultiplierError({g.fd.multipliers[0], g.fd.multipliers[1]}, published);
  EXPECT_LE(fd_error, kFdMultiplierTolerance);
  EXPECT_FALSE(g.fd.stable());
  std::printf(
      "[ measured ] unstable gait: |z - 2013 code| = %.1e, |theta - Garcia| = %.1e, "
      "|thetadot - Garcia| = %.1e, multipliers exact error %.1e, fd error %.1e, "
      "|mu3| %.1e, period %.12f\n",
      MaxAbsDiff(x, Doubles(b13["fixed_point"])), std::abs(x[0] - gc["theta"].as<double>()),
      std::abs(x[1] - gc["thetadot"].as<double>()),
      MultiplierError({g.exact.multipliers[0], g.exact.multipliers[1]}, published), fd_error,
      g.exact.multipliers[2].abs, g.fp.record.duration);
}

TEST(SimplestWalker, ScuffingRootIsIgnored) {
  // Along the stable gait's step, phi - 2 theta also changes sign near mid-swing (the swing
  // foot passing the stance foot's level); only the crossing with theta < 0 ends the step.
  const Map map = MakeMap(0.009);
  const FixedPointSummary s = Solve(map);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  std::vector<double> guard, theta, time;
  const TrajectorySink sink = [&](double t, const std::vector<double>& row) {
    guard.push_back(row[2] - 2 * row[0]);
    theta.push_back(row[0]);
    time.push_back(t);
  };
  const StepRecord r = map.SampleStep(map.Embed(s.z), 0.0, 0.0, 1e-3, sink);
  ASSERT_TRUE(r.ok());
  // From the first sample after the start (the guard is exactly 0 at the start and grows):
  // the guard changes sign once, downwards, near mid-swing (the scuffing root, ignored); the
  // upward crossing with theta < 0 ends the step and is not sampled.
  ASSERT_GT(guard.size(), 100u);
  int down = 0, up = 0;
  double theta_at_scuff = NAN, t_at_scuff = NAN;
  for (std::size_t k = 2; k < guard.size(); ++k) {
    if (guard[k - 1] > 0 && guard[k] <= 0) {
      ++down;
      theta_at_scuff = theta[k];
      t_at_scuff = time[k];
    }
    if (guard[k - 1] <= 0 && guard[k] > 0) ++up;
  }
  EXPECT_GT(guard[1], 0.0);
  EXPECT_EQ(down, 1);
  EXPECT_EQ(up, 0);
  std::printf("[ measured ] scuffing root at theta = %.4f, t = %.3f of T = %.3f\n", theta_at_scuff,
              t_at_scuff, r.duration);
  EXPECT_LT(r.x_minus[0], 0.0);
  EXPECT_NEAR(r.x_minus[2], 2 * r.x_minus[0], 1e-12);
  const SimplestWalker& w = map.model();
  EXPECT_FALSE(w.GuardArmed(map.Embed(s.z)));
  EXPECT_TRUE(w.GuardArmed(r.x_minus));
}

TEST(SimplestWalker, StableRangeEndsAtGarciasSlope) {
  // "One [period-one gait] is stable when 0 < gamma < 0.015 rad" (Garcia 1998 abstract,
  // verified, 2 digits; 0.0151 in Sec. 5.1 per a transcription, unverified; the flip was
  // reproduced at 0.0150884). Stable at 0.0150, a multiplier below -1 at 0.0152.
  const Map stable = MakeMap(0.0150);
  const GaitCheck a = SolveAndFloquet(stable, std::nullopt);
  ASSERT_TRUE(a.fp.IsSolutionUsable()) << a.fp.FullReport();
  EXPECT_TRUE(a.exact.stable());
  const Map flipped = MakeMap(0.0152);
  const GaitCheck b = SolveAndFloquet(flipped, a.fp.z);
  ASSERT_TRUE(b.fp.IsSolutionUsable()) << b.fp.FullReport();
  EXPECT_FALSE(b.exact.stable());
  EXPECT_LT(b.exact.multipliers[0].re, -1.0);
  EXPECT_EQ(b.exact.multipliers[0].im, 0.0);
  std::printf("[ measured ] max |mu| at gamma 0.0150: %.6f; at 0.0152: %.6f (mu = %.6f)\n",
              a.exact.max_abs, b.exact.max_abs, b.exact.multipliers[0].re);
}

TEST(SimplestWalker, SmallSlopeAsymptotics) {
  // Garcia's theta* ~ Theta0 gamma^(1/3) and step period -> tau0 (unverified coefficients;
  // their O(gamma) terms are off, yaml caution 2: checked at 1e-3 at gamma = 1e-4, where the
  // O(gamma^(2/3)) relative corrections are 2e-3 * 0.19 = 4e-4).
  const Map map = MakeMap(1e-4);
  const FixedPointSummary s = Solve(map);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  const YAML::Node v = BenchmarkValue("simplest_walker.yaml", "asymptotic_fixed_point_long_period");
  EXPECT_NEAR(s.z[0] / std::cbrt(1e-4), v["coefficients"]["Theta0"].as<double>(), 1e-3);
  // tau0 is approached like gamma^(2/3): T - tau0 = 3.4e-3 at gamma = 1e-4 (from the yaml's
  // 1.5e-3 at gamma = 3e-5); checked at 5e-3.
  EXPECT_NEAR(s.record.duration, v["coefficients"]["tau0"].as<double>(), 5e-3);
  std::printf("[ measured ] gamma 1e-4: theta*/gamma^(1/3) = %.6f, T = %.6f\n",
              s.z[0] / std::cbrt(1e-4), s.record.duration);
}

TEST(SimplestWalker, FallIsAReportedOutcome) {
  // Pushed backwards (thetadot > 0) the walker falls back until the leg lies on the slope.
  const Map map = MakeMap(0.009);
  const Eigen::Vector3d z(0.2, 0.3, 0.0);
  const StepRecord r = map.Evaluate(ToVector(z), {});
  EXPECT_EQ(r.outcome, StepOutcome::kFall);
  EXPECT_THAT(r.message, ::testing::HasSubstr("fell"));
  EXPECT_NEAR(std::abs(r.x_minus[0]), std::numbers::pi / 2, 1e-9);
  // No period-one gait on a steep slope: walking from the default start falls.
  const Map steep = MakeMap(0.05);
  const FixedPointSummary s = Solve(steep);
  EXPECT_FALSE(s.IsSolutionUsable());
}

TEST(SimplestWalkerParams, InfoDescribesTheStructDefaults) {
  const SimplestWalkerParams p;
  ASSERT_EQ(SimplestWalkerParams::Info().size(), 1u);
  const ParameterInfo& info = SimplestWalkerParams::Info()[0];
  EXPECT_EQ(info.name, "gamma");
  EXPECT_EQ(info.unit, "rad");
  EXPECT_EQ(info.default_value, p.gamma);
  EXPECT_TRUE(SimplestWalkerParams::Choices().empty());
}

TEST(SimplestWalkerParams, RejectsBadInputNamingTheField) {
  SimplestWalkerParams p;
  p.gamma = 2.0;
  try {
    p.Validate();
    ADD_FAILURE() << "gamma = 2 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("gamma = 2"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("pi/2"));
  }
  EXPECT_THROW((void)SimplestWalker(SimplestWalkerParams{NAN}), std::invalid_argument);
  EXPECT_THROW(p.Set("beta", 0.0), std::invalid_argument);
  EXPECT_THROW((void)p.Get("g"), std::invalid_argument);
  EXPECT_THROW(p.SetChoice("control", "passive"), std::invalid_argument);
  Map map = MakeMap(0.009);
  EXPECT_THROW(map.SetParameter("gamma", -2.0), std::invalid_argument);
  EXPECT_EQ(map.GetParameter("gamma"), 0.009);
  // A section state of the wrong size is bad input too.
  SectionVector z2(2);
  z2 << 0.2, -0.2;
  EXPECT_THROW((void)map.Evaluate(z2, {}), std::invalid_argument);
}

}  // namespace
}  // namespace gaitcont
