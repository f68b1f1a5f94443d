// The gait finder on the seed walker: from the parameters alone, the gaits that continuation
// from Table I reaches, the same gaits to the solver's accuracy; none beyond a fold, with the
// fold named; period-2 gaits past a period doubling; the passive walker at any gravity.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/models.h"
#include "gaitcont/studies/fig10_study.h"

namespace gaitcont {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Both solves stop at ||P(z) - z||_inf <= 1e-12, so each z* is within
// ||(DP - I)^-1|| 1e-12 of the exact fixed point. Away from folds ||(DP - I)^-1|| stays below
// about 100 on these branches (their multipliers keep |mu - 1| > 0.01), which gives 1e-10;
// the bound below is that with a factor 10 for the points closest to the ends.
constexpr double kSameGait = 1e-9;

GaitFinderOptions Cold() {
  GaitFinderOptions o;
  o.gait.fixed_point.jacobian = JacobianMethod::kExact;
  o.gait.floquet_fd = false;
  return o;
}

std::unique_ptr<ReturnMap> Walker(const std::vector<std::pair<std::string, double>>& values,
                                  double max_step_time = 0.0) {
  auto map = MakeReturnMap("torso_biped");
  if (max_step_time > 0) {
    IntegratorOptions io = map->integrator();
    io.max_time = max_step_time;
    map->set_integrator(io);
  }
  map->SetParameters(values, {});
  return map;
}

// The last point of the branch continued from Table I's value of `name` to `value`.
BranchPoint ContinuedFromTableI(const std::string& name, double value) {
  auto map = MakeReturnMap("torso_biped");
  ContinuationOptions o;
  o.parameter = name;
  o.from = map->GetParameter(name);
  o.to = value;
  o.stop_at = {BranchEventType::kFold};
  const BranchSummary b = ContinueBranch(*map, o);
  EXPECT_EQ(b.termination, BranchTermination::kReachedTo) << b.FullReport();
  return b.points.back();
}

// Single parameters changed from Table I where walking from the default start used to fail
// (it returned "no gait" at each): the finder reaches each, the gait the continuation has.
TEST(GaitFinderWalker, FindsTheGaitsContinuationReachesFromTableI) {
  const std::vector<std::pair<std::string, double>> cases = {
      {"l_T", 0.5}, {"l_T", 0.7}, {"m_T", 10.0}, {"R", 0.1}, {"R", 0.0}, {"psi", -0.1}};
  for (const auto& [name, value] : cases) {
    SCOPED_TRACE(name + " = " + FormatDouble(value));
    auto map = Walker({{name, value}});
    const GaitResult g = FindGait(*map, Cold());
    ASSERT_TRUE(g.converged) << GaitSearchSummary(g);
    EXPECT_EQ(g.attempts.back().strategy, GaitStrategy::kHomotopy);
    EXPECT_EQ(g.attempts.back().detail, "from Table I");
    const BranchPoint p = ContinuedFromTableI(name, value);
    EXPECT_LT((g.fixed_point.z - p.z).lpNorm<Eigen::Infinity>(), kSameGait);
    EXPECT_EQ(g.stable(), p.stable);
    EXPECT_LE(g.fixed_point.residual, 1e-12);
  }
}

TEST(GaitFinderWalker, BeyondThePsiFoldThereIsNoneAndTheFoldIsNamed) {
  // At R = 0.3 the branch from Table I turns at psi = 0.0833 (docs/continuation.md): at
  // psi = 0.1 no period-1 gait is connected to Table I.
  auto map = Walker({{"psi", 0.1}});
  const GaitResult g = FindGait(*map, Cold());
  ASSERT_FALSE(g.converged) << GaitSearchSummary(g);
  EXPECT_EQ(g.fixed_point.z.size(), 0);
  EXPECT_TRUE(std::isnan(g.fixed_point.residual));
  ASSERT_FALSE(g.attempts.empty());
  const GaitAttempt& h = g.attempts.front();
  EXPECT_EQ(h.strategy, GaitStrategy::kHomotopy);
  EXPECT_EQ(h.end, "fold");
  EXPECT_THAT(h.message, HasSubstr("reached a fold at psi = 0.0832"));
  EXPECT_THAT(h.message, HasSubstr("before psi = 0.1"));
  // Where the branch, turned back, ends: by grazing, at psi = 0.017123
  // (SeedWalkerBranchTest.TheBranchBeyondThePsiFoldEndsByGrazing), in the target's parameters.
  EXPECT_THAT(h.message, HasSubstr("turns back and ends at psi = 0.01712"));
  EXPECT_THAT(h.message, HasSubstr("the heel strike turns tangential"));
  EXPECT_THAT(h.message, Not(HasSubstr("homotopy =")));
  // The other strategies were tried and said why they failed.
  EXPECT_GE(g.attempts.size(), 3u);
  for (const auto& a : g.attempts) EXPECT_FALSE(a.message.empty());
}

// Points of the paper's parametric study (Fig. 10: l_T, m_T, psi swept for R = 0.1 ... 0.4),
// supplied by our own continuation: a cold solve at each finds the branch's gait.
TEST(GaitFinderWalker, FindsThePointsOfTheParametricStudyCold) {
  const Fig10Study study = RunFig10Study(Fig10Options{});
  int checked = 0;
  for (std::size_t s = 0; s < study.sweeps.size(); ++s) {
    for (std::size_t r = 0; r < study.foot_radii.size(); ++r) {
      const BranchSummary& b = study.branch(s, r);
      ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
      const std::size_t n = b.points.size();
      for (std::size_t i : {n / 8, n / 2, n - 1 - n / 8}) {
        const BranchPoint& p = b.points[i];
        SCOPED_TRACE(b.label + ", " + b.parameter + " = " + FormatDouble(p.parameter));
        auto map = Walker({{"R", study.foot_radii[r]}, {b.parameter, p.parameter}}, 3.0);
        const GaitResult g = FindGait(*map, Cold());
        ASSERT_TRUE(g.converged) << GaitSearchSummary(g);
        EXPECT_LT((g.fixed_point.z - p.z).lpNorm<Eigen::Infinity>(), kSameGait)
            << GaitSearchSummary(g);
        EXPECT_EQ(g.stable(), p.stable);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 36);
}

TEST(GaitFinderWalker, PassiveWalkerAtAnyGravityScalesExactly) {
  // The passive walker on a slope at g = 1 (a configuration without a reference of its own
  // at that gravity). Time scales as 1 / sqrt(g) with everything else fixed, so the gait at
  // g = 1 has the rates and period of the gait at g = 9.81 times sqrt(9.81) (angles equal):
  // two independent solves, one law.
  auto slow = Walker({{"g", 1.0}, {"gamma", 0.02}});
  slow->SetChoice("control", "passive");
  auto fast = Walker({{"gamma", 0.02}});
  fast->SetChoice("control", "passive");
  const GaitResult gs = FindGait(*slow, Cold());
  const GaitResult gf = FindGait(*fast, Cold());
  ASSERT_TRUE(gs.converged) << GaitSearchSummary(gs);
  ASSERT_TRUE(gf.converged) << GaitSearchSummary(gf);
  const double k = std::sqrt(9.81);
  // Residuals 1e-12 in the rates of order 1 rad/s: 1e-10 leaves room for the two solves'
  // conditioning (|mu - 1| > 0.05 here).
  EXPECT_NEAR(gs.fixed_point.z[0], gf.fixed_point.z[0], 1e-10);
  EXPECT_NEAR(gs.fixed_point.z[1] * k, gf.fixed_point.z[1] * 1.0, 1e-9);
  EXPECT_NEAR(gs.fixed_point.z[2] * k, gf.fixed_point.z[2] * 1.0, 1e-9);
  EXPECT_NEAR(gs.figures.period, gf.figures.period * k, 1e-8);
}

TEST(GaitFinderWalker, PeriodTwoGaitsPastAPeriodDoubling) {
  // A period doubling located on a branch of the study; just past it the period-1 gait is
  // unstable and the period-2 gait born there is found from the parameters alone.
  const Fig10Study study = RunFig10Study(Fig10Options{});
  const BranchEvent* pd = nullptr;
  std::size_t radius = 0;
  const BranchSummary* branch = nullptr;
  for (std::size_t s = 0; s < study.sweeps.size() && pd == nullptr; ++s) {
    for (std::size_t r = 0; r < study.foot_radii.size() && pd == nullptr; ++r) {
      for (const BranchEvent* e : study.branch(s, r).EventsOf(BranchEventType::kPeriodDoubling)) {
        if (e->located) {
          pd = e;
          radius = r;
          branch = &study.branch(s, r);
          break;
        }
      }
    }
  }
  ASSERT_NE(pd, nullptr) << "no period doubling in the study";
  // Which side is unstable: the side of the neighbouring point with |mu| > 1.
  const BranchPoint& before = branch->points[pd->after_point];
  const BranchPoint& after = branch->points[pd->after_point + 1];
  const BranchPoint& unstable = before.stable ? after : before;
  const double value = pd->parameter + 0.25 * (unstable.parameter - pd->parameter);
  SCOPED_TRACE(branch->label + ", " + branch->parameter + " = " + FormatDouble(value));
  auto map = Walker({{"R", study.foot_radii[radius]}, {branch->parameter, value}}, 3.0);
  GaitFinderOptions o = Cold();
  o.period = 2;
  const GaitResult g = FindGait(*map, o);
  ASSERT_TRUE(g.converged) << GaitSearchSummary(g);
  EXPECT_EQ(g.period, 2);
  const StepRecord one = map->Evaluate(g.fixed_point.z);
  ASSERT_TRUE(one.ok());
  EXPECT_GT((one.z_next - g.fixed_point.z).lpNorm<Eigen::Infinity>(), 1e-4);  // not period 1
  const StepRecord two = map->Evaluate(one.z_next);
  ASSERT_TRUE(two.ok());
  EXPECT_LT((two.z_next - g.fixed_point.z).lpNorm<Eigen::Infinity>(), 1e-11);
}

TEST(GaitFinderWalker, PeriodTwoGaitsOfTheContinuationAreFoundFromTheParameters) {
  // `continue --period2` switches to the period-2 branch at a period doubling; a point of
  // that branch is found again by the finder from its parameters alone (period = 2).
  const Fig10Study study = RunFig10Study(Fig10Options{});
  for (std::size_t s = 0; s < study.sweeps.size(); ++s) {
    for (std::size_t r = 0; r < study.foot_radii.size(); ++r) {
      const BranchSummary& b = study.branch(s, r);
      for (const BranchEvent* e : b.EventsOf(BranchEventType::kPeriodDoubling)) {
        if (!e->located) continue;
        auto map = Walker({{"R", study.foot_radii[r]}}, 3.0);
        ContinuationOptions co;
        co.parameter = b.parameter;
        co.from = b.from;
        co.to = b.to;
        const BranchSummary b2 = ContinuePeriodDoubled(*map, *e, co);
        ASSERT_GE(b2.points.size(), 4u) << b2.FullReport();
        const BranchPoint& p = b2.points[3];
        SCOPED_TRACE(b.label + ", " + b.parameter + " = " + FormatDouble(p.parameter));
        map->SetParameter(b.parameter, p.parameter);
        GaitFinderOptions o = Cold();
        o.period = 2;
        const GaitResult g = FindGait(*map, o);
        ASSERT_TRUE(g.converged) << GaitSearchSummary(g);
        // Either point of the two-step orbit.
        const StepRecord one = map->Evaluate(g.fixed_point.z);
        ASSERT_TRUE(one.ok());
        const double d = std::min((g.fixed_point.z - p.z).lpNorm<Eigen::Infinity>(),
                                  (one.z_next - p.z).lpNorm<Eigen::Infinity>());
        EXPECT_LT(d, kSameGait) << GaitSearchSummary(g);
        return;  // one period doubling is enough
      }
    }
  }
  FAIL() << "no located period doubling in the study";
}

}  // namespace
}  // namespace gaitcont
