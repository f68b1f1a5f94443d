// Grazing ends (continuation/grazing.h): EstimateGrazing, the parameter where a branch's
// strike rate extrapolates to 0, on sequences whose answer is known; and the continuation's
// branches that end by grazing, on a toy map (toy_maps.h).
#include "gaitcont/continuation/grazing.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "continuation/toy_maps.h"
#include "gaitcont/continuation/branch.h"

namespace gaitcont {
namespace {

using ::testing::HasSubstr;
using testing::Vec;

// The accuracy of ends located by bisection (in the parameter), as in branch_toy_test.
constexpr double kLocationTolerance = 1e-8;

ContinuationOptions Options(double from, double to) {
  ContinuationOptions o;
  o.parameter = "p";
  o.from = from;
  o.to = to;
  o.start_solver.initial_guess = Vec({0.0});
  return o;
}

struct Branch {
  std::vector<double> p, rate;
  std::vector<SectionVector> z;
};

// Gaits at strike rates r_k = r_last * (count - k) for k = 0 .. count-1 (decreasing along the
// branch), with p = p_of(r) and z = (p, 2 r).
Branch Sample(const std::function<double(double)>& p_of, double r_last, int count) {
  Branch b;
  for (int k = 0; k < count; ++k) {
    const double r = r_last * (count - k);
    b.p.push_back(p_of(r));
    b.rate.push_back(r);
    SectionVector z(2);
    z << p_of(r), 2.0 * r;
    b.z.push_back(z);
  }
  return b;
}

TEST(GrazingTest, ACubicInTheRateIsExtrapolatedExactly) {
  // p(r) = 1 - 0.3 r + 0.2 r^2 - 0.1 r^3: the cubic through four gaits is p itself, so the
  // estimate is 1 to round-off (a few ulps of the nodes' values).
  const auto p_of = [](double r) { return 1.0 - 0.3 * r + 0.2 * r * r - 0.1 * r * r * r; };
  const Branch b = Sample(p_of, 0.01, 40);
  const auto g = EstimateGrazing(b.p, b.rate);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->parameter, 1.0, 1e-14);
  EXPECT_EQ(g->node[0], 39);  // the last gait first, then those at rates 0.02, 0.03, 0.04
  EXPECT_EQ(g->node[3], 36);
  EXPECT_NEAR(g->last_fraction, 1.0 / 40, 1e-15);
  const SectionVector z = g->Extrapolate([&](int i) { return b.z[i]; });
  ASSERT_EQ(z.size(), 2);
  EXPECT_NEAR(z[0], 1.0, 1e-14);
  EXPECT_NEAR(z[1], 0.0, 1e-14);
  // The quadratic through three gaits misses the cubic term: -0.1 r1 r2 r3 at r = 0 (nodes
  // at 0.01, 0.02, 0.03), which is the reported error.
  EXPECT_NEAR(g->error, 0.1 * 0.01 * 0.02 * 0.03, 1e-15);
}

TEST(GrazingTest, TheErrorBoundsASmoothCurve) {
  // p(r) = 1 - sin(r) / (1 + r): not a polynomial; the estimate's error is the size of the
  // next term, below the difference of the cubic and the quadratic.
  const auto p_of = [](double r) { return 1.0 - std::sin(r) / (1.0 + r); };
  for (double r_last : {0.01, 0.003}) {
    const Branch b = Sample(p_of, r_last, 60);
    const auto g = EstimateGrazing(b.p, b.rate);
    ASSERT_TRUE(g.has_value()) << r_last;
    EXPECT_LE(std::abs(g->parameter - 1.0), g->error) << r_last;
    EXPECT_LT(g->error, 1e-5) << r_last;
  }
}

TEST(GrazingTest, NodesAreChosenByRateNotByPosition) {
  // The last gaits bunched up (as a bisection leaves them) do not enter as separate nodes:
  // the estimate is that of the evenly spaced branch.
  const auto p_of = [](double r) { return 1.0 - 0.3 * r + 0.2 * r * r - 0.1 * r * r * r; };
  Branch b = Sample(p_of, 0.01, 40);
  for (int k = 1; k <= 5; ++k) {
    const double r = 0.01 * (1.0 - 1e-9 * k);
    b.p.push_back(p_of(r));
    b.rate.push_back(r);
    SectionVector z(2);
    z << p_of(r), 2.0 * r;
    b.z.push_back(z);
  }
  const auto g = EstimateGrazing(b.p, b.rate);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->parameter, 1.0, 1e-13);
}

TEST(GrazingTest, NoEstimateWithoutAGrazingAhead) {
  const auto p_of = [](double r) { return 1.0 - 0.3 * r; };
  // The strike still fast: the last rate is 1/10 of the fastest, not below 1/20.
  {
    const Branch b = Sample(p_of, 0.1, 10);
    EXPECT_FALSE(EstimateGrazing(b.p, b.rate).has_value());
  }
  // Too few gaits for four nodes.
  {
    const Branch b = Sample(p_of, 0.01, 3);
    EXPECT_FALSE(EstimateGrazing(b.p, b.rate).has_value());
  }
  // The rate rising again towards the end: no approach to 0.
  {
    Branch b = Sample(p_of, 0.01, 40);
    b.rate.back() = 0.05;
    EXPECT_FALSE(EstimateGrazing(b.p, b.rate).has_value());
  }
  // The branch turning back in p among the nodes (a fold between them).
  {
    Branch b = Sample([](double r) { return 1.0 - 0.3 * (r - 0.025) * (r - 0.025); }, 0.01, 40);
    EXPECT_FALSE(EstimateGrazing(b.p, b.rate).has_value());
  }
  // A sign change of the rate (the strike crossing the other way) and non-finite input.
  {
    Branch b = Sample(p_of, 0.01, 40);
    b.rate[b.rate.size() - 3] *= -1.0;
    EXPECT_FALSE(EstimateGrazing(b.p, b.rate).has_value());
    Branch c = Sample(p_of, 0.01, 40);
    c.p[5] = std::nan("");
    EXPECT_FALSE(EstimateGrazing(c.p, c.rate).has_value());
  }
  // Sizes that disagree.
  {
    Branch b = Sample(p_of, 0.01, 40);
    b.rate.pop_back();
    EXPECT_FALSE(EstimateGrazing(b.p, b.rate).has_value());
  }
}

// GrazingMap (toy_maps.h): the strike rate on the branch z* = p is (1 - p)(1 + p/2), 0 at
// p = 1; where a step's rate is below 0.02 it fails, on this branch from p = p_fail on.
double GrazingMapFailureStart() {
  // (1 - p)(1 + p/2) = 0.02 with u = 1 - p: u^2 / 2 - 3u/2 + 0.02 = 0.
  return 1.0 - (1.5 - std::sqrt(2.25 - 0.04));
}

TEST(GrazingEndTest, ABranchWhoseStrikeTurnsTangentialEndsAtTheGrazing) {
  // The failing steps run past the period (t = 2 > 1): the swing foot missed the ground. The
  // end is where the strike rate extrapolates to 0, not the failure met at p = 0.9866.
  const auto map = testing::GrazingMap(2.0);
  const BranchSummary b = ContinueBranch(map, Options(0.0, 2.0));
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  EXPECT_EQ(b.termination, BranchTermination::kPhysicalEnd) << b.FullReport();
  ASSERT_FALSE(b.events.empty());
  const BranchEvent& end = b.events.back();
  EXPECT_EQ(end.type, BranchEventType::kPhysicalEnd);
  EXPECT_EQ(EventName(end), "grazing") << b.FullReport();
  EXPECT_EQ(end.outcome, StepOutcome::kGrazing);
  // The reported error bounds the estimate's; the cubic in the rate is good to ~1e-6 here.
  EXPECT_LE(std::abs(end.parameter - 1.0), end.bracket) << b.FullReport();
  EXPECT_LT(end.bracket, 1e-4);
  EXPECT_NEAR(end.z[0], end.parameter, 1e-9);  // z* = p, extrapolated alike
  // The grazing lies beyond the last gait computed; the figures are extrapolated with z (the
  // toy's speed is 1 + z: both are the same combination of the gaits').
  EXPECT_LT(b.points.back().parameter, end.parameter);
  EXPECT_NEAR(end.figures.speed, 1.0 + end.z[0], 1e-12);
  EXPECT_THAT(end.message, HasSubstr("beyond it the swing foot misses the ground: fall"));
  EXPECT_THAT(b.message, HasSubstr("the branch ends by grazing at p = "));
}

// GrazingMap(failure_time) continued on [0, to]: the branch, whose end must be a fall where
// its steps start to fail (p = 0.9866), located by bisection.
BranchSummary ExpectAFallWhereTheStepsStartToFail(double failure_time, double to) {
  BranchSummary b = ContinueBranch(testing::GrazingMap(failure_time), Options(0.0, to));
  EXPECT_FALSE(b.events.empty());
  if (b.events.empty()) return b;
  const BranchEvent& end = b.events.back();
  EXPECT_EQ(EventName(end), "fall") << b.FullReport();
  EXPECT_NEAR(end.parameter, GrazingMapFailureStart(), kLocationTolerance);
  EXPECT_LE(end.bracket, 1e-10);
  return b;
}

TEST(GrazingEndTest, AGrazingBeyondTheIntervalIsNotReported) {
  // The interval ends at p = 0.99, before the grazing at 1: the end is the failing steps'.
  const BranchSummary b = ExpectAFallWhereTheStepsStartToFail(2.0, 0.99);
  for (const BranchEvent& e : b.events) EXPECT_LE(e.parameter, 0.99);
}

TEST(GrazingEndTest, AFailureBeforeTheStrikeIsNoGrazing) {
  // The failing steps fail at t = 0.5, before the strike (period 1): the end is the failure's,
  // though the strike rate is small there.
  const BranchSummary b = ExpectAFallWhereTheStepsStartToFail(0.5, 2.0);
  EXPECT_EQ(b.termination, BranchTermination::kPhysicalEnd) << b.FullReport();
}

}  // namespace
}  // namespace gaitcont
