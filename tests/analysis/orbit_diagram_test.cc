// Orbit diagrams: period detection, and the compass gait's first period doubling over the
// slope (Goswami, Thuilot and Espiau 1998) where the continuation locates its flip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "analysis/analysis_test_util.h"
#include "gaitcont/analysis/orbit_diagram.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/io/analysis_output.h"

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

OrbitColumn ColumnOfPeriod(double value, int period, bool ok = true) {
  OrbitColumn c;
  c.value = value;
  c.ok = ok;
  c.period = period;
  return c;
}

// Only period 1 followed by period 2 is a period doubling: no period (chaos, a walk not
// settled), a longer period or a fall next to period 1 is not.
TEST(OrbitDiagramTest, FirstPeriodDoublingIsPeriodOneToPeriodTwo) {
  OrbitDiagram d;
  d.columns = {ColumnOfPeriod(0.07, 1), ColumnOfPeriod(0.089, 0)};
  EXPECT_FALSE(d.FirstPeriodDoubling().has_value());
  d.columns = {ColumnOfPeriod(0.07, 1), ColumnOfPeriod(0.08, 4)};
  EXPECT_FALSE(d.FirstPeriodDoubling().has_value());
  d.columns = {ColumnOfPeriod(0.07, 1), ColumnOfPeriod(0.08, 0, false)};
  EXPECT_FALSE(d.FirstPeriodDoubling().has_value());
  // A period 2 after no period is not a doubling seen from period 1 either.
  d.columns = {ColumnOfPeriod(0.07, 1), ColumnOfPeriod(0.075, 0), ColumnOfPeriod(0.08, 2)};
  EXPECT_FALSE(d.FirstPeriodDoubling().has_value());
  d.columns = {ColumnOfPeriod(0.07, 1), ColumnOfPeriod(0.075, 0), ColumnOfPeriod(0.08, 1),
               ColumnOfPeriod(0.085, 2), ColumnOfPeriod(0.09, 4)};
  ASSERT_TRUE(d.FirstPeriodDoubling().has_value());
  EXPECT_EQ(*d.FirstPeriodDoubling(), 0.085);
}

// The compass gait at 4 deg (period 1, from near its gait) and at 0.089 rad (chaos: no
// period in the kept states; docs/analysis.md): a change from period 1 to none, not a period
// doubling.
TEST(OrbitDiagramTest, PeriodOneThenChaosIsNoPeriodDoubling) {
  auto map = CompassGait(0.07);
  OrbitDiagramOptions o;
  o.parameter = "gamma";
  o.from = 0.07;
  o.to = 0.089;
  o.points = 2;
  o.transient = 1500;
  o.keep = 64;
  SectionVector start(3);
  start << -0.2989, 1.1399, 0.2164;  // the 4 deg gait, as docs/analysis.md starts the walks
  o.start = start;
  o.threads = 2;
  const OrbitDiagram d = ComputeOrbitDiagram(*map, o);
  ASSERT_EQ(d.columns.size(), 2u);
  ASSERT_TRUE(d.columns[0].ok) << d.columns[0].message;
  ASSERT_TRUE(d.columns[1].ok) << d.columns[1].message;
  EXPECT_EQ(d.columns[0].period, 1);
  EXPECT_EQ(d.columns[1].period, 0);
  EXPECT_FALSE(d.FirstPeriodDoubling().has_value()) << *d.FirstPeriodDoubling();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A diagram whose every walk failed has no point: the figure is an empty frame over the grid
// saying so (gnuplot would refuse to autoscale an empty plot: "x range is invalid").
TEST(OrbitDiagramTest, TheFigureOfADiagramWithoutPointsSaysSo) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "gaitcont_orbit_figure_empty";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto map = CompassGait(0.07);
  OrbitDiagram d;
  d.parameter = "gamma";
  for (double v : {0.07, 0.075, 0.08}) d.columns.push_back(ColumnOfPeriod(v, 0, false));
  const std::string csv = (dir / "o.csv").string(), out = (dir / "o.svg").string();
  { std::ofstream(csv) << OrbitDiagramCsv(*map, d); }
  const std::vector<std::string> files =
      RenderOrbitDiagram(csv, "gamma", "theta1", 5, out, "all falls", FigureOptions{});
  ASSERT_EQ(files.size(), 2u);
  ASSERT_TRUE(fs::is_regular_file(out));
  EXPECT_NE(Slurp(out).find("no value kept a walk"), std::string::npos);
  // The frame spans the grid, where the walks failed.
  EXPECT_NE(Slurp(files[1]).find("set xrange [0.070000000000000007:0.080000000000000002]"),
            std::string::npos)
      << Slurp(files[1]);
  EXPECT_FALSE(fs::exists(dir / "o.tmp.svg"));
  fs::remove_all(dir);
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
