// The stability study: its two independent computations of the stable region's boundary agree
// (where a scan line's gaits stop being stable, a bifurcation curve crosses that line, between
// the two grid values around the change), and bad planes are refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "gaitcont/models.h"
#include "gaitcont/studies/stability_study.h"

namespace gaitcont {
namespace {

// Coarser grids than the default (13 x 10 each), the same intervals: the agreement checked
// below holds at any resolution, and the run stays about a second.
StabilityStudyOptions SmallStudy() {
  StabilityStudyOptions o;
  for (auto& p : o.planes) {
    p.points = 13;
    p.points2 = 10;
  }
  return o;
}

class StabilityStudyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto map = MakeReturnMap("torso_biped");
    study_ = new StabilityStudy(RunStabilityStudy(*map, SmallStudy()));
  }
  static void TearDownTestSuite() { delete study_; }
  static const StabilityStudy& study() { return *study_; }

 private:
  static inline StabilityStudy* study_ = nullptr;
};

struct ScanRow {
  double p2 = 0.0;
  std::vector<double> p1;
  std::vector<bool> stable;  // status ok and stable
};

// The scan's rows (p2 slow, p1 fast), from the CSV's index, p2, p1, status, ..., stable.
std::vector<ScanRow> Rows(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string f;
    while (std::getline(h, f, ',')) header.push_back(f);
  }
  const auto stable_col = std::find(header.begin(), header.end(), "stable") - header.begin();
  std::vector<ScanRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream l(line);
    std::string x;
    while (std::getline(l, x, ',')) f.push_back(x);
    f.resize(header.size());
    const double p2 = std::stod(f[1]);
    if (rows.empty() || rows.back().p2 != p2) rows.push_back({p2, {}, {}});
    rows.back().p1.push_back(std::stod(f[2]));
    rows.back().stable.push_back(f[3] == "ok" && f[stable_col] == "1");
  }
  return rows;
}

// The curve's p1 at p2 (linear between its points); NaN where the curve does not reach p2.
double CurveAt(const CurveSummary& c, double p2) {
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    const CurvePoint& a = c.points[i - 1];
    const CurvePoint& b = c.points[i];
    if ((a.p2 - p2) * (b.p2 - p2) <= 0 && a.p2 != b.p2) {
      return a.p1 + (b.p1 - a.p1) * (p2 - a.p2) / (b.p2 - a.p2);
    }
  }
  return std::nan("");
}

TEST_F(StabilityStudyTest, EachPlaneHasItsBoundingCurveAcrossTheWholeRangeOfR) {
  ASSERT_TRUE(study().IsSolutionUsable());
  ASSERT_EQ(study().planes.size(), 2u);
  const StabilityPlaneResult& psi = study().planes[0];
  const StabilityPlaneResult& lt = study().planes[1];
  ASSERT_EQ(psi.curves.size(), 1u) << psi.branch.FullReport();
  ASSERT_EQ(lt.curves.size(), 1u) << lt.branch.FullReport();
  EXPECT_EQ(psi.curves[0].kind, CurveKind::kFold);
  EXPECT_EQ(lt.curves[0].kind, CurveKind::kPeriodDoubling);
  for (const auto* p : {&psi, &lt}) {
    const CurveSummary& c = p->curves[0];
    EXPECT_EQ(c.termination, CurveTermination::kReachedBounds) << c.FullReport();
    double lo = 1e9, hi = -1e9;
    for (const auto& q : c.points) {
      lo = std::min(lo, q.p2);
      hi = std::max(hi, q.p2);
    }
    EXPECT_EQ(lo, 0.0);  // the curve's last points are put on the bounds exactly
    EXPECT_EQ(hi, 0.45);
    EXPECT_EQ(p->scan_points, 13 * 10);
    EXPECT_GT(p->stable_points, 0);
  }
}

// Every scan row crossed by a curve changes from stable to not stable between the two grid
// values on either side of the crossing: below the curve's p1 the gait is stable, above it
// is unstable (period doubling) or gone (fold).
TEST_F(StabilityStudyTest, TheScansStabilityChangesWhereTheCurveCrossesEachRow) {
  ASSERT_TRUE(study().IsSolutionUsable());
  for (const StabilityPlaneResult& p : study().planes) {
    ASSERT_EQ(p.curves.size(), 1u);
    const auto rows = Rows(p.scan_csv);
    ASSERT_EQ(rows.size(), 10u);
    int checked = 0;
    for (const ScanRow& row : rows) {
      const double c = CurveAt(p.curves[0], row.p2);
      ASSERT_TRUE(std::isfinite(c)) << p.plane.Name() << " p2 = " << row.p2;
      const auto above = std::upper_bound(row.p1.begin(), row.p1.end(), c) - row.p1.begin();
      ASSERT_GT(above, 0);
      ASSERT_LT(above, static_cast<long>(row.p1.size()));
      // A grid value within 1e-6 of the curve is a gait at the bifurcation itself, whose
      // stability verdict either way is right.
      if (row.p1[above] - c < 1e-6 || c - row.p1[above - 1] < 1e-6) continue;
      EXPECT_TRUE(row.stable[above - 1])
          << p.plane.Name() << ": " << p.plane.parameter << " = " << row.p1[above - 1]
          << " below the curve at " << c << ", p2 = " << row.p2;
      EXPECT_FALSE(row.stable[above])
          << p.plane.Name() << ": " << p.plane.parameter << " = " << row.p1[above]
          << " above the curve at " << c << ", p2 = " << row.p2;
      ++checked;
    }
    EXPECT_GE(checked, 9) << p.plane.Name();
  }
}

TEST_F(StabilityStudyTest, TheReportNamesEachPlaneAndCurve) {
  const std::string r = StabilityReport(study());
  EXPECT_NE(r.find("plane (psi, R)"), std::string::npos) << r;
  EXPECT_NE(r.find("plane (l_T, R)"), std::string::npos) << r;
  EXPECT_NE(r.find("fold curve in (psi, R)"), std::string::npos) << r;
  EXPECT_NE(r.find("pd curve in (l_T, R)"), std::string::npos) << r;
  EXPECT_EQ(StabilityScanFile(study().planes[1].plane), "stability_l_T_R_scan.csv");
  EXPECT_EQ(StabilityCurveFile(study().planes[1].plane, study().planes[1].curves[0], 1),
            "stability_l_T_R_pd_1.csv");
}

void ExpectRefused(const StabilityPlane& plane, const std::string& words) {
  auto map = MakeReturnMap("torso_biped");
  StabilityStudyOptions o;
  o.planes = {plane};
  try {
    (void)RunStabilityStudy(*map, o);
    ADD_FAILURE() << "accepted: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(StabilityStudyOptionsTest, BadPlanesAreRefusedNamingWhatIsWrong) {
  const StabilityPlane good = StabilityStudyOptions::DefaultPlanes()[1];
  StabilityPlane p = good;
  p.parameter = "l_X";
  ExpectRefused(p, "'l_X' is not a parameter of the model");
  p = good;
  p.to = p.from;
  ExpectRefused(p, "allowed from < to");
  p = good;
  p.from2 = -0.1;  // R >= 0
  ExpectRefused(p, "R from -0.1 to 0.45 is out of range");
  p = good;
  p.points = 1;
  ExpectRefused(p, "grid points = 1 is out of range: allowed 2..1000");
  p = good;
  p.parameter = "R";
  ExpectRefused(p, "the two parameters must differ");
  p = good;
  p.from2 = 0.35;  // Table I has R = 0.3
  ExpectRefused(p, "the model's R = 0.3 must lie in [0.35, 0.45]");
  p = good;
  p.to2 = 1.2;  // the model's own constraint R < l = a + b, beyond the table's R >= 0
  ExpectRefused(p, "parameter R = 1.2 is out of range: allowed 0 <= R < l");
}

}  // namespace
}  // namespace gaitcont
