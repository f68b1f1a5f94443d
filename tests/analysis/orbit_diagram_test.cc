// Orbit diagrams: period detection, and the compass gait's first period doubling over the
// slope (Goswami, Thuilot and Espiau 1998) where the continuation locates its flip.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analysis/analysis_test_util.h"
#include "gaitcont/analysis/orbit_diagram.h"
#include "gaitcont/continuation/branch.h"

namespace gaitcont {
namespace {

using analysis_test::CompassGait;

constexpr double kDeg = std::numbers::pi / 180;

std::vector<SectionVector> Sequence(const std::vector<double>& values) {
  std::vector<SectionVector> out;
  for (double v : values) {
    SectionVector z(2);
    z << v, -v;
    out.push_back(z);
  }
  return out;
}

TEST(OrbitDiagramTest, DetectPeriod) {
  EXPECT_EQ(DetectPeriod(Sequence({1, 1, 1, 1}), 1e-9), 1);
  EXPECT_EQ(DetectPeriod(Sequence({1, 2, 1, 2, 1, 2}), 1e-9), 2);
  EXPECT_EQ(DetectPeriod(Sequence({1, 2, 3, 4, 1, 2, 3, 4}), 1e-9), 4);
  EXPECT_EQ(DetectPeriod(Sequence({1, 2, 3, 4, 5, 6}), 1e-9), 0);
  // Within the relative tolerance: max(1, |z|) scales it.
  EXPECT_EQ(DetectPeriod(Sequence({100, 100 + 1e-5, 100}), 1e-6), 1);
  EXPECT_EQ(DetectPeriod(Sequence({1, 1 + 1e-5, 1, 1 + 1e-5}), 1e-6), 2);
}

// The compass gait from 4.2 to 4.6 deg in steps of 0.05 deg: the first column of period 2
// must lie within one grid step above the period doubling the continuation locates.
TEST(OrbitDiagramTest, CompassGaitFirstDoublingIsTheContinuationsFlip) {
  auto map = CompassGait(4.2 * kDeg);
  const GaitResult g = analysis_test::CompassGaitAt(*map);
  ASSERT_TRUE(g.converged);
  ContinuationOptions co;
  co.parameter = "gamma";
  co.from = 4.2 * kDeg;
  co.to = 4.6 * kDeg;
  co.start_solver.initial_guess = g.fixed_point.z;
  const BranchSummary b = ContinueBranch(*map, co);
  const auto pds = b.EventsOf(BranchEventType::kPeriodDoubling);
  ASSERT_EQ(pds.size(), 1u) << b.FullReport();
  const double flip = pds[0]->parameter;
  ASSERT_TRUE(pds[0]->located);

  OrbitDiagramOptions o;
  o.parameter = "gamma";
  o.from = 4.2 * kDeg;
  o.to = 4.6 * kDeg;
  o.points = 9;
  const double grid = (o.to - o.from) / (o.points - 1);
  // Near the flip the multiplier is close to -1 and the walk settles slowly: at one grid step
  // (0.05 deg) from it |mu| ~ 0.95, and 1500 steps bring the transient below 1e-30.
  o.transient = 1500;
  o.keep = 16;
  o.start = g.fixed_point.z;
  o.threads = 2;
  const OrbitDiagram d = ComputeOrbitDiagram(*map, o);
  ASSERT_EQ(d.columns.size(), 9u);
  const std::optional<double> first = d.FirstPeriodDoubling();
  ASSERT_TRUE(first.has_value());
  std::printf("continuation flip at %.9f deg, orbit diagram's first period 2 at %.9f deg\n",
              flip / kDeg, *first / kDeg);
  EXPECT_GT(*first, flip);
  EXPECT_LE(*first - flip, grid * (1 + 1e-12));
  for (const OrbitColumn& c : d.columns) {
    ASSERT_TRUE(c.ok) << c.value << ": " << c.message;
    EXPECT_EQ(c.period, c.value < flip ? 1 : 2) << c.value / kDeg;
  }
}

TEST(OrbitDiagramTest, TheThreadCountDoesNotChangeTheDiagram) {
  auto map = CompassGait(4.5 * kDeg);
  OrbitDiagramOptions o;
  o.parameter = "gamma";
  o.from = 4.3 * kDeg;
  o.to = 4.5 * kDeg;
  o.points = 4;
  o.transient = 100;
  o.keep = 4;
  o.start = analysis_test::CompassGaitStart();
  o.threads = 1;
  const OrbitDiagram a = ComputeOrbitDiagram(*map, o);
  o.threads = 2;
  const OrbitDiagram b = ComputeOrbitDiagram(*map, o);
  ASSERT_EQ(a.columns.size(), b.columns.size());
  for (std::size_t i = 0; i < a.columns.size(); ++i) {
    ASSERT_EQ(a.columns[i].states.size(), b.columns[i].states.size());
    for (std::size_t k = 0; k < a.columns[i].states.size(); ++k) {
      EXPECT_EQ(a.columns[i].states[k], b.columns[i].states[k]);
    }
  }
}

TEST(OrbitDiagramTest, BadOptionsAreRefusedNamingTheField) {
  auto map = CompassGait(3 * kDeg);
  OrbitDiagramOptions o;
  o.parameter = "gamma";
  o.from = 0.05;
  o.to = 0.05;
  EXPECT_THROW((void)ComputeOrbitDiagram(*map, o), std::invalid_argument);
  o.to = 0.06;
  o.points = 1;
  try {
    (void)ComputeOrbitDiagram(*map, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("points"), std::string::npos) << e.what();
  }
  o.points = 3;
  o.to = 2.0;  // beyond |gamma| < pi/2
  try {
    (void)ComputeOrbitDiagram(*map, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos) << e.what();
  }
  o.to = 0.06;
  o.parameter = "slope";
  EXPECT_THROW((void)ComputeOrbitDiagram(*map, o), std::invalid_argument);
}

}  // namespace
}  // namespace gaitcont
