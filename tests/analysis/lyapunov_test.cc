// Lyapunov exponents of the return map by the QR method: on the stable Table I gait they are
// log |mu_i| of its Floquet multipliers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/analysis_test_util.h"
#include "gaitcont/analysis/lyapunov.h"

namespace gaitcont {
namespace {

using analysis_test::SolveOrDie;
using analysis_test::TableOne;

// The walk from z* stays within the fixed point's residual (1e-12) of it, so every DP(z_k) is
// DP(z*) to ~1e-11. After the transient of 40 steps the QR frame is aligned with the
// dominant directions to (|mu_2| / |mu_1|)^40 = (0.14 / 0.65)^40 ~ 1e-27, so the average of
// log |R_11| over the counted steps is log |mu_1| to round-off (~1e-11). 1e-6 is the bound
// claimed; the measured agreement is printed.
constexpr double kAgreement = 1e-6;

TEST(LyapunovTest, TableOneGaitGivesTheLogOfItsMultipliers) {
  auto map = TableOne();
  const GaitResult g = SolveOrDie(*map);
  const FloquetResult* fl = g.floquet();
  ASSERT_NE(fl, nullptr);
  LyapunovOptions o;
  o.transient = 40;
  o.steps = 200;
  const LyapunovResult l = LyapunovExponents(*map, g.fixed_point.z, o);
  ASSERT_TRUE(l.ok) << l.message;
  ASSERT_EQ(l.exponents.size(), 3u);
  const double expected = std::log(fl->max_abs);
  std::printf("lambda_1 = %.12f, log|mu_max| = %.12f, difference %.2e\n", l.largest(), expected,
              std::abs(l.largest() - expected));
  EXPECT_NEAR(l.largest(), expected, kAgreement);
  EXPECT_NEAR(l.exponents[1], std::log(fl->multipliers[1].abs), kAgreement);
  // The sum of the exponents is the mean of log |det DP|, here log |det DP(z*)|: the third
  // exponent, log 2e-4, is fixed by it even though that multiplier is small.
  const double log_det = std::log(std::abs(fl->jacobian.determinant()));
  EXPECT_NEAR(l.exponents[0] + l.exponents[1] + l.exponents[2], log_det, 1e-9);
  EXPECT_EQ(l.map_evaluations, 240);
}

TEST(LyapunovTest, AWalkFromElsewhereSettlesOnTheSameExponent) {
  auto map = TableOne();
  const GaitResult g = SolveOrDie(*map);
  LyapunovOptions o;
  // From the default start the walk needs ~60 steps to come within 1e-12 of z* (|mu| = 0.65);
  // 120 transient steps put it there.
  o.transient = 120;
  o.steps = 200;
  const LyapunovResult l = LyapunovExponents(*map, map->DefaultStart(), o);
  ASSERT_TRUE(l.ok) << l.message;
  EXPECT_NEAR(l.largest(), std::log(g.max_multiplier_abs()), kAgreement);
  EXPECT_LT((l.z_end - g.fixed_point.z).cwiseAbs().maxCoeff(), 1e-9);
}

// The simplest walker's post-strike state keeps phidot = (1 - cos 2 theta) thetadot, so DP
// has a structural zero multiplier (model/simplest_walker.h): its exponent is -infinity, not
// the average of log round-off (~ -36.7 per step over 100 steps, or a failure once a step's
// R(2,2) comes out exactly 0), and the other two are those of the gait's complex pair
// mu = -0.190 +- 0.558i (|mu| = 0.589). From z* the walk stays on the gait, and after one step
// Q's first two columns span DP's range, the pair's invariant plane, where the area grows by
// |mu|^2 per step whatever the frame: their sum is 2 log |mu| to round-off (measured 2e-11). Each
// alone is not: the frame turns with the pair, and how the area growth splits between the two
// directions is a bounded sum over the walk divided by n (measured 0.64 / n at n = 100, 0.37 / n at
// n = 1000); 1 / n is the bound asserted.
TEST(LyapunovTest, ADirectionMappedToZeroHasTheExponentMinusInfinity) {
  auto map = MakeReturnMap("simplest_walker");
  const GaitResult g = SolveOrDie(*map);
  const FloquetResult* fl = g.floquet();
  ASSERT_NE(fl, nullptr);
  ASSERT_EQ(fl->multipliers.size(), 3u);
  ASSERT_LT(fl->multipliers[2].abs, 1e-12);  // the structural zero, to round-off
  for (int steps : {100, 1000}) {
    LyapunovOptions o;
    o.transient = 40;
    o.steps = steps;
    const LyapunovResult l = LyapunovExponents(*map, g.fixed_point.z, o);
    ASSERT_TRUE(l.ok) << l.message;
    ASSERT_EQ(l.exponents.size(), 3u);
    EXPECT_EQ(l.zero_directions, 1);
    EXPECT_FALSE(l.note.empty());
    EXPECT_TRUE(std::isinf(l.exponents[2]) && l.exponents[2] < 0) << l.exponents[2];
    const double pair = std::log(fl->multipliers[0].abs) + std::log(fl->multipliers[1].abs);
    std::printf("%d steps: %.12f %.12f, sum - 2 log|mu| = %.2e\n", steps, l.exponents[0],
                l.exponents[1], l.exponents[0] + l.exponents[1] - pair);
    // DP to ~1e-11 relative makes each step's area growth exact to as much: the mean of its
    // log to ~1e-11 (measured 2e-11), and 1e-9 leaves a factor 50.
    EXPECT_NEAR(l.exponents[0] + l.exponents[1], pair, 1e-9);
    EXPECT_NEAR(l.exponents[0], std::log(fl->multipliers[0].abs), 1.0 / steps);
    EXPECT_NEAR(l.exponents[1], std::log(fl->multipliers[1].abs), 1.0 / steps);
  }
  // Table I has no zero multiplier (the smallest, 2.1e-4, is far above round-off): none.
  auto table = TableOne();
  const GaitResult t = SolveOrDie(*table);
  LyapunovOptions o;
  o.transient = 10;
  o.steps = 20;
  const LyapunovResult l = LyapunovExponents(*table, t.fixed_point.z, o);
  ASSERT_TRUE(l.ok) << l.message;
  EXPECT_EQ(l.zero_directions, 0);
  EXPECT_TRUE(l.note.empty());
  for (double e : l.exponents) EXPECT_TRUE(std::isfinite(e)) << e;
}

TEST(LyapunovTest, AFailedStepIsReportedNotAveraged) {
  auto map = TableOne();
  SectionVector z(3);
  z << -0.2, 0.3, -0.5;  // too slow: the controller singularity in the first step
  const LyapunovResult l = LyapunovExponents(*map, z, {});
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.message.find("step 1"), std::string::npos) << l.message;
  EXPECT_TRUE(l.exponents.empty());
}

TEST(LyapunovTest, BadOptionsAreRefused) {
  auto map = TableOne();
  LyapunovOptions o;
  o.steps = 0;
  EXPECT_THROW((void)LyapunovExponents(*map, map->DefaultStart(), o), std::invalid_argument);
  o.steps = 10;
  o.transient = -1;
  EXPECT_THROW((void)LyapunovExponents(*map, map->DefaultStart(), o), std::invalid_argument);
  o.transient = 0;
  SectionVector bad(2);
  bad << 0.1, 0.2;
  EXPECT_THROW((void)LyapunovExponents(*map, bad, o), std::invalid_argument);
}

}  // namespace
}  // namespace gaitcont
