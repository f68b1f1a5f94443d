// Design maps find the gaits that exist: every cell on the Fig. 10 psi branches (R = 0.1 ...
// 0.4, computed by continuation) is a gait in the scan, the same one, and cells beyond the
// branches' ends are named for what ends them, not "no gait" of a failed cold start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"
#include "gaitcont/scan/scan.h"
#include "gaitcont/studies/fig10_study.h"

#include "scan/csv_rows.h"

namespace gaitcont {
namespace {

using ::gaitcont::testing::Col;
using ::gaitcont::testing::Rows;

// The speed of a branch (points sorted by parameter, one gait per parameter: the study stops
// at folds) at psi, by linear interpolation between its neighbouring points.
double SpeedOn(const BranchSummary& b, double psi) {
  std::vector<std::pair<double, double>> pts;
  for (const auto& p : b.points) pts.emplace_back(p.parameter, p.figures.speed);
  std::sort(pts.begin(), pts.end());
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (psi <= pts[i].first) {
      const double t = (psi - pts[i - 1].first) / (pts[i].first - pts[i - 1].first);
      return pts[i - 1].second + t * (pts[i].second - pts[i - 1].second);
    }
  }
  return pts.back().second;
}

// The CSV rows (header first) of a scan of the seed walker at Table I over `grid`, its steps
// limited to `max_step_time` (`gaitcont scan`'s default 3 s); none if the scan failed.
std::vector<std::vector<std::string>> SeedScanRows(const std::string& grid, double max_step_time,
                                                   int threads) {
  auto map = MakeReturnMap("torso_biped");
  IntegratorOptions io = map->integrator();
  io.max_time = max_step_time;
  map->set_integrator(io);
  ScanOptions o;
  o.grid = ParseGrid(grid);
  o.threads = threads;
  const ScanResult scan = RunScan(*map, o);
  EXPECT_TRUE(scan.IsSolutionUsable());
  return scan.IsSolutionUsable() ? Rows(scan.csv) : std::vector<std::vector<std::string>>{};
}

TEST(ScanFinder, EveryCellOnTheFig10PsiBranchesIsFound) {
  Fig10Options fo;
  fo.sweeps = {Fig10Options::DefaultSweeps()[2]};  // psi in [-0.4, 0.4]
  ASSERT_EQ(fo.sweeps[0].parameter, "psi");
  const Fig10Study study = RunFig10Study(fo);

  // R is the fastest axis: every line of four radii starts cold at R = 0.1. Steps limited as
  // in the study.
  const auto rows = SeedScanRows("psi=-0.4:0.4:33,R=0.1:0.4:4", fo.max_step_time, 2);
  ASSERT_FALSE(rows.empty());
  const auto& h = rows[0];
  int on_branch = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const double psi = std::stod(row[Col(h, "psi")]), R = std::stod(row[Col(h, "R")]);
    const std::size_t k = static_cast<std::size_t>(std::lround((R - 0.1) / 0.1));
    const BranchSummary& b = study.branch(0, k);
    double lo = 1e9, hi = -1e9;
    for (const auto& p : b.points) {
      lo = std::min(lo, p.parameter);
      hi = std::max(hi, p.parameter);
    }
    SCOPED_TRACE(row[0] + ": psi = " + row[1] + ", R = " + row[2]);
    const std::string status = row[Col(h, "status")];
    if (psi >= lo && psi <= hi) {
      ++on_branch;
      ASSERT_EQ(status, "ok") << "a gait of the Fig. 10 branch is missing";
      // The branch's points are 0.003 apart in psi: linear interpolation errs by
      // (0.003)^2 / 8 |v''| < 1e-5 where the speed curve is smooth; next to an end, where
      // v changes fast, by more: 1e-3 tells the branch's gait from the other gait near a fold
      // (0.1 m/s slower).
      EXPECT_NEAR(std::stod(row[Col(h, "speed")]), SpeedOn(b, psi), 1e-3);
    } else {
      // Off the branch: not a gait of the branch; the status says why none was found.
      if (status != "ok") {
        EXPECT_TRUE(status == "beyond_fold" || status == "singularity" ||
                    status == "no_heel_strike" || status == "fall" || status == "no_gait_found")
            << status;
      }
    }
  }
  // 34 cells of the 132 lie on the four branches (each spans 0.2 to 0.25 in psi at 0.025
  // spacing): a check that the test covers them, not a result.
  EXPECT_GE(on_branch, 30);
}

// A scan row (header h) of the seed walker's (psi, R) map against the gait finder's cold
// solve (homotopy from Table I) at its parameters: z* to the solvers' 1e-12 residual
// magnified by (I - DP)^-1, 1e-10; max |mu| to 1e-8 (the scan's DP rides on the state's
// steps).
void ExpectTheColdGait(const std::vector<std::string>& h, const std::vector<std::string>& row) {
  auto m = MakeReturnMap("torso_biped");
  m->SetParameters({{"psi", std::stod(row[Col(h, "psi")])}, {"R", std::stod(row[Col(h, "R")])}},
                   {});
  GaitFinderOptions cold;
  cold.gait = ScanOptions::DefaultGait();
  const GaitResult g = FindGait(*m, cold);
  ASSERT_TRUE(g.converged);
  for (int i = 0; i < 3; ++i) {
    const char* name[] = {"theta1", "thetadot1", "thetadot2"};
    EXPECT_NEAR(std::stod(row[Col(h, name[i])]), g.fixed_point.z[i], 1e-10) << name[i];
  }
  EXPECT_NEAR(std::stod(row[Col(h, "max_multiplier_abs")]), g.max_multiplier_abs(), 1e-8);
}

// A line whose first cells have no gait that walking finds: at psi = -0.025 the walk and the
// multi-start find the first gait at R = 0.07, and the second pass reaches the cells below it
// by Newton from each solved neighbour in turn (docs/scan.md), down to R = 0. Each of them is
// the gait the finder's cold solve finds at its parameters (ExpectTheColdGait).
TEST(ScanFinder, CellsBeforeALinesFirstGaitAreReachedByNewtonFromTheirNeighbour) {
  const auto rows = SeedScanRows("psi=-0.025:-0.025:1,R=0:0.1:11", 3.0, 1);
  ASSERT_FALSE(rows.empty());
  const auto& h = rows[0];
  ASSERT_EQ(rows.size(), 12u);
  int walked = 0, backfilled = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    SCOPED_TRACE("R = " + row[Col(h, "R")]);
    ASSERT_EQ(row[Col(h, "status")], "ok");
    const std::string by = row[Col(h, "found_by")];
    walked += by == "multistart" || by == "warmup";
    const double R = std::stod(row[Col(h, "R")]);
    if (R < 0.065) {
      EXPECT_EQ(by, "warm_start");
      EXPECT_EQ(row[Col(h, "warm_start")], "1");
      ++backfilled;
    }
    ExpectTheColdGait(h, row);
  }
  EXPECT_EQ(walked, 1);
  EXPECT_EQ(backfilled, 7);
}

// Along a smooth branch each cell from the third on starts from the secant through the two
// cells before it (z* and DP to second order in the spacing): 3 Broyden iterations where the
// second cell, from its neighbour alone, takes 5. The gaits are the gait finder's cold
// solves (ExpectTheColdGait).
TEST(ScanFinder, WarmStartsFromTheSecantOfTheTwoCellsBeforeTakeFewerIterations) {
  const auto rows = SeedScanRows("psi=0:0:1,R=0.1:0.3:11", IntegratorOptions{}.max_time, 1);
  ASSERT_FALSE(rows.empty());
  const auto& h = rows[0];
  ASSERT_EQ(rows.size(), 12u);
  const auto iterations = [&](std::size_t r) { return std::stoi(rows[r][Col(h, "iterations")]); };
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    SCOPED_TRACE("R = " + row[Col(h, "R")]);
    ASSERT_EQ(row[Col(h, "status")], "ok");
    if (r >= 2) {
      EXPECT_EQ(row[Col(h, "warm_start")], "1");
    }
    if (r >= 3) {
      EXPECT_LE(iterations(r), iterations(2) - 2);
    }
    ExpectTheColdGait(h, row);
  }
}

}  // namespace
}  // namespace gaitcont
