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
