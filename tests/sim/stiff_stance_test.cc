// Stances of the seed walker with the stiff method switched in (IntegratorOptions::
// stiff_switching, sim/stiffness_switching.h) against DOP853 alone: a stance that never turns
// stiff is the same to the bit; the stiff gait next to the branch's end (psi = -0.2, R = 0.4,
// 1.6 s of its 2.57 s stance on the UVPDW law's slow manifold) maps to the same state, time
// and Jacobian at a fraction of the evaluations; a crawl into the singularity is cheap.

#include <gtest/gtest.h>

#include <cmath>

#include "gaitcont/model/torso_biped_model.h"
#include "gaitcont/sim/hybrid_step.h"

namespace gaitcont {
namespace {

using State = TorsoBiped::State;
using Section = TorsoBiped::Section;

IntegratorOptions Options(double rtol, bool stiff_switching) {
  IntegratorOptions o;
  o.rtol = rtol;
  o.atol = rtol / 10;
  o.stiff_switching = stiff_switching;
  return o;
}

TorsoBipedParams StiffGait() {
  TorsoBipedParams p;
  p.psi = -0.2;
  p.R = 0.4;
  return p;
}
// Its fixed point (`gaitcont gait --set psi=-0.2,R=0.4`).
const Section kStiffFixedPoint(-0.320915264693212, 0.895404418344830, 0.627151090824913);

TEST(StiffStance, AStanceThatNeverTurnsStiffIsDop853sToTheBit) {
  const TorsoBiped model{TorsoBipedParams{}};
  const State x0 = model.Embed(Section(-0.256199883799124, 0.854039551735478, 0.685335423694547));
  const StepRecord a = SimulateStep(model, x0, Options(1e-11, true));
  const StepRecord b = SimulateStep(model, x0, Options(1e-11, false));
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.x_plus, b.x_plus);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
  Eigen::Matrix4d ja, jb;
  ASSERT_TRUE(SimulateStepWithJacobian(model, x0, Options(1e-11, true), &ja).ok());
  ASSERT_TRUE(SimulateStepWithJacobian(model, x0, Options(1e-11, false), &jb).ok());
  EXPECT_EQ(ja, jb);
}

TEST(StiffStance, TheStiffGaitsStepAgreesWithDop853AtAFractionOfTheCost) {
  const TorsoBiped model(StiffGait());
  const State x0 = model.Embed(kStiffFixedPoint);
  // The reference: DOP853 alone at a tolerance 100 times tighter (its global error ~1e-12).
  StepExtras extras;  // as a gait's record: the monitor's minimum on the dense output
  extras.refine_monitor_min = true;
  const StepRecord ref = SimulateStep(model, x0, Options(1e-13, false), extras);
  const StepRecord dop = SimulateStep(model, x0, Options(1e-11, false), extras);
  const StepRecord sw = SimulateStep(model, x0, Options(1e-11, true), extras);
  ASSERT_TRUE(ref.ok() && dop.ok() && sw.ok()) << sw.message;
  // Both at rtol 1e-11 against the reference, the switched stepper as close as DOP853 alone
  // (measured: the state after the strike 9.4e-14 and 9.1e-14, the stance time -9.1e-12 and
  // -8.9e-12 s, the input work 4.4e-14 and 5.3e-14 relative, min thetadot_H 9e-14 both):
  // bounds about 10 times the measured errors.
  EXPECT_LT((sw.x_plus - ref.x_plus).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_LT((dop.x_plus - ref.x_plus).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_NEAR(sw.duration, ref.duration, 1e-10);
  EXPECT_NEAR(sw.input_work, ref.input_work, 1e-12 * std::abs(ref.input_work));
  EXPECT_NEAR(sw.min_monitor, ref.min_monitor, 1e-12);
  EXPECT_NEAR(dop.min_monitor, ref.min_monitor, 1e-12);
  // DOP853 alone takes 7813 right-hand sides (its step held at 1-4 ms by the law's stiff
  // decay, -2250 s^-1); switched, 5509 and about 70 Jacobians.
  EXPECT_LT(1.3 * sw.rhs_evaluations, dop.rhs_evaluations) << sw.rhs_evaluations;
  Eigen::Matrix4d jref, jsw;
  ASSERT_TRUE(SimulateStepWithJacobian(model, x0, Options(1e-13, false), &jref).ok());
  ASSERT_TRUE(SimulateStepWithJacobian(model, x0, Options(1e-11, true), &jsw).ok());
  // The step's Jacobian (largest entry 2.08): measured 5.2e-12 from the reference.
  EXPECT_LT((jsw - jref).lpNorm<Eigen::Infinity>(), 5e-11 * jref.lpNorm<Eigen::Infinity>())
      << (jsw - jref).lpNorm<Eigen::Infinity>() << " of " << jref.lpNorm<Eigen::Infinity>();
}

// The same crawl with the stiff method switched in (the default): it follows the slow
// manifold with steps the slow motion needs, so the zero itself is reached in a few thousand
// right-hand sides, anticipated or not (measured: 2504 and 2504; with the variational
// equations, their sensitivities in the error norm, 4238), at the time DOP853 locates it.
TEST(HybridStep, StiffMethodCrawlsToTheSingularityCheaply) {
  TorsoBipedParams p;
  p.psi = -0.2;
  p.R = 0.1;
  const TorsoBiped model(p);
  const State x0 = model.Embed(Section(-0.4, 1.3, -0.4));
  IntegratorOptions dop853 = Options(1e-11, false);
  dop853.anticipate_failures = false;
  const StepRecord reference = SimulateStep(model, x0, dop853);
  for (const bool anticipate : {false, true}) {
    IntegratorOptions o = Options(1e-11, true);
    o.anticipate_failures = anticipate;
    const StepRecord r = SimulateStep(model, x0, o);
    ASSERT_EQ(r.outcome, StepOutcome::kControllerSingularity) << r.message;
    EXPECT_LT(r.rhs_evaluations, 3000) << anticipate;
    // Both at the zero of thetadot_H, which the crawl approaches linearly in time: the times
    // agree to the integrations' global error there (measured 2.1e-9).
    EXPECT_NEAR(r.duration, reference.duration, 1e-8) << anticipate;
  }
  Eigen::Matrix4d jacobian;
  const StepRecord rj = SimulateStepWithJacobian(model, x0, Options(1e-11, true), &jacobian);
  ASSERT_EQ(rj.outcome, StepOutcome::kControllerSingularity) << rj.message;
  EXPECT_LT(rj.rhs_evaluations, 5000);
}

// A start whose thetadot_H crosses 0 inside a step (hybrid_step_test's SingularityIsLocated):
// with the stiff method switched in on the approach, the zero is located on its exact steps
// inside the step, within the 2e-9 that DOP853 at rtol 1e-11 is of DOP853 at 1e-13.
TEST(StiffStance, LocatesACrossingOfTheSingularity) {
  const TorsoBiped model{TorsoBipedParams{}};
  const State x0 = model.Embed(Section(-0.2, 0.5, -0.5));
  IntegratorOptions reference = Options(1e-13, false), o = Options(1e-11, true);
  reference.anticipate_failures = o.anticipate_failures = false;
  const StepRecord ref = SimulateStep(model, x0, reference);
  const StepRecord r = SimulateStep(model, x0, o);
  ASSERT_EQ(ref.outcome, StepOutcome::kControllerSingularity) << ref.message;
  ASSERT_EQ(r.outcome, StepOutcome::kControllerSingularity) << r.message;
  EXPECT_LT(std::abs(r.x_minus[2] - r.x_minus[3]), 1e-6);
  EXPECT_NEAR(r.duration, ref.duration, 2e-9);
}

}  // namespace
}  // namespace gaitcont
