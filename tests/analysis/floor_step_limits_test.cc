// The largest step down and up the Table I gait survives.
#include <gtest/gtest.h>

#include <stdexcept>

#include "analysis/analysis_test_util.h"
#include "gaitcont/analysis/floor_step_limits.h"

namespace gaitcont {
namespace {

using analysis_test::SolveOrDie;
using analysis_test::TableOne;

TEST(FloorStepLimitsTest, TheLimitsSeparateRecoveryFromFailure) {
  auto map = TableOne(1e-11);
  const GaitResult g = SolveOrDie(*map);
  FloorStepLimitOptions o;
  o.max_height = 0.2;
  o.height_tolerance = 1e-4;
  o.recovery_steps = 100;
  const FloorStepLimits l = LargestFloorSteps(*map, g.fixed_point.z, o);
  std::printf("step down %.5f m (fails at %.5f: %s), step up %.5f m (fails at %.5f: %s)\n",
              l.down.height, l.down.failed_height, l.down.failure.c_str(), l.up.height,
              l.up.failed_height, l.up.failure.c_str());
  for (const auto* lim : {&l.down, &l.up}) {
    ASSERT_TRUE(lim->bracketed);
    EXPECT_TRUE(lim->ok);
    EXPECT_GT(lim->height, 0.0);
    EXPECT_LE(lim->failed_height - lim->height, o.height_tolerance);
    EXPECT_FALSE(lim->failure.empty());
    EXPECT_GT(lim->recovery_steps, 0);
  }
  // Checked again independently of the bisection: the walk recovers at the limit and not at
  // the failed height.
  std::string why;
  EXPECT_GT(RecoveryAfterFloorStep(*map, g.fixed_point.z, -l.down.height, o, &why), 0);
  EXPECT_EQ(RecoveryAfterFloorStep(*map, g.fixed_point.z, -l.down.failed_height, o, &why), 0);
  EXPECT_FALSE(why.empty());
  EXPECT_GT(RecoveryAfterFloorStep(*map, g.fixed_point.z, l.up.height, o, &why), 0);
  EXPECT_EQ(RecoveryAfterFloorStep(*map, g.fixed_point.z, l.up.failed_height, o, &why), 0);
}

// Where no height tried is recovered from, the direction has no limit: not 0 "back in 0
// steps", but ok = false, no height and the reason. Here z* is given 1e-8 off the fixed point
// (solved to ~1e-12) and recovery_tolerance is 1e-10: every walk, the undisturbed one too,
// settles on the true fixed point, 1e-8 from the z* it is measured against, so the reason
// names z* (as a recovery tolerance below the accuracy of z* does on the command line).
TEST(FloorStepLimitsTest, NoHeightRecoveredFromIsAFailureNotALimitOfZero) {
  auto map = TableOne(1e-11);
  const GaitResult g = SolveOrDie(*map);
  SectionVector z_off = g.fixed_point.z;
  z_off[0] += 1e-8;
  FloorStepLimitOptions o;
  o.max_height = 0.02;
  o.height_tolerance = 1e-3;
  o.recovery_steps = 30;
  o.recovery_tolerance = 1e-10;
  std::string why;
  ASSERT_EQ(RecoveryAfterFloorStep(*map, z_off, 0.0, o, &why), 0);
  const FloorStepLimits l = LargestFloorSteps(*map, z_off, o);
  EXPECT_FALSE(l.ok());
  for (const auto* lim : {&l.down, &l.up}) {
    EXPECT_FALSE(lim->ok);
    EXPECT_TRUE(lim->bracketed);
    EXPECT_EQ(lim->height, 0.0);
    EXPECT_EQ(lim->recovery_steps, 0);
    // The bisection's smallest height: 0.02 / 2^5 = 6.25e-4, within the tolerance of 0.
    EXPECT_LE(lim->failed_height, o.height_tolerance);
    EXPECT_GT(lim->failed_height, 0.0);
    EXPECT_NE(lim->failure.find("no height recovered from"), std::string::npos) << lim->failure;
    EXPECT_NE(lim->failure.find("undisturbed walk"), std::string::npos) << lim->failure;
  }
  // The same z* with a tolerance it meets (1e-6 > 1e-8): limits in both directions.
  o.recovery_tolerance = 1e-6;
  const FloorStepLimits ok = LargestFloorSteps(*map, z_off, o);
  EXPECT_TRUE(ok.ok());
  EXPECT_GT(ok.down.height, 0.0);
  EXPECT_GT(ok.up.height, 0.0);
}

// An unstable gait (the compass gait's period-1 gait past its flip, max |mu| ~ 1.18 at 0.08
// rad): a disturbance grows, no height is recovered from in either direction.
TEST(FloorStepLimitsTest, AnUnstableGaitHasNoLimit) {
  auto map = analysis_test::CompassGait(0.08);
  const GaitResult g = analysis_test::CompassGaitAt(*map);
  ASSERT_TRUE(g.converged);
  ASSERT_GT(g.max_multiplier_abs(), 1.0);
  FloorStepLimitOptions o;
  o.max_height = 0.02;
  o.height_tolerance = 1e-3;
  o.recovery_steps = 200;
  const FloorStepLimits l = LargestFloorSteps(*map, g.fixed_point.z, o);
  EXPECT_FALSE(l.ok());
  for (const auto* lim : {&l.down, &l.up}) {
    EXPECT_FALSE(lim->ok);
    EXPECT_EQ(lim->height, 0.0);
    EXPECT_NE(lim->failure.find("no height recovered from"), std::string::npos) << lim->failure;
  }
}

TEST(FloorStepLimitsTest, RefusesModelsWithoutTheHookAndBadOptions) {
  auto walker = MakeReturnMap("simplest_walker");
  EXPECT_THROW((void)LargestFloorSteps(*walker, walker->DefaultStart(), {}), std::invalid_argument);
  auto map = TableOne();
  FloorStepLimitOptions o;
  o.max_height = -1;
  EXPECT_THROW((void)LargestFloorSteps(*map, map->DefaultStart(), o), std::invalid_argument);
  o.max_height = 0.1;
  o.recovery_steps = 0;
  EXPECT_THROW((void)LargestFloorSteps(*map, map->DefaultStart(), o), std::invalid_argument);
}

}  // namespace
}  // namespace gaitcont
