// The fastest stable gait of the seed walker: the optimum is
// feasible by an independent gait solve, at least as fast as every feasible point of a coarse
// grid computed here, and the same twice with the same seed.
#include "gaitcont/optimize/gait_optimizer.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gaitcont/io/json.h"
#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"

namespace gaitcont {
namespace {

using ::testing::HasSubstr;

// Gaits are solved to ||P(z) - z||_inf <= 1e-12 (the solvers' tolerance); two solvers
// agree on z to ~1e-11 (tests/poincare/gait_test.cc), so on the speed, whose sensitivity to z
// is O(1), to about the same. 1e-9 leaves two decades.
constexpr double kSpeedAgreement = 1e-9;
constexpr double kFixedPointAgreement = 1e-9;
// FD multipliers agree with the exact ones to ~1e-8 (tests/poincare/gait_test.cc).
constexpr double kMultiplierAgreement = 1e-7;
// Specific resistance = tan(phi) in theory; the input-work quadrature and the CoM progress
// are each integrated to rtol 1e-11 (as in tests/poincare/gait_test.cc).
constexpr double kSpecificResistanceTolerance = 1e-9;

std::unique_ptr<ReturnMap> TableOne() { return MakeReturnMap("torso_biped"); }

// The default run, computed once for the tests that only read it.
const GaitOptimizationSummary& DefaultRun() {
  static const GaitOptimizationSummary s = [] {
    auto map = TableOne();
    const GaitOptimizationOptions defaults;
    return OptimizeGait(*map, defaults);
  }();
  return s;
}

struct Check {
  bool converged = false;
  bool feasible = false;
  double speed = 0.0;
  GaitResult gait;
};

// The test's own feasibility verdict: by default Ceres (not the optimiser's Newton) for the
// fixed point, and finite-difference multipliers (not the optimiser's exact ones).
Check Classify(const GaitResult& g, double margin, double epsilon) {
  Check c;
  c.gait = g;
  c.converged = g.converged;
  if (!g.converged || !g.floquet_fd || !g.floquet_fd->ok) return c;
  c.speed = g.figures.speed;
  c.feasible = g.floquet_fd->max_abs <= 1.0 - margin && g.figures.monitor_min >= epsilon &&
               g.figures.speed > 0.0;
  return c;
}

Check SolveIndependently(const ReturnMap& map, const std::optional<SectionVector>& guess,
                         double margin, double epsilon,
                         FixedPointSolverType solver = FixedPointSolverType::kCeres) {
  GaitOptions o;
  o.fixed_point.solver = solver;
  o.fixed_point.initial_guess = guess;
  o.floquet_fd = true;
  o.floquet_exact = false;
  return Classify(SolveGait(map, o), margin, epsilon);
}

TEST(GaitOptimizerTest, DefaultOptimumIsFeasibleByAnIndependentSolve) {
  const GaitOptimizationSummary& s = DefaultRun();
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  std::cout << s.FullReport();
  ASSERT_EQ(s.optimum.size(), 2u);
  const double psi = s.optimum[0], R = s.optimum[1];
  EXPECT_GE(psi, -0.3);
  EXPECT_LE(psi, 0.3);
  EXPECT_GE(R, 0.0);
  EXPECT_LE(R, 0.5);

  // Independent path to the optimum: from the Table I gait (found by walking), along the
  // straight line in (psi, R) in small steps, each solved by Ceres from the previous gait.
  auto map = TableOne();
  Check c = SolveIndependently(*map, std::nullopt, s.margin, s.min_monitor);
  ASSERT_TRUE(c.converged);
  constexpr int kSteps = 40;
  for (int k = 1; k <= kSteps; ++k) {
    const double t = static_cast<double>(k) / kSteps;
    map->SetParameters({{"psi", t * psi}, {"R", 0.3 + t * (R - 0.3)}}, {});
    c = SolveIndependently(*map, c.gait.fixed_point.z, s.margin, s.min_monitor);
    ASSERT_TRUE(c.converged) << "lost the gait at t = " << t << ": " << c.gait.fixed_point.message;
  }
  std::cout << fmt::format(
      "independent solve: |dv| = {:.1e}, |dz|_inf = {:.1e}, |d max|mu|| (fd vs exact) = {:.1e}\n",
      std::abs(c.speed - s.speed),
      (c.gait.fixed_point.z - s.gait.fixed_point.z).lpNorm<Eigen::Infinity>(),
      std::abs(c.gait.floquet_fd->max_abs - s.gait.max_multiplier_abs()));
  EXPECT_TRUE(c.feasible) << "max |mu| (fd) " << c.gait.floquet_fd->max_abs << ", min thetadot_H "
                          << c.gait.figures.monitor_min;
  EXPECT_NEAR(c.speed, s.speed, kSpeedAgreement);
  EXPECT_LE((c.gait.fixed_point.z - s.gait.fixed_point.z).lpNorm<Eigen::Infinity>(),
            kFixedPointAgreement);
  EXPECT_NEAR(c.gait.floquet_fd->max_abs, s.gait.max_multiplier_abs(), kMultiplierAgreement);
  EXPECT_LE(s.gait.max_multiplier_abs(), 1.0 - s.margin);
  EXPECT_GE(s.gait.figures.monitor_min, s.min_monitor);
  EXPECT_TRUE(s.gait.stable());
  // The search trades no efficiency: the specific resistance stays tan(phi) ([UVPDW],
  // Sec. V-A), to the 1e-9 that tests/poincare/gait_test.cc holds it to at Table I.
  EXPECT_NEAR(s.gait.figures.specific_resistance, std::tan(0.01), kSpecificResistanceTolerance);
}

TEST(GaitOptimizerTest, TheStartIsTableOneAndTheOptimumIsFaster) {
  const GaitOptimizationSummary& s = DefaultRun();
  ASSERT_TRUE(s.IsSolutionUsable());
  auto map = TableOne();
  const Check t1 = SolveIndependently(*map, std::nullopt, s.margin, s.min_monitor);
  ASSERT_TRUE(t1.feasible);
  EXPECT_EQ(s.start, (std::vector<double>{0.0, 0.3}));
  EXPECT_FALSE(s.start_clamped);
  EXPECT_TRUE(s.start_feasible);
  EXPECT_NEAR(s.start_speed(), t1.speed, kSpeedAgreement);
  EXPECT_GT(s.gain(), 0.0);
  EXPECT_NEAR(s.gain(), s.speed - t1.speed, kSpeedAgreement);
  // Every evaluation after the first warm-starts (the cache holds the start's gait).
  EXPECT_EQ(s.warm_starts, s.optimizer.evaluations - 1) << s.FullReport();
  EXPECT_GT(s.cold_starts, 0);  // ... and the global search meets points without a gait
  EXPECT_GT(s.optimizer.undefined_evaluations, 0);
}

TEST(GaitOptimizerTest, AtLeastAsFastAsEveryFeasiblePointOfACoarseGrid) {
  const GaitOptimizationSummary& s = DefaultRun();
  ASSERT_TRUE(s.IsSolutionUsable());
  // psi in -0.3:0.05:0.3, R in 0:0.05:0.5. A point is feasible when some gait there meets
  // the constraints; gaits are found by walking from the default start and, since walking
  // misses stable gaits whose basin does not hold the default start, by sweeping each row in
  // psi both ways from every point where walking worked, each solve from the previous gait.
  constexpr int kPsi = 13, kR = 11;
  // Newton here: the grid's independence is in where it looks and in the FD multipliers;
  // Ceres' Levenberg-Marquardt costs several times more where no gait exists.
  constexpr FixedPointSolverType kGridSolver = FixedPointSolverType::kNewton;
  auto map = TableOne();
  std::vector<std::vector<double>> speed(kR, std::vector<double>(kPsi, -1.0));  // -1: infeasible
  int feasible = 0;
  double best = -1.0, best_psi = 0.0, best_R = 0.0;
  auto record = [&](int i, int j, const Check& c) {
    if (c.feasible && c.speed > speed[i][j]) speed[i][j] = c.speed;
  };
  for (int i = 0; i < kR; ++i) {
    const double R = 0.05 * i;
    std::vector<std::optional<SectionVector>> cold(kPsi);
    for (int j = 0; j < kPsi; ++j) {
      map->SetParameters({{"psi", -0.3 + 0.05 * j}, {"R", R}}, {});
      const Check c = SolveIndependently(*map, std::nullopt, s.margin, s.min_monitor, kGridSolver);
      record(i, j, c);
      if (c.converged) cold[j] = c.gait.fixed_point.z;
    }
    for (int j0 = 0; j0 < kPsi; ++j0) {
      if (!cold[j0]) continue;
      for (int dir : {-1, +1}) {
        SectionVector z = *cold[j0];
        for (int j = j0 + dir; j >= 0 && j < kPsi; j += dir) {
          map->SetParameters({{"psi", -0.3 + 0.05 * j}, {"R", R}}, {});
          const Check c = SolveIndependently(*map, z, s.margin, s.min_monitor, kGridSolver);
          if (!c.converged) break;
          record(i, j, c);
          z = c.gait.fixed_point.z;
        }
      }
    }
    for (int j = 0; j < kPsi; ++j) {
      if (speed[i][j] < 0) continue;
      ++feasible;
      if (speed[i][j] > best) {
        best = speed[i][j];
        best_psi = -0.3 + 0.05 * j;
        best_R = R;
      }
    }
  }
  std::cout << fmt::format(
      "grid: {} of {} points feasible; fastest v = {:.9f} at psi = {}, "
      "R = {}; optimum v = {:.9f}\n",
      feasible, kPsi * kR, best, best_psi, best_R, s.speed);
  ASSERT_GT(feasible, 0);
  EXPECT_GE(s.speed, best - kSpeedAgreement)
      << "grid point psi = " << best_psi << ", R = " << best_R << " is faster";
  // The grid is coarse: the optimum may beat it, but not by more than the speed varies over
  // one grid cell (|dv/dpsi| ~ 1 m/s/rad near the optimum, times half a cell of 0.05 rad).
  EXPECT_LE(s.speed - best, 0.05);
}

TEST(GaitOptimizerTest, WalkingFromTheDefaultStartMissesTheOptimumTheWarmStartReachesIt) {
  // The documented reason for warm starts (gait_optimizer.h): the optimum's stable gait is
  // not reached by walking from the default start.
  const GaitOptimizationSummary& s = DefaultRun();
  ASSERT_TRUE(s.IsSolutionUsable());
  auto map = TableOne();
  map->SetParameters({{"psi", s.optimum[0]}, {"R", s.optimum[1]}}, {});
  GaitOptions cold;
  const GaitResult g = SolveGait(*map, cold);
  EXPECT_FALSE(g.converged) << "walking found it: the warm start is not what makes it reachable";
  EXPECT_EQ(g.fixed_point.termination, FixedPointTermination::kWarmupFailed);
}

TEST(GaitOptimizerTest, SameResultTwiceWithTheSameSeed) {
  for (auto a : {OptimizationAlgorithm::kDirectL, OptimizationAlgorithm::kIsres}) {
    GaitOptimizationOptions o;
    o.optimizer.algorithm = a;
    o.optimizer.seed = 7;
    // Fewer evaluations than the default: reproducibility does not need the whole budget,
    // and isres spends many of them at costly points without a gait.
    o.optimizer.max_global_evaluations = 60;
    auto map = TableOne();
    const GaitOptimizationSummary first = OptimizeGait(*map, o);
    const GaitOptimizationSummary second = OptimizeGait(*map, o);
    ASSERT_TRUE(first.IsSolutionUsable()) << first.FullReport();
    EXPECT_EQ(first.optimum, second.optimum) << ToString(a);  // bit for bit
    EXPECT_EQ(first.speed, second.speed);
    EXPECT_EQ(first.optimizer.evaluations, second.optimizer.evaluations);
    EXPECT_EQ(first.gait_solves, second.gait_solves);
    EXPECT_EQ(first.gait.fixed_point.z, second.gait.fixed_point.z);
  }
}

TEST(GaitOptimizerTest, AllAlgorithmsAgreeOnTheOptimum) {
  const GaitOptimizationSummary& ref = DefaultRun();
  ASSERT_TRUE(ref.IsSolutionUsable());
  for (auto a : {OptimizationAlgorithm::kCobyla, OptimizationAlgorithm::kMlsl}) {
    GaitOptimizationOptions o;
    o.optimizer.algorithm = a;
    auto map = TableOne();
    const GaitOptimizationSummary s = OptimizeGait(*map, o);
    ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
    // The maximum is flat in psi (quadratic): speeds agree far better than the points.
    // xtol 1e-6 of the 0.6 rad width puts psi within a few 1e-6 rad of the maximum,
    // where v is within (1e-5)^2 |v''| / 2 ~ 1e-9 of it; measured agreement ~1e-11.
    EXPECT_NEAR(s.speed, ref.speed, 1e-8) << ToString(a);
    EXPECT_NEAR(s.optimum[0], ref.optimum[0], 1e-4) << ToString(a);
    EXPECT_NEAR(s.optimum[1], ref.optimum[1], 1e-6) << ToString(a);
  }
}

TEST(GaitOptimizerTest, ALargerMarginIsAnActiveConstraint) {
  GaitOptimizationOptions o;
  o.margin = 0.3;  // max |multiplier| <= 0.7, below the 0.836 of the default optimum
  auto map = TableOne();
  const GaitOptimizationSummary s = OptimizeGait(*map, o);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  EXPECT_LE(s.gait.max_multiplier_abs(), 0.7);
  // COBYLA ends on the constraint to within its final trust radius (1e-6 of the widths);
  // the multiplier moves by O(1) per unit of psi or R there. Measured: 0.7 - 7e-12.
  EXPECT_GE(s.gait.max_multiplier_abs(), 0.7 - 1e-5) << s.FullReport();
  EXPECT_LT(s.speed, DefaultRun().speed);
  EXPECT_GT(s.speed, s.start_speed());
}

TEST(GaitOptimizerTest, NoStableGaitAnywhereIsReportedNotThrown) {
  GaitOptimizationOptions o;
  o.margin = 0.9;  // max |multiplier| <= 0.1: no gait in the box decays that fast
  o.optimizer.max_global_evaluations = 60;
  auto map = TableOne();
  GaitOptimizationSummary s;
  ASSERT_NO_THROW(s = OptimizeGait(*map, o));
  EXPECT_FALSE(s.IsSolutionUsable());
  EXPECT_FALSE(s.feasible_found);
  EXPECT_EQ(s.termination, OptimizerTermination::kNoFeasiblePoint);
  EXPECT_THAT(s.message, HasSubstr("no stable gait"));
  const auto j = nlohmann::json::parse(GaitOptimizationReportJson(*map, s));
  EXPECT_TRUE(j["optimum"].is_null());
  EXPECT_TRUE(j["speed"].is_null());
  EXPECT_FALSE(j["usable"].get<bool>());
  EXPECT_TRUE(j["start_speed"].is_number());  // Table I has a gait, just not stable enough
}

TEST(GaitOptimizerTest, InadmissibleCombinationsAreInfeasiblePoints) {
  // Optimising R and b together with a = 0.1: the model requires R < a + b = 0.1 + b, which
  // fails in part of the box (R - b >= 0.1); each bound alone is admissible with the other
  // parameter at its current value (R = 0.1, b = 0.5). Those points have no gait.
  GaitOptimizationOptions o;
  o.variables = {{"R", 0.0, 0.55}, {"b", 0.05, 0.5}};
  o.optimizer.max_global_evaluations = 60;
  auto map = TableOne();
  map->SetParameter("a", 0.1);
  map->SetParameter("R", 0.1);
  GaitOptimizationSummary s;
  ASSERT_NO_THROW(s = OptimizeGait(*map, o));
  EXPECT_GT(s.inadmissible_points, 0) << s.FullReport();
  EXPECT_GE(s.optimizer.undefined_evaluations, s.inadmissible_points);
}

TEST(GaitOptimizerTest, BadOptionsThrowNamingTheField) {
  auto map = TableOne();
  auto expect_throw = [&](const GaitOptimizationOptions& o, const std::string& word) {
    try {
      (void)OptimizeGait(*map, o);
      ADD_FAILURE() << "accepted; expected an error naming " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(word));
    }
  };
  // Each case on fresh default options.
  auto with = [](auto modify) {
    GaitOptimizationOptions o;
    modify(o);
    return o;
  };
  expect_throw(with([](auto& o) { o.margin = 1.0; }), "margin");
  expect_throw(with([](auto& o) { o.variables = {{"R", 0.0, 1.0}}; }), "a + b");
  expect_throw(with([](auto& o) {
                 o.variables = {{"gravity", 1.0, 2.0}};
               }),
               "'gravity' is not a numeric parameter");
  expect_throw(with([](auto& o) { o.cache_size = 0; }), "cache_size");
  expect_throw(with([](auto& o) { o.optimizer.xtol = -1.0; }), "optimizer.xtol");
  expect_throw(with([](auto& o) { o.min_monitor = std::nan(""); }), "min_monitor");
}

TEST(GaitOptimizerTest, EveryDefaultComesFromTheModel) {
  // The seed walker: its design variables psi, R and its monitor's threshold 0.05 rad/s.
  const GaitOptimizationSummary& seed = DefaultRun();
  ASSERT_EQ(seed.variables.size(), 2u);
  EXPECT_EQ(seed.variables[0].name, "psi");
  EXPECT_EQ(seed.variables[1].name, "R");
  EXPECT_EQ(seed.monitor, "thetaH_dot");
  EXPECT_EQ(seed.min_monitor, 0.05);
  EXPECT_THAT(seed.FullReport(), HasSubstr("min thetadot_H >= 0.05 rad/s"));

  // The rimless wheel: its spoke angle, no monitor threshold. Each stable rolling gait is a
  // feasible point; the optimum is at least as fast as every one of a grid in alpha.
  auto wheel = MakeReturnMap("rimless_wheel");
  GaitOptimizationOptions o;
  o.optimizer.max_global_evaluations = 60;
  const GaitOptimizationSummary s = OptimizeGait(*wheel, o);
  ASSERT_EQ(s.variables.size(), 1u);
  EXPECT_EQ(s.variables[0].name, "alpha");
  EXPECT_EQ(s.monitor, "theta_dot");
  EXPECT_EQ(s.min_monitor, -std::numeric_limits<double>::infinity());
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  int feasible = 0;
  for (int k = 0; k <= 10; ++k) {
    auto at = wheel->Clone();
    at->SetParameter("alpha", 0.2 + 0.025 * k);
    const Check c = SolveIndependently(*at, std::nullopt, o.margin, -1e300);
    if (!c.feasible) continue;
    ++feasible;
    EXPECT_GE(s.speed, c.speed - kSpeedAgreement) << "alpha = " << 0.2 + 0.025 * k;
  }
  EXPECT_GT(feasible, 2);

  // A model that proposes no design variables: the user must name them.
  auto walker = MakeReturnMap("simplest_walker");
  try {
    (void)OptimizeGait(*walker, GaitOptimizationOptions{});
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("simplest_walker proposes no design variables"));
  }
}

TEST(GaitOptimizerTest, AStartOutsideTheBoundsIsClampedAndReported) {
  GaitOptimizationOptions o;
  o.variables = {{"psi", 0.02, 0.1}, {"R", 0.4, 0.5}};
  o.optimizer.algorithm = OptimizationAlgorithm::kCobyla;
  auto map = TableOne();  // psi = 0, R = 0.3: outside
  const GaitOptimizationSummary s = OptimizeGait(*map, o);
  EXPECT_TRUE(s.start_clamped);
  EXPECT_EQ(s.optimizer.start, (std::vector<double>{0.02, 0.4}));
  EXPECT_EQ(s.start, (std::vector<double>{0.0, 0.3}));
  EXPECT_TRUE(s.start_gait.converged);  // the start's own gait, for the gain
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  EXPECT_NEAR(s.speed, DefaultRun().speed, 1e-8);  // the same optimum lies in this box
}

}  // namespace
}  // namespace gaitcont
