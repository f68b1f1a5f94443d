// Two-parameter continuation of bifurcations (continuation/bifurcation_curve.h) on the Henon
// map P(x, y; a, b) = (1 - a x^2 + y, b x), whose curves are closed forms: for the fixed point
// x* = (-(1 - b) + sqrt((1 - b)^2 + 4a)) / (2a), y* = b x*,
//   fold             a = -(1 - b)^2 / 4                  (x* = 2 / (1 - b)),
//   period doubling  a = 3 (1 - b)^2 / 4                 (x* = 2 / (3 (1 - b))),
//   Neimark-Sacker   b = -1 (det DP = -b = 1) for -1 < a < 3, the pair's angle theta with
//                    2 cos(theta) = trace DP = -2 a x* = 2 - 2 sqrt(1 + a): the 1:4
//                    resonance at a = 0, 1:3 at a = 5/4, and the pair meeting +1 at a = -1
//                    (1:1) and -1 at a = 3 (1:2).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include "continuation/toy_maps.h"
#include "gaitcont/continuation/bifurcation_curve.h"

namespace gaitcont {
namespace {

using testing::ToyMap;
using testing::ToyParams;
using testing::Vec;

// Points are corrected to ||F||, |g| <= 1e-12; the closed forms then hold to about the
// conditioning of the defining system times that (measured below 1e-11): 1e-10.
constexpr double kOnCurve = 1e-10;

ToyMap Henon(double a, double b) {
  return ToyMap(
      2,
      [](const SectionVector& z, const ToyParams& q) {
        return Vec({1.0 - q.p * z[0] * z[0] + z[1], q.c * z[0]});
      },
      [](const SectionVector& z, const ToyParams& q) {
        SectionMatrix J(2, 2);
        J << -2.0 * q.p * z[0], 1.0, q.c, 0.0;
        return J;
      },
      ToyParams{a, b});
}

CurveOptions Options(CurveKind kind, double from2, double to2) {
  CurveOptions o;
  o.kind = kind;
  o.parameter = "p";   // a
  o.parameter2 = "c";  // b
  o.from2 = from2;
  o.to2 = to2;
  o.residual_tolerance = 1e-12;
  o.max_step = 0.05;
  return o;
}

TEST(BifurcationCurveTest, BialternateSquareHasThePairProductsAsEigenvalues) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) A(i, j) = u(rng);
  const Eigen::VectorXcd mu = A.eigenvalues();
  const Eigen::VectorXcd nu = BialternateSquare(A).eigenvalues();
  ASSERT_EQ(nu.size(), 6);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < i; ++j) {
      const std::complex<double> product = mu[i] * mu[j];
      double nearest = 1e300;
      for (int k = 0; k < 6; ++k) nearest = std::min(nearest, std::abs(nu[k] - product));
      EXPECT_LT(nearest, 1e-12) << "mu_" << i << " mu_" << j;  // round-off of 4x4 eigenvalues
    }
  }
}

TEST(BifurcationCurveTest, FoldCurveOfTheHenonMapIsItsClosedForm) {
  const double b0 = 0.3, a0 = -(1 - b0) * (1 - b0) / 4;
  ToyMap map = Henon(a0 + 1e-3, b0);  // the start a little off the curve: corrected onto it
  CurveStart s{a0 + 1e-3, Vec({2 / (1 - b0) - 0.01, b0 * (2 / (1 - b0) - 0.01)})};
  const CurveSummary c = ContinueBifurcationCurve(map, s, Options(CurveKind::kFold, 0.0, 0.6));
  ASSERT_TRUE(c.IsSolutionUsable()) << c.FullReport();
  EXPECT_EQ(c.termination, CurveTermination::kReachedBounds) << c.FullReport();
  ASSERT_GE(c.points.size(), 10u);
  EXPECT_DOUBLE_EQ(c.points.front().p2, 0.0);
  EXPECT_DOUBLE_EQ(c.points.back().p2, 0.6);
  for (const CurvePoint& p : c.points) {
    const double b = p.p2;
    EXPECT_NEAR(p.p1, -(1 - b) * (1 - b) / 4, kOnCurve) << "b = " << b;
    EXPECT_NEAR(p.z[0], 2 / (1 - b), 1e3 * kOnCurve) << "b = " << b;  // x* ~ 1/sqrt(a - a_f)
    EXPECT_NEAR(p.critical.re, 1.0, 1e-9);
    EXPECT_EQ(p.label, "") << "b = " << b;
  }
}

TEST(BifurcationCurveTest, AStallEndsTheCurveAsNoHeelStrike) {
  // The fold curve of the Henon map where the "walker" stalls for b > 0.4: the curve ends
  // physically, named by the step's outcome.
  const double b0 = 0.3, a0 = -(1 - b0) * (1 - b0) / 4;
  ToyMap map(
      2,
      [](const SectionVector& z, const ToyParams& q) {
        return Vec({1.0 - q.p * z[0] * z[0] + z[1], q.c * z[0]});
      },
      [](const SectionVector& z, const ToyParams& q) {
        SectionMatrix J(2, 2);
        J << -2.0 * q.p * z[0], 1.0, q.c, 0.0;
        return J;
      },
      ToyParams{a0, b0},
      [](const SectionVector&, const ToyParams& q) {
        return q.c > 0.4 ? StepOutcome::kNoHeelStrike : StepOutcome::kHeelStrike;
      });
  CurveStart s{a0, Vec({2 / (1 - b0), b0 * 2 / (1 - b0)})};
  const CurveSummary c = ContinueBifurcationCurve(map, s, Options(CurveKind::kFold, 0.0, 0.6));
  ASSERT_TRUE(c.IsSolutionUsable()) << c.FullReport();
  // The end toward b = 0.6 (whichever direction of the curve that is).
  const CurveEnd& e =
      c.forward.termination == CurveTermination::kPhysicalEnd ? c.forward : c.backward;
  EXPECT_EQ(e.termination, CurveTermination::kPhysicalEnd) << c.FullReport();
  EXPECT_EQ(e.outcome, StepOutcome::kNoHeelStrike) << c.FullReport();
  EXPECT_NE(e.message.find("outside the toy map's viable region"), std::string::npos)
      << c.FullReport();
  for (const CurvePoint& p : c.points) EXPECT_LE(p.p2, 0.4);
}

TEST(BifurcationCurveTest, PeriodDoublingCurveOfTheHenonMapIsItsClosedForm) {
  const double b0 = 0.3, a0 = 0.75 * (1 - b0) * (1 - b0);
  ToyMap map = Henon(a0, b0);
  const double x0 = 2 / (3 * (1 - b0));
  CurveStart s{a0 - 2e-3, Vec({x0 + 0.01, b0 * x0})};
  const CurveSummary c =
      ContinueBifurcationCurve(map, s, Options(CurveKind::kPeriodDoubling, -0.5, 0.6));
  ASSERT_TRUE(c.IsSolutionUsable()) << c.FullReport();
  EXPECT_EQ(c.termination, CurveTermination::kReachedBounds) << c.FullReport();
  for (const CurvePoint& p : c.points) {
    const double b = p.p2;
    EXPECT_NEAR(p.p1, 0.75 * (1 - b) * (1 - b), kOnCurve) << "b = " << b;
    EXPECT_NEAR(p.z[0], 2 / (3 * (1 - b)), kOnCurve) << "b = " << b;
    EXPECT_NEAR(p.critical.re, -1.0, 1e-9);
  }
}

TEST(BifurcationCurveTest, NeimarkSackerCurveEndsAtItsStrongResonances) {
  const double a0 = 1.0, b0 = -1.0;
  ToyMap map = Henon(a0, b0);
  const double x0 = (-2 + std::sqrt(4 + 4 * a0)) / (2 * a0);
  CurveStart s{a0, Vec({x0, b0 * x0})};
  CurveOptions o = Options(CurveKind::kNeimarkSacker, -1.5, -0.5);
  const CurveSummary c = ContinueBifurcationCurve(map, s, o);
  ASSERT_TRUE(c.IsSolutionUsable()) << c.FullReport();
  EXPECT_EQ(c.backward.termination, CurveTermination::kResonance) << c.FullReport();
  EXPECT_EQ(c.forward.termination, CurveTermination::kResonance) << c.FullReport();
  std::vector<std::pair<std::string, double>> labels;
  for (const CurvePoint& p : c.points) {
    EXPECT_NEAR(p.p2, -1.0, kOnCurve) << "a = " << p.p1;
    if (!p.label.empty()) labels.emplace_back(p.label, p.p1);
  }
  // Each label at the nearer end of a bracket of one step (at most max_step in a).
  auto at = [&](const std::string& label) {
    for (const auto& [l, a] : labels) {
      if (l == label) return a;
    }
    ADD_FAILURE() << "no " << label << " in\n" << c.FullReport();
    return std::nan("");
  };
  EXPECT_NEAR(at("one_one_resonance"), -1.0, o.max_step);
  EXPECT_NEAR(at("one_four_resonance"), 0.0, o.max_step);
  EXPECT_NEAR(at("one_three_resonance"), 1.25, o.max_step);
  EXPECT_NEAR(at("one_two_resonance"), 3.0, o.max_step);
}

TEST(BifurcationCurveTest, BadOptionsAreNamed) {
  ToyMap map = Henon(0.5, 0.3);
  CurveStart s{0.5, Vec({0.5, 0.15})};
  CurveOptions o = Options(CurveKind::kFold, 0.6, 0.0);
  EXPECT_THROW((void)ContinueBifurcationCurve(map, s, o), std::invalid_argument);
  o = Options(CurveKind::kFold, 0.0, 0.2);  // b = 0.3 outside [0, 0.2]
  EXPECT_THROW((void)ContinueBifurcationCurve(map, s, o), std::invalid_argument);
  o = Options(CurveKind::kFold, 0.0, 0.6);
  o.parameter2 = "nope";
  EXPECT_THROW((void)ContinueBifurcationCurve(map, s, o), std::invalid_argument);
  EXPECT_THROW((void)CurveKindFromString("flip"), std::invalid_argument);
}

TEST(BifurcationCurveTest, AStartFarFromAnyCurveIsReportedNotAPoint) {
  ToyMap map = Henon(0.2, 0.3);  // a = 0.2: no fold near (the fold is at a = -0.1225)
  CurveStart s{0.2, Vec({0.7, 0.21})};
  CurveOptions o = Options(CurveKind::kFold, 0.0, 0.6);
  o.max_corrector_iterations = 4;
  const CurveSummary c = ContinueBifurcationCurve(map, s, o);
  EXPECT_FALSE(c.IsSolutionUsable());
  EXPECT_TRUE(c.points.empty());
  EXPECT_NE(c.message.find("does not converge onto the fold curve"), std::string::npos)
      << c.message;
}

}  // namespace
}  // namespace gaitcont
