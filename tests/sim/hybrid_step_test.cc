// One step of a hybrid walker (sim/hybrid_step.h) on the seed walker: the located heel strike
// and its convergence with the tolerance, the two steppers, the failures a step reports
// (singular control law, fall, time limit, non-finite start), the sampler, and the
// variational flavour's Jacobian against central differences.

#include "gaitcont/sim/hybrid_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "gaitcont/model/kneed_walker.h"
#include "gaitcont/model/rimless_wheel.h"
#include "gaitcont/model/torso_biped_model.h"
#include "model/test_util.h"

namespace gaitcont {
namespace {

using test_util::MatricesNear;
using State = TorsoBiped::State;
using Section = TorsoBiped::Section;

// The guard theta1 + theta2 at the located heel strike: the event time is polished to
// event_time_tolerance (1e-14 s) with |d guard/dt| ~ 1 rad/s, so the guard is ~1e-14 there.
constexpr double kGuardTolerance = 1e-12;
// DOP853 and DOPRI5 at rtol 1e-12 differ by their global errors, ~1e-11 over a step.
constexpr double kStepperAgreement = 1e-9;
// Central differences of the step at kFdStep: truncation kFdStep^2 |x'''| / 6 (the map's third
// derivatives reach ~1e5 near the other set's fall: 3e-8 of the Jacobian, measured to fall as
// h^2) plus integration noise ~ 2 rtol |x| / kFdStep ~ 1e-7 at rtol 1e-12; 1e-6 relative to
// the Jacobian's largest entry leaves a margin of ~30.
constexpr double kFdStep = 1e-5;
constexpr double kJacobianTolerance = 1e-6;
// Tolerance of the steps in the Jacobian check.
constexpr double kTightRtol = 1e-12;

TorsoBipedParams WithControl(Control c) {
  TorsoBipedParams p;
  p.control = c;
  return p;
}

IntegratorOptions Options(double rtol, IntegrationMethod method = IntegrationMethod::kDop853) {
  IntegratorOptions o;
  o.rtol = rtol;
  o.atol = std::max(rtol / 10, 1e-16);
  o.method = method;
  return o;
}

bool AllFinite(const StateVector& x) { return x.size() > 0 && x.allFinite(); }

// --- The located heel strike ------------------------------------------------------------------

// The period converges as the tolerance tightens (successive differences shrink), the guard
// holds at every located event, and the event is armed there.
TEST(HybridStep, EventTimeConvergesWithTheTolerance) {
  const TorsoBiped model{TorsoBipedParams{}};
  std::vector<double> periods;
  for (const double rtol : {1e-8, 1e-10, 1e-12, 1e-13}) {
    const StepRecord r = SimulateStep(model, model.Embed(model.DefaultStart()), Options(rtol));
    ASSERT_TRUE(r.ok()) << rtol << ": " << r.message;
    const State xm(r.x_minus);
    EXPECT_LE(std::abs(model.Guard(xm)), kGuardTolerance) << "rtol " << rtol;
    EXPECT_TRUE(model.GuardArmed(xm)) << "rtol " << rtol;
    periods.push_back(r.duration);
  }
  std::string table;
  for (std::size_t k = 0; k + 1 < periods.size(); ++k) {
    table += fmt::format(" {:.3e}", std::abs(periods[k + 1] - periods[k]));
  }
  RecordProperty("successive_period_differences", table);
  for (std::size_t k = 0; k + 2 < periods.size(); ++k) {
    EXPECT_LT(std::abs(periods[k + 2] - periods[k + 1]), std::abs(periods[k + 1] - periods[k]))
        << "differences:" << table;
  }
  // The tightest two agree to the integration error of rtol 1e-12.
  EXPECT_LT(std::abs(periods[3] - periods[2]), 1e-11) << table;
}

// Both steppers give the same step at tight tolerance.
TEST(HybridStep, SteppersAgree) {
  for (const Control c : {Control::kUvpdw, Control::kPassive}) {
    const TorsoBiped model(WithControl(c));
    const State x0 = model.Embed(model.DefaultStart());
    const StepRecord a = SimulateStep(model, x0, Options(kTightRtol, IntegrationMethod::kDop853));
    const StepRecord b = SimulateStep(model, x0, Options(kTightRtol, IntegrationMethod::kDopri5));
    ASSERT_TRUE(a.ok()) << a.message;
    ASSERT_TRUE(b.ok()) << b.message;
    EXPECT_NEAR(a.duration, b.duration, kStepperAgreement) << ToString(c);
    RecordProperty(fmt::format("{}_period_difference", ToString(c)),
                   fmt::format("{:.3e}", a.duration - b.duration));
    EXPECT_TRUE(MatricesNear(a.x_plus, b.x_plus, kStepperAgreement, "x_plus"));
    EXPECT_NEAR(a.input_work, b.input_work, kStepperAgreement);
    EXPECT_LE(std::abs(model.Guard(State(b.x_minus))), kGuardTolerance);
    // DOP853 is the cheaper at this tolerance (why it is the default).
    EXPECT_LT(a.rhs_evaluations, b.rhs_evaluations);
  }
}

// At every located heel strike over a walk the guard holds and is armed; after the reset the
// state is on the section again.
TEST(HybridStep, LocatedEventSatisfiesTheGuard) {
  const TorsoBiped model{TorsoBipedParams{}};
  State x = model.Embed(model.DefaultStart());
  for (int k = 0; k < 10; ++k) {
    const StepRecord r = SimulateStep(model, x, IntegratorOptions{});
    ASSERT_TRUE(r.ok()) << "step " << k << ": " << r.message;
    const State xm(r.x_minus);
    EXPECT_LE(std::abs(model.Guard(xm)), kGuardTolerance) << "step " << k;
    EXPECT_TRUE(model.GuardArmed(xm)) << "step " << k;
    EXPECT_GT(xm[0], 0.0);
    x = State(r.x_plus);
    EXPECT_LE(std::abs(model.Guard(x)), kGuardTolerance) << "step " << k;
  }
}

// Next to a grazing strike (beyond the psi fold) the guard theta1 + theta2, positive after
// mid-stance while the swing foot is under the ground line, falls through 0 as the foot comes
// up and rises through 0 at the strike 0.04 s later. One integrator step may span both roots:
// here at rtol 1e-13 the strike was missed and the step fell at t = 1.572. The rates at the
// step's ends show the dip; the strike is found inside, alike at every tolerance and by both
// steppers. Its rate is grad g . f = thetadot1 + thetadot2 at x_minus.
TEST(HybridStep, AStrikeHiddenInsideOneIntegratorStepIsFound) {
  const TorsoBiped model(TorsoBipedParams{.psi = 0.021122307687788427});
  const State x0 =
      model.Embed(Section(-0.06191987017281385, 0.28950076077843023, 0.246346793887094));
  const StepRecord ref = SimulateStep(model, x0, Options(1e-13));
  ASSERT_TRUE(ref.ok()) << ref.message;
  EXPECT_LT(ref.duration, 0.55);
  for (const double rtol : {1e-10, 1e-11, 1e-12}) {
    for (const IntegrationMethod m : {IntegrationMethod::kDop853, IntegrationMethod::kDopri5}) {
      Eigen::Matrix<double, 4, 4> J;  // the variational flow's steps differ: checked too
      const StepRecord runs[] = {SimulateStep(model, x0, Options(rtol, m)),
                                 SimulateStepWithJacobian(model, x0, Options(rtol, m), &J)};
      for (const StepRecord& r : runs) {
        ASSERT_TRUE(r.ok()) << "rtol " << rtol << ": " << r.message;
        // The period to the looser tolerance's global error (measured: 1.3e-10, DOPRI5 at 1e-10).
        EXPECT_NEAR(r.duration, ref.duration, 1e-9) << "rtol " << rtol;
        const State xm(r.x_minus);
        EXPECT_LE(std::abs(model.Guard(xm)), kGuardTolerance);
        EXPECT_TRUE(model.GuardArmed(xm));
        EXPECT_EQ(r.strike_rate, xm[2] + xm[3]);
        EXPECT_TRUE(r.strike_rate > 0.0 && r.strike_rate < 0.05);  // shallow: Table I's is 1.70
      }
    }
  }
}

// --- Failures ----------------------------------------------------------------------------------

// Too slow under UVPDW: thetadot_H is driven to 0, where Eq. (42) is singular. The step size
// collapses there; without the anticipation of the zero, the step reports the singularity
// (not an integrator failure, no throw, no NaN) at a time that both steppers agree on.
// Measured: both stop within ~1e-11 s.
TEST(HybridStep, TooSlowUnderUvpdwReportsTheSingularity) {
  const TorsoBiped model(WithControl(Control::kUvpdw));
  const Section z(-0.2, 0.1, -0.1);  // thetadot_H = 0.2 at the start, and falling
  std::vector<double> times;
  for (const IntegrationMethod m : {IntegrationMethod::kDop853, IntegrationMethod::kDopri5}) {
    StepRecord r;
    IntegratorOptions o = Options(1e-11, m);
    o.anticipate_failures = false;
    ASSERT_NO_THROW(r = SimulateStep(model, model.Embed(z), o)) << ToString(m);
    EXPECT_EQ(r.outcome, StepOutcome::kControllerSingularity) << ToString(m) << ": " << r.message;
    EXPECT_GT(r.duration, 0.0);
    EXPECT_LT(r.duration, IntegratorOptions{}.max_time);
    EXPECT_TRUE(AllFinite(r.x_minus)) << r.x_minus.transpose();
    // Next to the zero: thetadot_H ~ sqrt(2 c (t* - t)) with the step at round-off.
    EXPECT_LT(std::abs(r.x_minus[2] - r.x_minus[3]), 1e-6) << ToString(m);
    EXPECT_NE(r.message.find("thetadot_H"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(fmt::format("{:.6g}", r.duration)), std::string::npos) << r.message;
    times.push_back(r.duration);
  }
  EXPECT_NEAR(times[0], times[1], kStepperAgreement);
}

// A start whose thetadot_H crosses 0 inside an integrator step: the zero is located on the
// dense output (found by scanning slow starts: thetadot1 = -thetadot2 = 0.5 crosses rather
// than collapses); the located time converges with the tolerance.
// Without the anticipation, which ends this step earlier.
TEST(HybridStep, SingularityIsLocated) {
  const TorsoBiped model(WithControl(Control::kUvpdw));
  const Section z(-0.2, 0.5, -0.5);
  std::vector<double> times;
  for (const double rtol : {1e-11, 1e-12, 1e-13}) {
    IntegratorOptions o = Options(rtol);  // DOP853 alone (the stiff method: stiff_stance_test)
    o.anticipate_failures = o.stiff_switching = false;
    const StepRecord r = SimulateStep(model, model.Embed(z), o);
    ASSERT_EQ(r.outcome, StepOutcome::kControllerSingularity) << r.message;
    EXPECT_LT(std::abs(r.x_minus[2] - r.x_minus[3]), 1e-6);
    EXPECT_TRUE(AllFinite(r.x_minus));
    times.push_back(r.duration);
  }
  // Against the rtol 1e-13 time: at 1e-11 the error is ~1e-9 (measured 9.4e-10; one-ulp
  // changes of sin and cos were seen to move it by 2.5e-10), the integration's global error
  // over the slow approach to the crossing, where dt = d(thetadot_H) / (d thetadot_H / dt)
  // magnifies it.
  // A tolerance 10 times tighter shrinks it at least 3 times (measured: 18 times).
  const double err11 = std::abs(times[0] - times[2]), err12 = std::abs(times[1] - times[2]);
  EXPECT_LT(err11, 2e-9);
  EXPECT_LT(err12, err11 / 3);
  EXPECT_GT(times[0], 0.5);
}

// The same start with the anticipation of the zero (the default, sim/failure_approach.h): the
// collapse is recognised while thetadot_H is still ~2e-3, a few microseconds before the
// zero, with the same outcome and the value in the message. Measured (DOP853, DOPRI5):
// 923 and 1513 right-hand sides, against 1269 and 3002 to the step-size underflow (DOP853's
// predictive control reaches the underflow with few rejections: 2259 with the standard one).
TEST(HybridStep, AnticipatesTheSingularityOfACollapsingStep) {
  const TorsoBiped model(WithControl(Control::kUvpdw));
  const Section z(-0.2, 0.1, -0.1);
  for (const IntegrationMethod m : {IntegrationMethod::kDop853, IntegrationMethod::kDopri5}) {
    IntegratorOptions located = Options(1e-11, m);
    located.anticipate_failures = false;
    const StepRecord full = SimulateStep(model, model.Embed(z), located);
    const StepRecord r = SimulateStep(model, model.Embed(z), Options(1e-11, m));
    ASSERT_EQ(r.outcome, StepOutcome::kControllerSingularity) << ToString(m) << ": " << r.message;
    const double thH_dot = r.x_minus[2] - r.x_minus[3];
    EXPECT_GT(thH_dot, 0.0) << ToString(m);
    EXPECT_LT(thH_dot, 1e-2) << ToString(m);
    EXPECT_NEAR(r.duration, full.duration, 1e-5) << ToString(m);
    EXPECT_LT(r.rhs_evaluations, 0.8 * full.rhs_evaluations) << ToString(m);
    EXPECT_NE(r.message.find("thetadot_H"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(fmt::format("{:.6g}", r.duration)), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(fmt::format("anticipated: the failure function at {:.3g}", thH_dot)),
              std::string::npos)
        << r.message;
  }
}

// A stiff crawl into the singularity (psi = -0.2, R = 0.1: thetadot_H falls linearly to 0 at
// t = 1.207): DOP853 alone, anticipating it, ends it after 6544 right-hand sides (12629 with
// the variational equations) rather than ~56,000 (~86,000). The stiff method: stiff_stance_test.
TEST(HybridStep, AnticipatesTheSingularityOfAStiffCrawl) {
  TorsoBipedParams p = WithControl(Control::kUvpdw);
  p.psi = -0.2;
  p.R = 0.1;
  const TorsoBiped model(p);
  const State x0 = model.Embed(Section(-0.4, 1.3, -0.4));
  IntegratorOptions dop853 = Options(1e-11), located = Options(1e-11);
  dop853.stiff_switching = located.stiff_switching = false;
  located.anticipate_failures = false;
  const StepRecord full = SimulateStep(model, x0, located);
  ASSERT_EQ(full.outcome, StepOutcome::kControllerSingularity) << full.message;
  EXPECT_GT(full.rhs_evaluations, 40000);
  const StepRecord r = SimulateStep(model, x0, dop853);
  ASSERT_EQ(r.outcome, StepOutcome::kControllerSingularity) << r.message;
  EXPECT_LT(r.rhs_evaluations, 8000);
  EXPECT_LT(r.duration, full.duration);
  EXPECT_GT(r.duration, full.duration - 0.2);
  Eigen::Matrix4d jacobian;
  const StepRecord rj = SimulateStepWithJacobian(model, x0, dop853, &jacobian);
  ASSERT_EQ(rj.outcome, StepOutcome::kControllerSingularity) << rj.message;
  EXPECT_LT(rj.rhs_evaluations, 15000);
}

// A start on the singularity (thetadot_H = 0, where the flow is 0/0) fails at t = 0.
TEST(HybridStep, StartOnTheSingularityFailsAtOnce) {
  const TorsoBiped model(WithControl(Control::kUvpdw));
  const StepRecord r =
      SimulateStep(model, model.Embed(Section(-0.2, 1.0, 1.0)), IntegratorOptions{});
  EXPECT_EQ(r.outcome, StepOutcome::kControllerSingularity) << r.message;
  EXPECT_EQ(r.duration, 0.0);
  EXPECT_TRUE(AllFinite(r.x_minus));
  // Past it (thetadot_H < 0) likewise.
  const StepRecord r2 =
      SimulateStep(model, model.Embed(Section(-0.2, 1.0, 1.5)), IntegratorOptions{});
  EXPECT_EQ(r2.outcome, StepOutcome::kControllerSingularity) << r2.message;
  EXPECT_EQ(r2.duration, 0.0);
}

// A passive walker started too slowly falls backward: the hip comes down to the foot-circle
// height (theta1 = -pi/2), located.
TEST(HybridStep, PassiveWalkerFallsBackward) {
  const TorsoBiped model(WithControl(Control::kPassive));
  for (const IntegrationMethod m : {IntegrationMethod::kDop853, IntegrationMethod::kDopri5}) {
    const StepRecord r =
        SimulateStep(model, model.Embed(Section(-0.2, 0.1, -0.1)), Options(1e-11, m));
    EXPECT_EQ(r.outcome, StepOutcome::kFall) << r.message;
    EXPECT_GT(r.duration, 0.0);
    EXPECT_LT(r.duration, IntegratorOptions{}.max_time);
    ASSERT_TRUE(AllFinite(r.x_minus));
    EXPECT_NEAR(r.x_minus[0], -std::numbers::pi / 2,
                1e-10);  // backward, located to the event tolerance
    EXPECT_NE(r.message.find("pi/2"), std::string::npos) << r.message;
  }
}

// A time limit shorter than the step: no heel strike, reported at the limit exactly, with
// the state there (what a sampled trajectory of the full step shows at that time).
TEST(HybridStep, TimeLimitEndsTheStepAtTheLimit) {
  const TorsoBiped model{TorsoBipedParams{}};
  const State x0 = model.Embed(model.DefaultStart());
  struct At {
    double t;
    State x = State::Constant(std::numeric_limits<double>::quiet_NaN());
    bool done = false;
    double next() const { return done ? std::numeric_limits<double>::infinity() : t; }
    void operator()(double, const State& s) {
      x = s;
      done = true;
    }
  };
  for (const double limit : {1e-3, 0.3}) {
    IntegratorOptions o = Options(1e-12);
    o.max_time = limit;
    const StepRecord r = SimulateStep(model, x0, o);
    EXPECT_EQ(r.outcome, StepOutcome::kNoHeelStrike) << r.message;
    EXPECT_EQ(r.duration, limit);
    EXPECT_NE(r.message.find(fmt::format("{}", limit)), std::string::npos) << r.message;
    ASSERT_TRUE(AllFinite(r.x_minus));
    At at{limit};
    const StepRecord full = SimulateStep(model, x0, Options(1e-12), StepExtras{}, &at);
    ASSERT_TRUE(full.ok());
    ASSERT_TRUE(at.done);
    // The dense output (7th order) against an exact step, both at rtol 1e-12.
    EXPECT_TRUE(MatricesNear(r.x_minus, at.x, 1e-10, "state at the limit"));
  }
}

// A step that spends the integrator's whole step budget before the heel strike is the same
// stall as one that reaches the time limit: the record names it no_heel_strike where it is
// made, for every caller (scan, simulate, continuation). Any other integrator failure stays
// numerical. (Spending the budget for real takes 200,000 steps; the record is made from the
// stance's end as the loop leaves it.)
TEST(HybridStep, AStepOutOfIntegratorStepsIsAStall) {
  const TorsoBiped model{TorsoBipedParams{}};
  const State x0 = model.Embed(model.DefaultStart());
  internal::StanceEnd end;
  end.outcome = StepOutcome::kIntegratorFailure;
  end.t = 7.5;
  end.steps = internal::kMaxIntegrationSteps + 1;
  StepRecord stalled;
  internal::FillRecord(model, x0, x0, end, &stalled);
  EXPECT_EQ(stalled.outcome, StepOutcome::kNoHeelStrike);
  EXPECT_TRUE(stalled.outcome.physical());
  EXPECT_EQ(stalled.message,
            "no heel strike within 200000 integrator steps (t = 7.5 s): the gait "
            "stalls");
  end.steps = 10;
  StepRecord failed;
  internal::FillRecord(model, x0, x0, end, &failed);
  EXPECT_EQ(failed.outcome, StepOutcome::kIntegratorFailure);
  EXPECT_EQ(failed.message, "the integrator gave up at t = 7.5 after 10 steps");
}

// --- The monitor's refined minimum -------------------------------------------------------------

// The minimum of the monitor over a step, as refine_monitor_min finds it on the dense output,
// against a brute-force search: the monitor sampled every 2e-5 s (the sampler reads the same
// dense output). The sampled minimum lies above the true one by at most |m''| dt^2 / 8
// (|m''| < 100 here: 5e-9) and Brent's 40-bit search finds the true one to ~1e-12, so the two
// agree to 1e-8, and the refined value is never above the sampled one by more than round-off.
// The step's other results do not move. `interior`: the minimum lies inside the stance,
// between integrator steps, where the step ends alone miss it by more than 1e-6.
template <class M>
void ExpectRefinedMinimumIsTheTrueOne(const M& model, const typename M::State& x0, bool interior) {
  using X = typename M::State;
  struct Fine {
    const M* model;
    double dt = 2e-5, t_next = 0.0;
    double min = std::numeric_limits<double>::infinity();
    double next() const { return t_next; }
    void operator()(double, const X& x) {
      min = std::min(min, model->Monitor(x));
      t_next += dt;
    }
  } fine{&model};
  StepExtras refined;
  refined.refine_monitor_min = true;
  const StepRecord plain = SimulateStep(model, x0, Options(1e-11));
  const StepRecord r = SimulateStep(model, x0, Options(1e-11), refined, &fine);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LE(r.min_monitor, fine.min + 1e-14);
  EXPECT_LE(r.min_monitor, plain.min_monitor);
  if (interior) {
    EXPECT_NEAR(r.min_monitor, fine.min, 1e-8);
    EXPECT_LT(r.min_monitor, plain.min_monitor - 1e-6);
  } else {
    // At the step's end: the step ends have it (the search on the last step's dense output
    // may land a little lower, within its interpolation error), the samples not quite.
    EXPECT_NEAR(r.min_monitor, plain.min_monitor, 1e-9);
    EXPECT_LT(r.min_monitor, fine.min);
  }
  EXPECT_EQ(r.duration, plain.duration);
  EXPECT_EQ(r.x_plus, plain.x_plus);
}

TEST(HybridStep, RefinedMonitorMinimumIsTheTrueMinimumOfTheStep) {
  // The seed walker from its default start: thetadot_H is smallest at the heel strike.
  const TorsoBiped biped{TorsoBipedParams{}};
  {
    SCOPED_TRACE("torso_biped");
    ExpectRefinedMinimumIsTheTrueOne(biped, biped.Embed(biped.DefaultStart()), false);
  }
  // The rimless wheel vaults over its spoke: slowest mid-stance, at the top.
  const RimlessWheel wheel{RimlessWheelParams{}};
  {
    SCOPED_TRACE("rimless_wheel");
    ExpectRefinedMinimumIsTheTrueOne(wheel, wheel.Embed(wheel.DefaultStart()), true);
  }
  // Two phases (free knee, locked knee), each searched; slowest inside the first.
  const KneedWalker kneed{KneedWalkerParams{}};
  {
    SCOPED_TRACE("kneed_walker");
    ExpectRefinedMinimumIsTheTrueOne(kneed, kneed.Embed(kneed.DefaultStart()), true);
  }
}

// A non-finite start is a reported outcome, not a crash or an exception.
TEST(HybridStep, NonFiniteStartIsReported) {
  const TorsoBiped model{TorsoBipedParams{}};
  State x0 = model.Embed(model.DefaultStart());
  x0[2] = std::numeric_limits<double>::quiet_NaN();
  StepRecord r;
  ASSERT_NO_THROW(r = SimulateStep(model, x0, IntegratorOptions{}));
  EXPECT_TRUE(IsFailure(r.outcome));
  EXPECT_EQ(r.outcome, StepOutcome::kNonFinite) << ToString(r.outcome) << ": " << r.message;
}

// --- The sampler --------------------------------------------------------------------------------

// Samples come on the requested grid, in order, inside the step, and lie on the trajectory
// (compared with steps cut at the sample times by max_time).
TEST(HybridStep, SamplerReceivesTheTrajectoryOnItsGrid) {
  const TorsoBiped model{TorsoBipedParams{}};
  const State x0 = model.Embed(model.DefaultStart());
  struct Grid {
    double dt = 0.05, t_next = 0.0;
    std::vector<double> t;
    std::vector<State> x;
    double next() const { return t_next; }
    void operator()(double time, const State& s) {
      t.push_back(time);
      x.push_back(s);
      t_next += dt;
    }
  } grid;
  const StepRecord r = SimulateStep(model, x0, Options(1e-12), StepExtras{}, &grid);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(grid.t.size(), static_cast<std::size_t>(std::floor(r.duration / grid.dt)) + 1);
  EXPECT_TRUE(MatricesNear(grid.x.front(), x0, 1e-15, "first sample is the start"));
  for (std::size_t k = 1; k < grid.t.size(); k += 3) {
    EXPECT_NEAR(grid.t[k], k * grid.dt, 1e-15);
    IntegratorOptions o = Options(1e-12);
    o.max_time = grid.t[k];
    const StepRecord cut = SimulateStep(model, x0, o);
    EXPECT_TRUE(MatricesNear(grid.x[k], cut.x_minus, 1e-10, fmt::format("t = {}", grid.t[k])));
  }
}

// --- The variational flavour ----------------------------------------------------------------

// SimulateStepWithJacobian: the same step as SimulateStep, and d x_plus / d x0 equal to
// central differences of SimulateStep's x_plus (the saltation term and the reset's Jets
// included), at Table I and at another parameter set.
TEST(HybridStep, StepJacobianMatchesCentralDifferences) {
  struct Case {
    std::string name;
    TorsoBipedParams p;
    Section z;
  };
  for (const Case& c :
       {Case{"TableI", TorsoBipedParams{}, Section(-0.2, 1.0, -0.9)},
        Case{"Other", test_util::OtherParams(), Section(-0.15, 0.8, -0.8)},
        Case{"TableI passive", WithControl(Control::kPassive), Section(-0.2, 1.0, -0.9)}}) {
    const TorsoBiped model(c.p);
    const IntegratorOptions o = Options(kTightRtol);
    const State x0 = model.Embed(c.z);
    Eigen::Matrix4d J;
    const StepRecord rv = SimulateStepWithJacobian(model, x0, o, &J);
    const StepRecord r = SimulateStep(model, x0, o);
    ASSERT_TRUE(rv.ok()) << c.name << ": " << rv.message;
    ASSERT_TRUE(r.ok()) << c.name << ": " << r.message;
    EXPECT_NEAR(rv.duration, r.duration, 1e-10) << c.name;
    EXPECT_TRUE(MatricesNear(rv.x_plus, r.x_plus, 1e-10, c.name + " x_plus"));
    Eigen::Matrix4d fd;
    for (int j = 0; j < 4; ++j) {
      State xp = x0, xm = x0;
      xp[j] += kFdStep;
      xm[j] -= kFdStep;
      const StepRecord a = SimulateStep(model, xp, o), b = SimulateStep(model, xm, o);
      ASSERT_TRUE(a.ok() && b.ok()) << c.name << " perturbed " << j;
      fd.col(j) = (State(a.x_plus) - State(b.x_plus)) / (2 * kFdStep);
    }
    EXPECT_TRUE(MatricesNear(J, fd, kJacobianTolerance, c.name + " d x_plus / d x0"));
    RecordProperty(test_util::PropertyKey(c.name) + "_jacobian_error",
                   fmt::format("{:.3e}", (J - fd).lpNorm<Eigen::Infinity>()));
  }
}

}  // namespace
}  // namespace gaitcont
