// The gait finder and its homotopy map on return maps with closed-form fixed points
// (toy_maps.h): what is found, on which branch, and how a failure is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "continuation/toy_maps.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/continuation/homotopy_map.h"

namespace gaitcont {
namespace {

using ::testing::ContainsRegex;
using testing::FallingMap;
using testing::FoldMap;
using ::testing::HasSubstr;
using testing::LogisticMap;
using testing::Vec;

// The solver's residual tolerance is 1e-12; with |P' - 1| >= 0.3 at the points compared here
// the fixed point is then known to 1e-12 / 0.3 < 4e-12.
constexpr double kZTolerance = 1e-11;

HomotopySource Source(double p, double z) {
  return {"p = " + FormatDouble(p), {{"p", p}, {"c", 0.0}}, Vec({z})};
}

GaitFinderOptions HomotopyOnly(const HomotopySource& source) {
  GaitFinderOptions o;
  o.source = source;
  o.warmup = false;
  o.multistart = false;
  o.gait.floquet_fd = false;
  return o;
}

TEST(HomotopyMap, MovesEveryChangingParameterOnTheLineAndHitsTheEndsExactly) {
  HomotopyReturnMap h(std::make_unique<testing::ToyMap>(FoldMap(0.0)), {{"p", 0.1}, {"c", 2.0}},
                      {{"p", 0.7}, {"c", 2.0}});
  EXPECT_EQ(h.GetParameter("homotopy"), 0.0);
  EXPECT_EQ(h.GetParameter("p"), 0.1);
  h.SetParameter("homotopy", 0.25);
  EXPECT_DOUBLE_EQ(h.GetParameter("p"), 0.1 + 0.25 * 0.6);
  EXPECT_EQ(h.GetParameter("c"), 2.0);
  h.SetParameter("homotopy", 1.0);
  EXPECT_EQ(h.GetParameter("p"), 0.7);  // exactly the target, no rounding
  EXPECT_EQ(h.DescribeAt(0.5), "p = 0.4");
  auto copy = h.Clone();
  EXPECT_EQ(copy->GetParameter("homotopy"), 1.0);
  EXPECT_EQ(copy->GetParameter("p"), 0.7);
  EXPECT_THROW(h.SetParameter("homotopy", 1.5), std::invalid_argument);
  EXPECT_THROW(h.SetParameter("homotopy", -0.1), std::invalid_argument);
  EXPECT_EQ(h.GetParameter("p"), 0.7);  // unchanged by the refused value
  EXPECT_THROW(HomotopyReturnMap(std::make_unique<testing::ToyMap>(FoldMap(0.0)), {{"q", 1.0}},
                                 {{"q", 2.0}}),
               std::invalid_argument);
}

TEST(GaitFinder, FollowsTheSourceBranchToTheTarget) {
  // Upper branch of the fold map z = 0.2 + sqrt(p - 0.3), followed from p = 1 to p = 0.5.
  // Newton from the source's z would also converge, but here to the branch's own point.
  auto map = FoldMap(0.5);
  const GaitResult g =
      FindGait(map, HomotopyOnly(Source(1.0, testing::kFoldZ + std::sqrt(1.0 - testing::kFoldP))));
  ASSERT_TRUE(g.converged) << GaitSearchSummary(g);
  EXPECT_NEAR(g.fixed_point.z[0], testing::kFoldZ + std::sqrt(0.5 - testing::kFoldP), kZTolerance);
  ASSERT_FALSE(g.attempts.empty());
  EXPECT_EQ(g.attempts.back().strategy, GaitStrategy::kHomotopy);
  EXPECT_TRUE(g.attempts.back().found);
  EXPECT_EQ(g.attempts.back().detail, "from p = 1");
}

TEST(GaitFinder, BeyondAFoldSaysNoneAndNamesTheFold) {
  auto map = FoldMap(0.1);  // no fixed point below p = 0.3
  const GaitResult g =
      FindGait(map, HomotopyOnly(Source(1.0, testing::kFoldZ + std::sqrt(1.0 - testing::kFoldP))));
  EXPECT_FALSE(g.converged);
  // No point, residual or figures that could be read as a gait.
  EXPECT_EQ(g.fixed_point.z.size(), 0);
  EXPECT_TRUE(std::isnan(g.fixed_point.residual));
  EXPECT_FALSE(g.floquet_exact.has_value());
  ASSERT_EQ(g.attempts.size(), 1u);
  EXPECT_EQ(g.attempts[0].end, "fold");
  // The fold is located to 1e-6 in lambda, 0.9e-6 in p: "p = 0.3" to the 7 digits printed.
  EXPECT_THAT(g.attempts[0].message, HasSubstr("fold at p = 0.3 before p = 0.1"));
  EXPECT_THAT(GaitSearchSummary(g), HasSubstr("homotopy from p = 1: reached a fold"));
}

TEST(GaitFinder, APhysicalEndOnTheWayIsNamedWithItsOutcome) {
  // z* = p + c; the map fails where z > 1: the branch from p = 0 ends at p = 1.
  auto map = FallingMap(1.5);
  const GaitResult g = FindGait(map, HomotopyOnly(Source(0.0, 0.0)));
  EXPECT_FALSE(g.converged);
  ASSERT_EQ(g.attempts.size(), 1u);
  EXPECT_EQ(g.attempts[0].end, "fall");
  // A physical end is located to 1e-4 in lambda (1.5e-4 in p), from below: p = 1 or
  // 0.99985 ... 0.9999999.
  EXPECT_THAT(g.attempts[0].message,
              ContainsRegex("the branch ends at p = (1|0\\.999[89][0-9]*) before p = 1\\.5: fall"));
}

TEST(GaitFinder, TriesTheStrategiesInOrderAndStopsAtTheFirstThatFinds) {
  // z* = p = 0.5. The guess z = 2 lies where the map fails; the homotopy from p = 0 finds it.
  auto map = FallingMap(0.5);
  GaitFinderOptions o = HomotopyOnly(Source(0.0, 0.0));
  o.gait.fixed_point.initial_guess = Vec({2.0});
  const GaitResult g = FindGait(map, o);
  ASSERT_TRUE(g.converged) << GaitSearchSummary(g);
  EXPECT_NEAR(g.fixed_point.z[0], 0.5, kZTolerance);
  ASSERT_EQ(g.attempts.size(), 2u);
  EXPECT_EQ(g.attempts[0].strategy, GaitStrategy::kGuess);
  EXPECT_FALSE(g.attempts[0].found);
  EXPECT_EQ(g.attempts[1].strategy, GaitStrategy::kHomotopy);
  EXPECT_TRUE(g.attempts[1].found);
}

TEST(GaitFinder, PeriodTwoBySwitchingAtThePeriodDoublingOnTheWay) {
  // Logistic map: the fixed point 1 - 1/p doubles at p = 3; at p = 3.2 the period-2 orbit is
  // z = (p + 1 +- sqrt((p - 3)(p + 1))) / (2p).
  auto map = LogisticMap(3.2);
  GaitFinderOptions o = HomotopyOnly(Source(2.8, 1.0 - 1.0 / 2.8));
  o.period = 2;
  const GaitResult g = FindGait(map, o);
  ASSERT_TRUE(g.converged) << GaitSearchSummary(g);
  EXPECT_EQ(g.period, 2);
  const double p = 3.2, d = std::sqrt((p - 3) * (p + 1));
  const double lo = (p + 1 - d) / (2 * p), hi = (p + 1 + d) / (2 * p);
  const double z = g.fixed_point.z[0];
  // Either point of the orbit; |d(P^2)/dz - 1| = |4 + 2p - p^2 - 1| = 0.16 at p = 3.2.
  EXPECT_NEAR(std::min(std::abs(z - lo), std::abs(z - hi)), 0.0, 1e-10);
  EXPECT_THAT(g.attempts.back().message, HasSubstr("period doubling at p = 3"));
  // The period-2 orbit's multiplier 4 + 2p - p^2 = 0.16.
  ASSERT_TRUE(g.floquet_exact.has_value());
  EXPECT_NEAR(g.floquet_exact->multipliers.front().re, 4 + 2 * p - p * p, 1e-8);
}

TEST(GaitFinder, APeriodOneAnswerIsNotAPeriodTwoGait) {
  // Below the period doubling only the fixed point exists: P^2's fixed point found from the
  // guess is the period-1 gait, which the finder refuses.
  auto map = LogisticMap(2.5);
  GaitFinderOptions o;
  o.period = 2;
  o.homotopy = o.warmup = o.multistart = false;
  o.gait.fixed_point.initial_guess = Vec({0.55});
  const GaitResult g = FindGait(map, o);
  EXPECT_FALSE(g.converged);
  ASSERT_EQ(g.attempts.size(), 1u);
  EXPECT_THAT(g.attempts[0].message, HasSubstr("period-1 gait, not a period-2 one"));
}

TEST(GaitFinder, BadOptionsAreRefused) {
  auto map = FoldMap(0.5);
  GaitFinderOptions o;
  o.period = 0;
  EXPECT_THROW((void)FindGait(map, o), std::invalid_argument);
  o.period = 1;
  for (const double step : {0.0, 1.5, std::nan("")}) {
    GaitFinderOptions bad = o;
    bad.homotopy_max_step = step;
    std::string why;
    EXPECT_FALSE(bad.IsValid(&why)) << step;
    EXPECT_THAT(why, HasSubstr("homotopy_max_step")) << why;
  }
  o.gait.fixed_point.initial_guess = Vec({1.0, 2.0});  // the map's dimension is 1
  EXPECT_THROW((void)FindGait(map, o), std::invalid_argument);
}

TEST(GaitFinder, LargerHomotopyStepsFollowTheSameBranchInFewerMaps) {
  // As above, with steps of up to half the path (a scan's path to its neighbouring cell):
  // the same point of the upper branch, with fewer map evaluations.
  auto map = FoldMap(0.5);
  GaitFinderOptions o =
      HomotopyOnly(Source(1.0, testing::kFoldZ + std::sqrt(1.0 - testing::kFoldP)));
  const GaitResult tenth = FindGait(map, o);
  o.homotopy_max_step = 0.5;
  const GaitResult half = FindGait(map, o);
  ASSERT_TRUE(tenth.converged && half.converged) << GaitSearchSummary(half);
  EXPECT_NEAR(half.fixed_point.z[0], testing::kFoldZ + std::sqrt(0.5 - testing::kFoldP),
              kZTolerance);
  EXPECT_LT(half.attempts.back().map_evaluations, tenth.attempts.back().map_evaluations);
}

}  // namespace
}  // namespace gaitcont
