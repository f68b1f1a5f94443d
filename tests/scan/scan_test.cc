// The scan library: grid parsing and order, determinism over threads, a grid point against an
// independent gait solve, checkpoint and resume, basins, and the heat maps.
#include "gaitcont/scan/scan.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gaitcont/continuation/gait_finder.h"

#include "cli/cli_test_util.h"
#include "gaitcont/common/output_file.h"
#include "gaitcont/io/scan_figures.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"

#include "scan/csv_rows.h"

namespace gaitcont {
namespace {

using testing::PngSize;
using testing::ReadFile;
using testing::TempDir;

// A warm-started and a cold-started Newton solve stop at residual <= 1e-12 (the default
// residual_tolerance) on either side of the same fixed point; with |mu| well inside 1 their z*
// differ by a few times that. Speeds follow z* smoothly.
constexpr double kSameGait = 1e-10;

// A small map around Table I (psi = 0, R = 0.3): 3 lines of 4 points.
Grid SmallGrid() { return ParseGrid("psi=-0.04:0.04:3,R=0.25:0.4:4"); }

using ::gaitcont::testing::Col;
using ::gaitcont::testing::Rows;

std::unique_ptr<ReturnMap> SeedMap() {
  auto map = MakeReturnMap("torso_biped");
  IntegratorOptions io = map->integrator();
  io.max_time = 3.0;  // as `gaitcont scan`'s default --max-step-time
  map->set_integrator(io);
  return map;
}

TEST(ScanGridTest, ParsesAxesAndNumbersPointsWithTheLastAxisFastest) {
  const Grid g = ParseGrid("psi=-0.2:0.1:61,R=0:0.5:51");
  ASSERT_EQ(g.axes.size(), 2u);
  EXPECT_EQ(g.size(), 61 * 51);
  EXPECT_EQ(g.lines(), 61);
  EXPECT_EQ(g.line_length(), 51);
  EXPECT_EQ(g.Point(0), (std::vector<double>{-0.2, 0.0}));
  EXPECT_EQ(g.Point(1), (std::vector<double>{-0.2, 0.01}));
  // Inner values are the decimals a person writes, not the arithmetic's last bits.
  EXPECT_EQ(g.Point(51)[0], -0.195);
  EXPECT_EQ(g.Point(39 * 51)[0], -0.005);  // lo + 39 (hi - lo) / 60 = -0.0050000000000000044
  EXPECT_EQ(g.Point(40 * 51)[0], 0.0);
  EXPECT_FALSE(std::signbit(g.Point(40 * 51)[0]));
  EXPECT_EQ(g.Point(3)[1], 0.03);
  EXPECT_EQ(g.Point(g.size() - 1), (std::vector<double>{0.1, 0.5}));  // the ends exactly
  EXPECT_EQ(g.Spec(), "psi=-0.2:0.1:61,R=0:0.5:51");
  const Grid one = ParseGrid("m_T=5:5:1");
  EXPECT_EQ(one.size(), 1);
  EXPECT_EQ(one.Point(0), std::vector<double>{5.0});
}

TEST(ScanGridTest, BadSpecsNameTheFieldAndWhatIsAllowed) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty"},
      {"psi", "is not an axis"},
      {"=0:1:2", "no axis name"},
      {"psi=0:1", "is not LO:HI:N"},
      {"psi=0:1:0", "N: '0' is not allowed: an integer 1..100000"},
      {"psi=0:1:2.5", "an integer"},
      {"psi=1:0:3", "LO < HI"},
      {"psi=0:0:3", "LO < HI"},
      {"psi=nan:1:3", "LO: 'nan' is not a finite number"},
      {"psi=0:inf:3", "HI: 'inf' is not a finite number"},
      {"psi=0:1:3,psi=0:1:3", "given twice"},
      {"a=0:1:2,b=0:1:2,c=0:1:2,d=0:1:2,e=0:1:2,f=0:1:2,g=0:1:2", "too many"},
  };
  for (const auto& [spec, message] : cases) {
    try {
      (void)ParseGrid(spec);
      ADD_FAILURE() << "accepted " << spec;
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("--grid", 0), 0u) << what;
      EXPECT_NE(what.find(message), std::string::npos) << spec << ": " << what;
    }
  }
}

TEST(ScanSetupTest, RejectsAxesTheModelDoesNotHave) {
  auto map = SeedMap();
  ScanOptions o;
  o.grid = ParseGrid("nope=0:1:2");
  EXPECT_THROW(ScanSetup(*map, o), std::invalid_argument);
  o.grid = ParseGrid("R=-1:0.3:3");  // R >= 0
  try {
    ScanSetup s(*map, o);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--grid: axis R"), std::string::npos) << e.what();
  }
  o.kind = ScanKind::kBasin;
  o.grid = ParseGrid("psi=0:1:2");  // a parameter, not a section coordinate
  EXPECT_THROW(ScanSetup(*map, o), std::invalid_argument);
  EXPECT_THROW(ScanKindFromString("basins"), std::invalid_argument);
}

TEST(ScanTest, GaitMapIsTheSameBytesOnOneAndTwoThreadsAndMatchesIndependentSolves) {
  auto map = SeedMap();
  ScanOptions o;
  o.grid = SmallGrid();
  o.threads = 1;
  const ScanResult one = RunScan(*map, o);
  ASSERT_TRUE(one.IsSolutionUsable());
  o.threads = 2;
  const ScanResult two = RunScan(*map, o);
  ASSERT_TRUE(two.IsSolutionUsable());
  EXPECT_EQ(one.csv, two.csv);

  const auto rows = Rows(one.csv);
  ASSERT_EQ(rows.size(), 1u + 12u);
  const auto& h = rows[0];
  EXPECT_EQ(h[0], "index");
  EXPECT_EQ(h[1], "psi");
  EXPECT_EQ(h[2], "R");
  int ok = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    EXPECT_EQ(row.size(), h.size());
    EXPECT_EQ(row[0], std::to_string(r - 1));
    EXPECT_EQ(one.csv.find("nan"), std::string::npos);
    if (row[Col(h, "status")] != "ok") continue;
    ++ok;
    // Each converged point against the gait finder's cold solve at the same parameters.
    auto m = map->Clone();
    m->SetParameters({{"psi", std::stod(row[1])}, {"R", std::stod(row[2])}}, {});
    GaitFinderOptions cold;
    cold.gait = ScanOptions::DefaultGait();
    const GaitResult g = FindGait(*m, cold);
    ASSERT_TRUE(g.converged) << "point " << row[0];
    const bool warm = row[Col(h, "warm_start")] == "1";
    const double speed = std::stod(row[Col(h, "speed")]);
    const double mu = std::stod(row[Col(h, "max_multiplier_abs")]);
    const std::string by = row[Col(h, "found_by")];
    if (!warm && (by == "warmup" || by == "multistart")) {
      // Found by walking in the scan's first pass: the finder's walk alone, on the scan's
      // integrator (the sensitivities out of the error norm) and with the solver's last step
      // as the record, is the same computation, hence the same digits (shortest round-trip
      // printing).
      GaitFinderOptions walk = cold;
      walk.homotopy = false;
      walk.gait.record_extras = false;
      auto ms = m->Clone();
      IntegratorOptions io = ms->integrator();
      io.sensitivity_error_control = false;
      ms->set_integrator(io);
      const GaitResult w = FindGait(*ms, walk);
      ASSERT_TRUE(w.converged) << "point " << row[0];
      EXPECT_EQ(speed, w.figures.speed) << "point " << row[0];
      EXPECT_EQ(mu, w.max_multiplier_abs()) << "point " << row[0];
    }
    EXPECT_NEAR(speed, g.figures.speed, kSameGait) << "point " << row[0];
    EXPECT_NEAR(mu, g.max_multiplier_abs(), 1e-8) << "point " << row[0];
    EXPECT_NEAR(std::stod(row[Col(h, "theta1")]), g.fixed_point.z[0], kSameGait);
    EXPECT_NEAR(std::stod(row[Col(h, "thetadot1")]), g.fixed_point.z[1], kSameGait);
    EXPECT_NEAR(std::stod(row[Col(h, "thetadot2")]), g.fixed_point.z[2], kSameGait);
    EXPECT_EQ(row[Col(h, "stable")], g.stable() ? "1" : "0");
  }
  EXPECT_GE(ok, 9) << one.csv;  // the map's centre walks
  // The warm start is used along the lines: a line's later points start from its neighbour.
  int warm = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) warm += rows[r][Col(h, "warm_start")] == "1";
  EXPECT_GT(warm, 0) << one.csv;
}

TEST(ScanTest, FailedPointsAreNamedRowsWithEmptyNumbers) {
  auto map = SeedMap();
  ScanOptions o;
  // Table I: a + b = 1 m; the model requires R < a + b. Each axis end alone is allowed,
  // the corner (b = 0.3, R = 0.85) is not: a row named invalid_parameters, not an error.
  o.threads = 1;
  o.grid = ParseGrid("b=0.3:0.5:2,R=0.3:0.85:2");
  const ScanResult bad = RunScan(*map, o);
  ASSERT_TRUE(bad.IsSolutionUsable());
  const auto brows = Rows(bad.csv);
  const int st = Col(brows[0], "status");
  EXPECT_EQ(brows[2][st], "invalid_parameters") << bad.csv;
  EXPECT_EQ(brows[2][Col(brows[0], "speed")], "");
  for (const auto& row : brows) EXPECT_EQ(row.size(), brows[0].size());
  EXPECT_EQ(bad.csv.find("nan"), std::string::npos);
}

TEST(ScanTest, ResumedRunEqualsAnUninterruptedOneAndDoesNotRecompute) {
  auto map = SeedMap();
  const std::string dir = TempDir("scan_resume_lib");
  ScanOptions o;
  o.grid = SmallGrid();
  o.threads = 1;
  const ScanResult whole = RunScan(*map, o);
  ASSERT_TRUE(whole.IsSolutionUsable());

  o.checkpoint = dir + "/map.csv.partial";
  o.stop_after_lines = 1;
  const ScanResult first = RunScan(*map, o);
  EXPECT_FALSE(first.complete);
  EXPECT_TRUE(first.interrupted);
  EXPECT_TRUE(first.csv.empty());
  EXPECT_EQ(first.lines_computed, 1);
  // A killed writer leaves at most a truncated last record: simulate one.
  {
    std::ofstream out(o.checkpoint, std::ios::app | std::ios::binary);
    out << "line 2 500 0123456789abcdef\n4,0.04,0.25,ok,0.";
  }
  o.stop_after_lines = 0;
  std::vector<std::string> log;
  const ScanResult second = RunScan(*map, o, [&](const std::string& s) { log.push_back(s); });
  ASSERT_TRUE(second.IsSolutionUsable());
  EXPECT_EQ(second.lines_resumed, 1);
  EXPECT_EQ(second.lines_computed, 2);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("resumed 1 of 3 lines"), std::string::npos) << log[0];
  EXPECT_EQ(second.csv, whole.csv);
  // The checkpoint now holds every line: a third run computes nothing.
  const ScanResult third = RunScan(*map, o);
  EXPECT_EQ(third.lines_resumed, 3);
  EXPECT_EQ(third.lines_computed, 0);
  EXPECT_EQ(third.csv, whole.csv);

  // Other arguments: refused, naming the file; --fresh starts anew.
  ScanOptions other = o;
  other.grid = ParseGrid("psi=-0.04:0.04:3,R=0.25:0.4:5");
  try {
    (void)RunScan(*map, other);
    ADD_FAILURE() << "a checkpoint of other arguments was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("other arguments"), std::string::npos) << e.what();
  }
  // The same grid with failures integrated to their zero (not anticipated) is another run too:
  // its failing cells may read otherwise.
  {
    auto plain = SeedMap();
    IntegratorOptions io = plain->integrator();
    io.anticipate_failures = false;
    plain->set_integrator(io);
    try {
      (void)RunScan(*plain, o);
      ADD_FAILURE() << "a checkpoint made with anticipated failures was resumed without them";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("other arguments"), std::string::npos) << e.what();
    }
  }
  other.fresh = true;
  other.stop_after_lines = 1;
  const ScanResult fresh = RunScan(*map, other);
  EXPECT_EQ(fresh.lines_resumed, 0);
  EXPECT_EQ(fresh.lines_computed, 1);
}

TEST(ScanTest, ACheckpointOfAScanWithTheSensitivitiesInTheErrorNormIsNotResumed) {
  // Scans control the step by the state's error alone; a checkpoint written by a version that
  // kept the sensitivities in the norm has DP (and the multipliers) in other last digits, and
  // resuming it would mix two computations in one file.
  auto map = SeedMap();
  const std::string dir = TempDir("scan_resume_sensitivity");
  ScanOptions o;
  o.grid = SmallGrid();
  o.threads = 1;
  o.checkpoint = dir + "/map.csv.partial";
  o.stop_after_lines = 1;
  (void)RunScan(*map, o);
  const std::string signature = ScanSetup(*map, o).Signature();
  const std::string named = " sensitivity_error_control=0";
  const std::size_t at = signature.find(named);
  ASSERT_NE(at, std::string::npos) << signature;
  // The header as a version without the setting in its signature wrote it.
  std::string older = signature;
  older.erase(at, named.size());
  std::string content = ReadFile(o.checkpoint);
  const std::string hash = fmt::format("{:016x}", ScanSetup(*map, o).SignatureHash());
  const std::size_t h = content.find(hash);
  ASSERT_NE(h, std::string::npos);
  content.replace(h, hash.size(), fmt::format("{:016x}", Fnv1a64(older)));
  {
    std::ofstream out(o.checkpoint, std::ios::trunc | std::ios::binary);
    out << content;
  }
  o.stop_after_lines = 0;
  try {
    (void)RunScan(*map, o);
    ADD_FAILURE() << "a checkpoint signed without the error control was resumed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("other arguments"), std::string::npos) << e.what();
  }
}

TEST(ScanTest, BasinCountsStepsToTheGaitAndIsThreadIndependent) {
  auto map = SeedMap();
  GaitFinderOptions cold;
  cold.gait = ScanOptions::DefaultGait();
  const GaitResult g = FindGait(*map, cold);
  ASSERT_TRUE(g.stable());
  const double t1 = g.fixed_point.z[0], d1 = g.fixed_point.z[1];
  ScanOptions o;
  o.kind = ScanKind::kBasin;
  // 3 x 3 around z*, its centre z* itself (0 steps); far states fall or stall.
  o.grid = ParseGrid(
      fmt::format("theta1={}:{}:3,thetadot1={}:{}:3", t1 - 0.02, t1 + 0.02, d1 - 1.5, d1 + 1.5));
  o.max_steps = 60;
  o.tolerance = 1e-6;
  o.threads = 1;
  const ScanResult one = RunScan(*map, o);
  ASSERT_TRUE(one.IsSolutionUsable()) << one.failure;
  o.threads = 2;
  const ScanResult two = RunScan(*map, o);
  EXPECT_EQ(one.csv, two.csv);
  const auto rows = Rows(one.csv);
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"index", "theta1", "thetadot1", "status", "steps",
                                               "distance"}));
  // The centre (point 4): within rounding of z* (the grid value t1 - 0.02 + 0.02 is not t1
  // exactly), so it arrives at once.
  EXPECT_EQ(rows[5][3], "ok");
  EXPECT_LE(std::stoi(rows[5][4]), 1);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r][3] == "ok") {
      EXPECT_LT(std::stod(rows[r][5]), o.tolerance);
    } else {
      EXPECT_EQ(rows[r][4], "");  // no step count for a failure
    }
  }
}

// Well-formed enough: every element closed in order (a minimal XML tag-balance parser).
bool SvgIsWellFormed(const std::string& s, std::string* why) {
  std::vector<std::string> stack;
  std::size_t p = 0;
  bool root = false;
  while ((p = s.find('<', p)) != std::string::npos) {
    if (s.compare(p, 4, "<!--") == 0) {
      p = s.find("-->", p);
      if (p == std::string::npos) return *why = "open comment", false;
      continue;
    }
    if (s.compare(p, 9, "<![CDATA[") == 0) {
      p = s.find("]]>", p);
      if (p == std::string::npos) return *why = "open CDATA", false;
      continue;
    }
    const std::size_t q = s.find('>', p);
    if (q == std::string::npos) return *why = "open tag", false;
    const std::string tag = s.substr(p + 1, q - p - 1);
    p = q + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1, tag.find_first_of(" \t\n") - 1);
      if (stack.empty() || stack.back() != name) return *why = "unbalanced </" + name + ">", false;
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (stack.empty()) {
      if (root) return *why = "two root elements", false;
      root = true;
      if (name != "svg") return *why = "root is " + name, false;
    }
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return *why = "unclosed <" + stack.back() + ">", false;
  return root;
}

TEST(ScanFiguresTest, HeatMapsAreValidImagesOfTheStatedSize) {
  auto map = SeedMap();
  const std::string dir = TempDir("scan_figures_lib");
  ScanOptions o;
  // Wide enough in psi that the gait changes stability or ends inside the map.
  o.grid = ParseGrid("psi=-0.3:0.3:4,R=0.1:0.4:4");
  o.threads = 2;
  const ScanResult r = RunScan(*map, o);
  ASSERT_TRUE(r.IsSolutionUsable());
  const std::string csv = dir + "/map.csv";
  WriteFileAtomically(csv, r.csv);
  ScanFigureOptions fo;
  fo.out_dir = dir + "/fig";
  fo.width = 640;
  fo.height = 480;
  const std::vector<std::string> files = RenderScanFigures(csv, fo);
  ASSERT_EQ(files.size(), 6u);  // speed, max |multiplier|, stable region; svg and png each
  for (const auto& f : files) {
    ASSERT_TRUE(std::filesystem::exists(f)) << f;
    if (f.ends_with(".png")) {
      EXPECT_EQ(PngSize(f), std::make_pair(640u, 480u)) << f;
    } else {
      const std::string svg = ReadFile(f);
      std::string why;
      EXPECT_TRUE(SvgIsWellFormed(svg, &why)) << f << ": " << why;
      EXPECT_NE(svg.find("width=\"640\""), std::string::npos) << f;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(fo.out_dir + "/map_speed.png"));
  EXPECT_TRUE(std::filesystem::exists(fo.out_dir + "/map_max_multiplier.svg"));
  EXPECT_TRUE(std::filesystem::exists(fo.out_dir + "/map_stable_region.png"));
  // Axis labels with the symbols and units of Table I's parameters (the grid's first axis
  // drawn up, the second across).
  const std::string gp = ReadFile(fo.out_dir + "/map_speed.gp");
  EXPECT_NE(gp.find("set xlabel 'R [m]'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set ylabel '{/Symbol y} [rad]'"), std::string::npos) << gp;
  // The speed on viridis, |mu| white at 1.
  EXPECT_NE(gp.find("'#440154'"), std::string::npos) << gp;
  EXPECT_NE(ReadFile(fo.out_dir + "/map_max_multiplier.gp").find("1 '#f7f7f7'"), std::string::npos);

  // Not a two-axis scan: refused.
  o.grid = ParseGrid("R=0.2:0.3:3");
  const ScanResult line = RunScan(*map, o);
  WriteFileAtomically(dir + "/line.csv", line.csv);
  EXPECT_THROW(RenderScanFigures(dir + "/line.csv", fo), std::invalid_argument);
}

}  // namespace
}  // namespace gaitcont
