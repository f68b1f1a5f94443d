// Two-parameter curves of the seed walker for R from 0 to 0.45: every point of the
// period-doubling curve in (l_T, R), and every eighth of the fold curve in (psi, R) (each
// check of a fold costs a psi branch, seconds), is the bifurcation that a one-parameter
// continuation in the first parameter locates at that value of R, to 1e-8.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/models.h"

namespace gaitcont {
namespace {

// A one-parameter event is located to the continuation's event tolerance (1e-10 in the
// parameter) and the curve's points solve their system to 1e-10; the two agree to 1e-8 in
// the first parameter (a wrong curve would be off by the step, 1e-2).
constexpr double kSameEvent = 1e-8;

// The first event of `type` on the branch in `param` over [from, to] at R = `r`.
const BranchEvent* Locate(const std::string& param, double from, double to, double r,
                          BranchEventType type, std::vector<BranchSummary>* keep) {
  auto map = MakeReturnMap("torso_biped");
  map->SetParameter("R", r);
  ContinuationOptions o;
  o.parameter = param;
  o.from = from;
  o.to = to;
  o.start = DefaultBranchStart(*map, param, from, to);
  o.stop_at = {type};
  BranchJob job;
  job.label = param;
  job.options = o;
  std::vector<BranchJob> jobs{job};
  UseGaitFinder(*map, o, std::nullopt, &jobs);
  *keep = RunBranches(*map, jobs, 1);
  for (const BranchSummary& b : *keep) {
    for (const BranchEvent* e : b.EventsOf(type)) return e;
  }
  return nullptr;
}

// `every`: the one-parameter check at every so many points of the curve (its ends included).
void CheckCurve(CurveKind kind, const std::string& param, double from, double to, double r0,
                double from2, double to2, std::size_t every) {
  std::vector<BranchSummary> keep;
  const BranchEvent* e = Locate(param, from, to, r0, EventTypeOf(kind), &keep);
  ASSERT_NE(e, nullptr) << "no " << ToString(kind) << " in " << param;
  auto map = MakeReturnMap("torso_biped");
  map->SetParameter("R", r0);
  CurveOptions o;
  o.kind = kind;
  o.parameter = param;
  o.parameter2 = "R";
  o.from2 = from2;
  o.to2 = to2;
  const CurveSummary c = ContinueBifurcationCurve(*map, CurveStart{e->parameter, e->z}, o);
  ASSERT_TRUE(c.IsSolutionUsable()) << c.FullReport();
  ASSERT_GE(c.points.size(), 5u) << c.FullReport();
  // The start is the located event itself.
  bool start_seen = false;
  for (const CurvePoint& p : c.points) {
    if (p.p2 == r0) {
      start_seen = true;
      EXPECT_NEAR(p.p1, e->parameter, kSameEvent);
    }
  }
  EXPECT_TRUE(start_seen) << c.FullReport();
  // Points along the curve: the one-parameter continuation at their R finds the same
  // bifurcation.
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    if (i % every != 0 && i + 1 != c.points.size()) continue;
    const CurvePoint* p = &c.points[i];
    std::vector<BranchSummary> k;
    // (Not clamped to [from, to] above: the curve may leave it, l_T = 1.015 at R = 0.45.)
    const double lo = std::max(from, p->p1 - 0.1), hi = p->p1 + 0.1;
    const BranchEvent* f = Locate(param, lo, hi, p->p2, EventTypeOf(kind), &k);
    ASSERT_NE(f, nullptr) << "no " << ToString(kind) << " in " << param << " at R = " << p->p2
                          << "\n"
                          << c.FullReport();
    EXPECT_NEAR(f->parameter, p->p1, kSameEvent) << "R = " << p->p2;
  }
}

TEST(BifurcationCurveWalkerTest, PeriodDoublingCurveInTorsoLengthAndFootRadius) {
  CheckCurve(CurveKind::kPeriodDoubling, "l_T", 0.0, 1.0, 0.3, 0.0, 0.45, 1);
}

TEST(BifurcationCurveWalkerTest, FoldCurveInTorsoOffsetAndFootRadius) {
  CheckCurve(CurveKind::kFold, "psi", -0.2, 0.3, 0.3, 0.0, 0.45, 8);
}

}  // namespace
}  // namespace gaitcont
