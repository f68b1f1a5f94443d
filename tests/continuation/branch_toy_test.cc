// Continuation on maps with known bifurcations (toy_maps.h): the branch follows the closed
// form, passes the fold, and locates fold, period doubling, Neimark-Sacker and a physical end
// where the algebra puts them.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "continuation/toy_maps.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/iterated_return_map.h"
#include "gaitcont/sim/stance_loop.h"

namespace gaitcont {
namespace {

using ::testing::HasSubstr;

using testing::FallingMap;
using testing::FoldMap;
using testing::kFoldP;
using testing::kFoldZ;
using testing::LogisticMap;
using testing::NeimarkSackerMap;
using testing::NeutralSaddleMap;
using testing::ToyParams;
using testing::Vec;

// The accuracy required of located events and ends (in the parameter).
constexpr double kLocationTolerance = 1e-8;
// Points are corrected to ||P(z) - z|| <= 1e-12 (residual_tolerance); on these maps
// |dz/dF| <= 1 / |1 - mu| stays below ~1e2 away from the fold, so 1e-10 bounds their error.
constexpr double kBranchTolerance = 1e-10;
// Multipliers of the closed-form maps are exact functions of z: they inherit its error.
constexpr double kMultiplierTolerance = 1e-9;

ContinuationOptions Options(double from, double to, SectionVector guess) {
  ContinuationOptions o;
  o.parameter = "p";
  o.from = from;
  o.to = to;
  o.start_solver.initial_guess = guess;
  return o;
}

const BranchEvent* Only(const BranchSummary& b, BranchEventType type) {
  const auto events = b.EventsOf(type);
  EXPECT_EQ(events.size(), 1u) << "expected one " << ToString(type) << " event\n" << b.FullReport();
  return events.empty() ? nullptr : events.front();
}

TEST(FoldTest, BranchTurnsAndFoldIsLocated) {
  // Start on the upper (stable) branch at p = 0.55, head for p = 0 below the fold: the branch
  // turns at p = 0.3 and comes back on the lower (unstable) branch to p = 0.55.
  const auto map = FoldMap(0.55);
  const BranchSummary b = ContinueBranch(map, Options(0.55, 0.0, Vec({0.7})));
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  EXPECT_EQ(b.termination, BranchTermination::kReachedFrom) << b.FullReport();
  const BranchEvent* fold = Only(b, BranchEventType::kFold);
  ASSERT_NE(fold, nullptr);
  EXPECT_TRUE(fold->located);
  EXPECT_NEAR(fold->parameter, kFoldP, kLocationTolerance);
  EXPECT_NEAR(fold->z[0], kFoldZ, 1e-4);  // z is of first order in the arclength bracket
  EXPECT_NEAR(fold->critical.re, 1.0, 1e-4);
  // The last point is on the lower branch, exactly at p = 0.55.
  const BranchPoint& last = b.points.back();
  EXPECT_EQ(last.parameter, 0.55);
  EXPECT_NEAR(last.z[0], kFoldZ - std::sqrt(0.55 - kFoldP), kBranchTolerance);
  EXPECT_FALSE(last.stable);
  EXPECT_TRUE(b.points.front().stable);
  // Every point on the closed form, with its multiplier.
  for (const BranchPoint& pt : b.points) {
    const double r = std::sqrt(std::max(0.0, pt.parameter - kFoldP));
    const double z = pt.z[0] >= kFoldZ ? kFoldZ + r : kFoldZ - r;
    if (pt.parameter - kFoldP > 1e-6) {
      EXPECT_NEAR(pt.z[0], z, kBranchTolerance) << pt.parameter;
    }
    EXPECT_NEAR(pt.multipliers[0].re, 1.0 - 2.0 * (pt.z[0] - kFoldZ), kMultiplierTolerance);
    EXPECT_LE(pt.residual, 1e-12);
    EXPECT_EQ(pt.stable, std::abs(1.0 - 2.0 * (pt.z[0] - kFoldZ)) < 1.0);
  }
  // The fold lies between two points on opposite sides of it.
  ASSERT_GE(fold->after_point, 0);
  ASSERT_LT(fold->after_point + 1, static_cast<int>(b.points.size()));
  EXPECT_GT(b.points[fold->after_point].z[0], kFoldZ);
  EXPECT_LT(b.points[fold->after_point + 1].z[0], kFoldZ);
}

TEST(FoldTest, NaturalParameterStopsAtTheTurningPoint) {
  const auto map = FoldMap(0.55);
  ContinuationOptions o = Options(0.55, 0.0, Vec({0.7}));
  o.method = ContinuationMethod::kNaturalParameter;
  const BranchSummary b = ContinueBranch(map, o);
  ASSERT_TRUE(b.IsSolutionUsable());
  // It says fold: the end is a fold event with the termination "fold".
  EXPECT_EQ(b.termination, BranchTermination::kTurningPoint) << b.FullReport();
  EXPECT_EQ(ToString(b.termination), "fold");
  ASSERT_FALSE(b.events.empty());
  EXPECT_EQ(b.events.back().type, BranchEventType::kFold) << b.FullReport();
  EXPECT_EQ(b.events.back().termination, BranchTermination::kTurningPoint);
  EXPECT_THAT(b.message, HasSubstr("fold near p = "));
  // It gets close to the fold (within the smallest step's reach) and never past it.
  EXPECT_LT(b.points.back().parameter, kFoldP + 1e-3) << b.FullReport();
  for (const BranchPoint& pt : b.points) EXPECT_GE(pt.parameter, kFoldP);
  for (std::size_t i = 1; i < b.points.size(); ++i) {
    EXPECT_LT(b.points[i].parameter, b.points[i - 1].parameter);
  }
}

TEST(FoldTest, StopAtFoldEndsTheBranchThere) {
  const auto map = FoldMap(0.55);
  ContinuationOptions o = Options(0.55, 0.0, Vec({0.7}));
  o.stop_at = {BranchEventType::kFold};
  const BranchSummary b = ContinueBranch(map, o);
  EXPECT_EQ(b.termination, BranchTermination::kStopEvent);
  ASSERT_FALSE(b.events.empty());
  EXPECT_EQ(b.events.back().type, BranchEventType::kEnd);
  EXPECT_NEAR(b.events.back().parameter, kFoldP, kLocationTolerance);
  for (const BranchPoint& pt : b.points) EXPECT_GT(pt.z[0], kFoldZ);
}

TEST(FoldTest, StartInsideTheIntervalGivesOneOrderedBranch) {
  const auto map = FoldMap(0.6);
  ContinuationOptions o = Options(0.35, 0.9, Vec({kFoldZ + std::sqrt(0.6 - kFoldP)}));
  o.start = 0.6;
  const BranchSummary b = ContinueBranch(map, o);
  ASSERT_TRUE(b.IsSolutionUsable());
  EXPECT_EQ(b.termination, BranchTermination::kReachedTo);
  EXPECT_EQ(b.backward_termination, BranchTermination::kReachedFrom);
  EXPECT_EQ(b.points.front().parameter, 0.35);  // exactly the bounds ...
  EXPECT_EQ(b.points.back().parameter, 0.9);
  int at_start = 0;
  for (const BranchPoint& pt : b.points) at_start += pt.parameter == 0.6 ? 1 : 0;
  EXPECT_EQ(at_start, 1);  // ... and the start
  for (std::size_t i = 1; i < b.points.size(); ++i) {
    EXPECT_GT(b.points[i].parameter, b.points[i - 1].parameter);
    EXPECT_GT(b.points[i].arclength, b.points[i - 1].arclength);
  }
  ASSERT_EQ(b.events.size(), 2u);  // the two ends
  EXPECT_EQ(b.events.front().after_point, -1);
  EXPECT_EQ(b.events.front().parameter, 0.35);
  EXPECT_EQ(b.events.back().after_point, static_cast<int>(b.points.size()) - 1);
  EXPECT_EQ(b.events.back().parameter, 0.9);
}

TEST(PeriodDoublingTest, LogisticMapDoublesAtThree) {
  const auto map = LogisticMap(2.5);
  const BranchSummary b = ContinueBranch(map, Options(2.5, 3.3, Vec({0.6})));
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  EXPECT_EQ(b.termination, BranchTermination::kReachedTo);
  const BranchEvent* pd = Only(b, BranchEventType::kPeriodDoubling);
  ASSERT_NE(pd, nullptr);
  EXPECT_TRUE(pd->located);
  EXPECT_NEAR(pd->parameter, 3.0, kLocationTolerance);
  EXPECT_NEAR(pd->critical.re, -1.0, 1e-7);
  EXPECT_TRUE(b.EventsOf(BranchEventType::kFold).empty());
  for (const BranchPoint& pt : b.points) {
    EXPECT_NEAR(pt.z[0], 1.0 - 1.0 / pt.parameter, kBranchTolerance);
    EXPECT_EQ(pt.stable, pt.parameter < 3.0);
  }
}

TEST(PeriodDoublingTest, SwitchedBranchIsThePeriodTwoOrbit) {
  const auto map = LogisticMap(2.5);
  ContinuationOptions o = Options(2.5, 3.55, Vec({0.6}));
  const BranchSummary b = ContinueBranch(map, o);
  const BranchEvent* pd = Only(b, BranchEventType::kPeriodDoubling);
  ASSERT_NE(pd, nullptr);
  const BranchSummary b2 = ContinuePeriodDoubled(map, *pd, o);
  ASSERT_TRUE(b2.IsSolutionUsable()) << b2.FullReport();
  EXPECT_EQ(b2.period, 2);
  EXPECT_EQ(b2.termination, BranchTermination::kReachedTo) << b2.FullReport();
  auto map1 = map.Clone();
  for (const BranchPoint& pt : b2.points) {
    const double p = pt.parameter;
    ASSERT_GT(p, 3.0);
    const double root = std::sqrt((p - 3.0) * (p + 1.0));
    const double hi = (p + 1 + root) / (2 * p), lo = (p + 1 - root) / (2 * p);
    EXPECT_NEAR(std::min(std::abs(pt.z[0] - hi), std::abs(pt.z[0] - lo)), 0.0, kBranchTolerance)
        << "p = " << p;
    // A fixed point of P o P and not of P.
    map1->SetParameter("p", p);
    const StepRecord once = map1->Evaluate(pt.z);
    EXPECT_GT(std::abs(once.z_next[0] - pt.z[0]), 1e-3) << "p = " << p;
    EXPECT_NEAR(pt.multipliers[0].re, 4 + 2 * p - p * p, kMultiplierTolerance) << "p = " << p;
    EXPECT_EQ(pt.stable, std::abs(4 + 2 * p - p * p) < 1.0) << "p = " << p;
    EXPECT_DOUBLE_EQ(pt.figures.period, 2.0);  // two toy steps of duration 1
  }
  // The period-2 orbit doubles again at p = 1 + sqrt(6).
  const BranchEvent* pd4 = Only(b2, BranchEventType::kPeriodDoubling);
  ASSERT_NE(pd4, nullptr);
  EXPECT_NEAR(pd4->parameter, 1.0 + std::sqrt(6.0), kLocationTolerance);
}

TEST(PeriodDoublingTest, RunBranchesSwitchesWhenAsked) {
  const auto map = LogisticMap(2.5);
  BranchJob job;
  job.label = "logistic";
  job.options = Options(2.5, 3.3, Vec({0.6}));
  job.switch_period_doubling = true;
  const auto branches = RunBranches(map, {job}, 1);
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].period, 1);
  EXPECT_EQ(branches[1].period, 2);
  EXPECT_FALSE(branches[1].origin.empty());
}

TEST(PeriodDoublingTest, SwitchingNeedsAPeriodDoubling) {
  const auto map = LogisticMap(2.5);
  BranchEvent fold;
  fold.type = BranchEventType::kFold;
  EXPECT_THROW((void)ContinuePeriodDoubled(map, fold, Options(2.5, 3.3, Vec({0.6}))),
               std::invalid_argument);
}

TEST(NeimarkSackerTest, ComplexPairCrossesAtTheKnownParameter) {
  const auto map = NeimarkSackerMap(-0.1);
  const BranchSummary b = ContinueBranch(map, Options(-0.1, 0.5, Vec({-0.1, 0.01})));
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  const BranchEvent* ns = Only(b, BranchEventType::kNeimarkSacker);
  ASSERT_NE(ns, nullptr);
  EXPECT_NEAR(ns->parameter, 0.2, kLocationTolerance);
  EXPECT_NEAR(ns->critical.abs, 1.0, 1e-7);
  EXPECT_NEAR(ns->critical.im, std::sin(testing::kNsTheta), 1e-7);
  EXPECT_TRUE(b.EventsOf(BranchEventType::kPeriodDoubling).empty());
  EXPECT_TRUE(b.EventsOf(BranchEventType::kFold).empty());
}

TEST(NeimarkSackerTest, NeutralSaddleIsNotReported) {
  const auto map = NeutralSaddleMap(-0.5);
  const BranchSummary b = ContinueBranch(map, Options(-0.5, 0.5, Vec({-0.5, 0.0})));
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  EXPECT_EQ(b.termination, BranchTermination::kReachedTo);
  ASSERT_EQ(b.events.size(), 1u) << b.FullReport();  // only the end
  EXPECT_EQ(b.events[0].type, BranchEventType::kEnd);
}

TEST(PhysicalEndTest, FallIsLocatedByBisection) {
  const auto map = FallingMap(0.0);
  const BranchSummary b = ContinueBranch(map, Options(0.0, 2.0, Vec({0.0})));
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  EXPECT_EQ(b.termination, BranchTermination::kPhysicalEnd) << b.FullReport();
  ASSERT_FALSE(b.events.empty());
  const BranchEvent& end = b.events.back();
  EXPECT_EQ(end.type, BranchEventType::kPhysicalEnd);
  EXPECT_EQ(end.outcome, StepOutcome::kFall);
  EXPECT_EQ(EventName(end), "fall");
  EXPECT_LE(end.parameter, 1.0);                        // the last parameter with a gait ...
  EXPECT_NEAR(end.parameter, 1.0, kLocationTolerance);  // ... next to the boundary
  EXPECT_LE(end.bracket, 1e-10);
  EXPECT_EQ(b.points.back().parameter, end.parameter);
}

// A failure kind the library does not know, as a model or a plugin defines its own.
constexpr OutcomeKind kToyScuff{"scuff", true, "the toy's swing foot scuffed the floor"};
constexpr OutcomeKind kToyGlitch{"toy_glitch", false, "a numerical failure of the toy's own"};

TEST(PhysicalEndTest, EachOutcomeNamesItsEvent) {
  const std::pair<StepOutcome, std::string_view> cases[] = {
      {StepOutcome::kControllerSingularity, "singularity"},
      {StepOutcome::kNoHeelStrike, "no_heel_strike"},
      {StepOutcome(kToyScuff), "scuff"},  // a model's own kind, unknown to the library
  };
  for (const auto& [outcome, name] : cases) {
    const auto map = FallingMap(0.0, outcome);
    const BranchSummary b = ContinueBranch(map, Options(0.0, 2.0, Vec({0.0})));
    ASSERT_FALSE(b.events.empty());
    EXPECT_EQ(b.termination, BranchTermination::kPhysicalEnd) << name;
    EXPECT_EQ(b.events.back().type, BranchEventType::kPhysicalEnd) << name;
    EXPECT_EQ(EventName(b.events.back()), name);
    EXPECT_EQ(b.events.back().outcome, outcome);
    EXPECT_NEAR(b.events.back().parameter, 1.0, kLocationTolerance);
    EXPECT_THAT(b.BriefReport(), HasSubstr(fmt::format("/ {};", name)));
  }
  // A model's own numerical kind ends the branch as a numerical failure.
  {
    const auto map = FallingMap(0.0, StepOutcome(kToyGlitch));
    const BranchSummary b = ContinueBranch(map, Options(0.0, 2.0, Vec({0.0})));
    EXPECT_EQ(b.termination, BranchTermination::kStepFailed) << b.FullReport();
    EXPECT_EQ(b.events.back().outcome.name(), "toy_glitch");
  }
  // A numerical failure is located too, but is not a physical end.
  const auto map = FallingMap(0.0, StepOutcome::kNonFinite);
  const BranchSummary b = ContinueBranch(map, Options(0.0, 2.0, Vec({0.0})));
  EXPECT_EQ(b.termination, BranchTermination::kStepFailed) << b.FullReport();
  EXPECT_EQ(b.events.back().type, BranchEventType::kEnd);
  EXPECT_EQ(b.events.back().outcome, StepOutcome::kNonFinite);
  EXPECT_NEAR(b.points.back().parameter, 1.0, kLocationTolerance);
}

TEST(PhysicalEndTest, AStallIsAPhysicalEndAndAnIntegratorFailureIsNot) {
  // A stall (no heel strike: the gait slows down without bound) ends the branch physically,
  // named by its outcome; the step record names it so where it is made, also when the
  // integrator's step budget ran out (HybridStep.AStepOutOfIntegratorStepsIsAStall).
  const auto stalled = FallingMap(0.0, StepOutcome::kNoHeelStrike);
  const BranchSummary b = ContinueBranch(stalled, Options(0.0, 2.0, Vec({0.0})));
  EXPECT_EQ(b.termination, BranchTermination::kPhysicalEnd) << b.FullReport();
  ASSERT_FALSE(b.events.empty());
  EXPECT_EQ(EventName(b.events.back()), "no_heel_strike") << b.FullReport();
  EXPECT_EQ(b.events.back().outcome, StepOutcome::kNoHeelStrike);
  EXPECT_THAT(b.events.back().message, HasSubstr("outside the toy map's viable region"));
  EXPECT_NEAR(b.events.back().parameter, 1.0, kLocationTolerance);
  EXPECT_THAT(b.BriefReport(), HasSubstr("ends: not_run / no_heel_strike"));
  // An integrator failure is a numerical end, whatever its step count: the continuation
  // does not rename outcomes.
  for (const long steps : {10L, internal::kMaxIntegrationSteps + 1}) {
    auto failed = FallingMap(0.0, StepOutcome::kIntegratorFailure);
    failed.set_failure_steps(steps);
    const BranchSummary f = ContinueBranch(failed, Options(0.0, 2.0, Vec({0.0})));
    EXPECT_EQ(f.termination, BranchTermination::kStepFailed) << f.FullReport();
    EXPECT_EQ(f.events.back().type, BranchEventType::kEnd);
    EXPECT_EQ(f.events.back().outcome, StepOutcome::kIntegratorFailure);
  }
}

TEST(DegenerateGaitTest, AGaitStandingStillEndsTheBranch) {
  // The fixed point of FallingMap is z = p, its speed 1 + z: the walker stands still at
  // p = -1. The branch ends at the last point walking faster than 1/100 of the start's 1.
  const auto map = FallingMap(0.0);
  const BranchSummary b = ContinueBranch(map, Options(0.0, -1.0, Vec({0.0})));
  ASSERT_TRUE(b.IsSolutionUsable());
  EXPECT_EQ(b.termination, BranchTermination::kDegenerateGait) << b.FullReport();
  EXPECT_EQ(b.events.back().type, BranchEventType::kEnd);
  EXPECT_EQ(b.events.back().termination, BranchTermination::kDegenerateGait);
  EXPECT_THAT(b.message, HasSubstr("degenerate gait"));
  EXPECT_THAT(b.BriefReport(), HasSubstr("degenerate_gait"));
  for (const BranchPoint& pt : b.points) EXPECT_GE(pt.figures.speed, 1e-2) << pt.parameter;
  EXPECT_GT(b.points.back().parameter, -1.0);
  // The range it covers, not the interval asked for.
  EXPECT_THAT(b.BriefReport(), HasSubstr(fmt::format("p from {:.6g} to 0 (interval [-1, 0])",
                                                     b.points.back().parameter)));
  // Switched off, it reaches the interval's end.
  ContinuationOptions o = Options(0.0, -1.0, Vec({0.0}));
  o.degenerate_fraction = 0.0;
  EXPECT_EQ(ContinueBranch(map, o).termination, BranchTermination::kReachedTo);
  o.degenerate_fraction = 1.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THAT(why, HasSubstr("degenerate_fraction"));
}

TEST(StartTest, NoGaitAtTheStartIsReported) {
  const auto map = FallingMap(2.0);  // the fixed point 2 is beyond the fall
  const BranchSummary b = ContinueBranch(map, Options(2.0, 3.0, Vec({2.0})));
  EXPECT_FALSE(b.IsSolutionUsable());
  EXPECT_EQ(b.termination, BranchTermination::kStartFailed);
  ASSERT_EQ(b.events.size(), 1u);
  EXPECT_EQ(b.events[0].termination, BranchTermination::kStartFailed);
}

TEST(OptionsTest, BadInputNamesTheField) {
  const auto map = FoldMap(0.55);
  auto expect_throw = [&](ContinuationOptions o, const std::string& field) {
    try {
      (void)ContinueBranch(map, o);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  ContinuationOptions o = Options(0.55, 0.0, Vec({0.7}));
  auto bad = o;
  bad.parameter = "q";
  expect_throw(bad, "'q'");
  bad = o;
  bad.to = bad.from;
  expect_throw(bad, "from = to");
  bad = o;
  bad.start = 0.9;
  expect_throw(bad, "start");
  bad = o;
  bad.max_step = -1;
  expect_throw(bad, "max_step");
  bad = o;
  bad.min_step = 0.5;
  expect_throw(bad, "min_step");
  bad = o;
  bad.event_tolerance = 0;
  expect_throw(bad, "event_tolerance");
  bad = o;
  bad.start_solver.initial_guess = Vec({0.7, 0.1});
  expect_throw(bad, "initial_guess");
  bad = o;
  bad.from = std::nan("");
  expect_throw(bad, "from");
  // A bound outside the parameter's allowed range.
  testing::ToyMap bounded(
      1, [](const SectionVector& z, const testing::ToyParams&) { return z; },
      [](const SectionVector&, const testing::ToyParams&) { return testing::Mat1(0.5); },
      testing::ToyParams{0.5, 0.0}, {}, 0.0, 1.0);
  try {
    (void)ContinueBranch(bounded, Options(0.5, 1.5, Vec({0.0})));
    ADD_FAILURE() << "no exception for to outside the range";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("to"), std::string::npos) << e.what();
  }
}

TEST(DeterminismTest, ThreadCountDoesNotChangeTheResult) {
  const auto map = FallingMap(0.0);
  ContinuationOptions o = Options(0.0, 2.0, Vec({0.0}));
  const auto jobs = FamilyJobs(o, "c", {0.0, 0.1, 0.2, 0.3, 0.4});
  const auto one = RunBranches(map, jobs, 1);
  const auto two = RunBranches(map, jobs, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].label, two[i].label);
    ASSERT_EQ(one[i].points.size(), two[i].points.size());
    for (std::size_t k = 0; k < one[i].points.size(); ++k) {
      EXPECT_EQ(one[i].points[k].parameter, two[i].points[k].parameter);
      EXPECT_EQ(one[i].points[k].z, two[i].points[k].z);
    }
    // Each branch ends at its own p = 1 - c.
    EXPECT_NEAR(one[i].events.back().parameter, 1.0 - 0.1 * static_cast<double>(i),
                kLocationTolerance);
  }
  EXPECT_THROW((void)FamilyJobs(o, "p", {0.0}), std::invalid_argument);
  EXPECT_THROW((void)RunBranches(map, jobs, -1), std::invalid_argument);
}

TEST(IteratedMapTest, JacobianIsTheProductAndRecordsAdd) {
  auto map = LogisticMap(3.2);
  map.set_strike_rate([](const SectionVector& z, const ToyParams&) { return 1.0 - z[0]; });
  const IteratedReturnMap twice(map.Clone(), 2);
  EXPECT_EQ(MapIterations(twice), 2);
  EXPECT_EQ(MapIterations(map), 1);
  const SectionVector z = Vec({0.3});
  SectionMatrix D2;
  const StepRecord r = twice.EvaluateWithJacobian(z, &D2);
  ASSERT_TRUE(r.ok());
  const double z1 = 3.2 * 0.3 * 0.7, z2 = 3.2 * z1 * (1 - z1);
  EXPECT_DOUBLE_EQ(r.z_next[0], z2);
  EXPECT_DOUBLE_EQ(D2(0, 0), 3.2 * (1 - 2 * z1) * 3.2 * (1 - 2 * 0.3));
  EXPECT_DOUBLE_EQ(r.duration, 2.0);
  EXPECT_DOUBLE_EQ(r.figures.step_length, (1 + 0.3) + (1 + z1));
  EXPECT_DOUBLE_EQ(r.input_work, 1.0);
  // The stride's strike is its most tangential one: 1 - z1 = 0.328 after 1 - z = 0.7.
  EXPECT_DOUBLE_EQ(r.strike_rate, std::min(1.0 - 0.3, 1.0 - z1));
  EXPECT_THROW(IteratedReturnMap(map.Clone(), 0), std::invalid_argument);
  EXPECT_THROW(IteratedReturnMap(nullptr, 2), std::invalid_argument);
  // A failing step says which.
  const auto falling = FallingMap(0.0);
  const IteratedReturnMap falling2(falling.Clone(), 2);
  const StepRecord f = falling2.Evaluate(Vec({1.5}));
  EXPECT_EQ(f.outcome, StepOutcome::kFall);
  EXPECT_NE(f.message.find("step 1 of 2"), std::string::npos) << f.message;
}

}  // namespace
}  // namespace gaitcont
