// The step-size control of DOP853 (sim/step_size_control.h): the standard proposal as
// Hairer's dopcor computes it, Gustafsson's predictive one by its formula, and the predictive
// control on an integration whose step must shrink steadily: fewer rejected trials, the
// same accuracy.
#include "gaitcont/sim/step_size_control.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "gaitcont/sim/dop853.h"

namespace gaitcont::sim {
namespace {

// Hairer's defaults: safe = 0.9, fac1 = 0.333, fac2 = 6, beta = 0, expo1 = 1/8.
StepSizeControl Hairer(bool predictive) { return {0.9, 0.333, 6.0, 0.0, 0.125, predictive}; }

double Standard(double h, double err) {
  return h / std::clamp(std::pow(err, 0.125) / 0.9, 1.0 / 6.0, 1.0 / 0.333);
}

TEST(StepSizeControl, TheStandardProposalIsHairersWithinItsFactors) {
  StepSizeControl c = Hairer(false);
  c.Reset();
  for (const double err : {1e-9, 1e-3, 0.2, 0.9, 1.0}) {
    EXPECT_NEAR(c.AfterAccept(0.01, err), Standard(0.01, err), 1e-17) << err;
  }
  EXPECT_DOUBLE_EQ(c.AfterAccept(0.01, 1e-30), 0.06);  // grows at most 6 times
  // A rejection shrinks by (err^(1/8) / safe), at most 3 times (1 / 0.333).
  EXPECT_NEAR(c.AfterReject(0.01, 2.0), 0.01 / (std::pow(2.0, 0.125) / 0.9), 1e-17);
  EXPECT_NEAR(c.AfterReject(0.01, 1e12), 0.01 * 0.333, 1e-17);
  // Backwards in time the sign is kept.
  EXPECT_NEAR(c.AfterAccept(-0.01, 0.2), -Standard(0.01, 0.2), 1e-17);
}

TEST(StepSizeControl, ThePredictiveProposalExtrapolatesTheErrorsTrend) {
  StepSizeControl p = Hairer(true);
  p.Reset();
  // The first accepted step has no history: the standard proposal.
  EXPECT_NEAR(p.AfterAccept(0.02, 0.05), Standard(0.02, 0.05), 1e-17);
  // The error grew from 0.05 to 0.6 on a smaller step: Gustafsson's factor
  // (h_prev / h) (err^2 / err_prev)^(1/8) / safe wins over the standard one.
  const double h = 0.015, err = 0.6;
  const double gustafsson = h / ((0.02 / h) * std::pow(err * err / 0.05, 0.125) / 0.9);
  ASSERT_LT(gustafsson, Standard(h, err));
  EXPECT_NEAR(p.AfterAccept(h, err), gustafsson, 1e-17);
  // A falling error: the standard proposal (the larger step) is not cut.
  EXPECT_NEAR(p.AfterAccept(0.01, 1e-4), Standard(0.01, 1e-4), 1e-17);
  // Reset forgets the history.
  p.Reset();
  EXPECT_NEAR(p.AfterAccept(h, err), Standard(h, err), 1e-17);
}

// y' = y^2, y(0) = 1: y = 1 / (1 - t) blows up at t = 1, and the step shrinks all the way.
TEST(StepSizeControl, PredictiveControlRejectsFewerTrialsOfAShrinkingStepAtTheSameAccuracy) {
  auto f = [](const std::array<double, 1>& y, std::array<double, 1>& dy, double) {
    dy[0] = y[0] * y[0];
  };
  constexpr double kEnd = 0.999;  // y = 1000
  auto run = [&](bool predictive, long* rejected, long* evaluations) {
    Dop853Options o;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    o.predictive = predictive;
    Dop853<1> s(o);
    s.Initialize(f, 0.0, {1.0});
    while (s.t() < kEnd) EXPECT_TRUE(s.Step(f));
    std::array<double, 1> y;
    s.Interpolate(f, kEnd, y);
    *rejected = s.rejected_steps();
    *evaluations = s.rhs_evaluations();
    return std::abs(y[0] * (1.0 - kEnd) - 1.0);  // relative error
  };
  long rej_std = 0, rej_pred = 0, ev_std = 0, ev_pred = 0;
  const double err_std = run(false, &rej_std, &ev_std);
  const double err_pred = run(true, &rej_pred, &ev_pred);
  // Measured: 58 -> 1 rejections (60 accepted steps either way), 1363 -> 736 right-hand sides;
  // relative errors 8.19e-9 and 8.22e-9 (the tolerance 1e-10 per step, amplified by the
  // blow-up's instability).
  EXPECT_LT(rej_pred, rej_std / 10) << rej_std << " -> " << rej_pred;
  EXPECT_LT(ev_pred, ev_std) << ev_std << " -> " << ev_pred;
  EXPECT_LT(err_std, 1e-7);
  EXPECT_LT(err_pred, 1.1 * err_std) << err_std << " " << err_pred;
}

}  // namespace
}  // namespace gaitcont::sim
