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
