// Tests of the stiff stepper (sim/linearly_implicit_extrapolation.h) and of the switching
// stepper (sim/stiffness_switching.h) on problems with closed-form solutions: the order of
// the extrapolation, stiff linear decays, an explicit quadrature block, the state inside a step,
// the evaluation counts, and a switch to the stiff method and back.
#include "gaitcont/sim/linearly_implicit_extrapolation.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include "gaitcont/sim/stiffness_switching.h"

namespace gaitcont::sim {
namespace {

// y' = A y with A = V diag(-1, -lambda) V^-1 (a stiff decay when lambda is large), and a
// quadrature q' = y0^2 + y1^2 as an explicit block.
struct StiffLinear {
  Eigen::Matrix2d A;
  long calls = 0;
  explicit StiffLinear(double lambda) {
    Eigen::Matrix2d V;
    V << 1.0, 1.0, 0.5, -1.0;
    A = V * Eigen::Vector2d(-1.0, -lambda).asDiagonal() * V.inverse();
  }
  void operator()(const std::array<double, 3>& s, std::array<double, 3>& ds, double) {
    ++calls;
    const Eigen::Vector2d y(s[0], s[1]);
    const Eigen::Vector2d d = A * y;
    ds = {d[0], d[1], y.squaredNorm()};
  }
  void StateJacobian(const std::array<double, 3>&, Eigen::Matrix2d* J) const { *J = A; }
};

Eigen::Vector2d ExactLinear(const StiffLinear& p, const Eigen::Vector2d& y0, double t) {
  return (p.A * t).exp() * y0;
}

// The pendulum theta'' = -sin(theta): smooth, nonlinear, not stiff.
struct Pendulum {
  long calls = 0;
  void operator()(const std::array<double, 2>& s, std::array<double, 2>& ds, double) {
    ++calls;
    ds = {s[1], -std::sin(s[0])};
  }
  void StateJacobian(const std::array<double, 2>& s, Eigen::Matrix2d* J) const {
    *J << 0.0, 1.0, -std::cos(s[0]), 0.0;
  }
};

// One step of size h against the same step cut into 64 pieces (whose own error is ~1e-20).
double SingleStepError(double h) {
  Pendulum p;
  LinearlyImplicitExtrapolation<2, 2, 1> st;
  const std::array<double, 2> x0{1.0, 0.2};
  std::array<double, 2> fine = x0, one;
  for (int i = 0; i < 64; ++i) st.SingleStep(p, i * h / 64, fine, h / 64, fine);
  st.SingleStep(p, 0.0, x0, h, one);
  return std::hypot(one[0] - fine[0], one[1] - fine[1]);
}

TEST(LinearlyImplicitExtrapolation, SingleStepsConvergeAtTheMethodsOrder) {
  // Order K = 8: one step's error ~ C h^9, so halving h divides it by 2^9; the exponent is
  // approached from below at these steps (8.35 measured). The rate alone does not tell a
  // tableau one column short (order 7: 8.26), its error does: at h = 0.4, 5.9e-11 against
  // 1.3e-9 at order 7.
  const double e8 = SingleStepError(0.8), e4 = SingleStepError(0.4);
  EXPECT_NEAR(std::log2(e8 / e4), 9.0, 0.8) << e8 << " " << e4;
  EXPECT_LT(e4, 2e-10);
}

TEST(LinearlyImplicitExtrapolation, KeepsRoundOffToTheStepsChange) {
  // The tableau's weights sum to ~3400 in magnitude: extrapolating the states themselves left
  // an error floor of 2.5e-12 at h = 0.1; extrapolating the increments leaves 7e-15.
  EXPECT_LT(SingleStepError(0.1), 5e-14);
  EXPECT_LT(SingleStepError(0.05), 5e-14);
}

TEST(LinearlyImplicitExtrapolation, FollowsAStiffDecayWithStepsTheSlowModeNeeds) {
  // lambda = 1e4: an explicit method would need h < ~6e-4 over [0, 5], i.e. ~8000 steps.
  StiffLinear p(1e4);
  ExtrapolationOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.error_components = 2;
  LinearlyImplicitExtrapolation<3, 2, 1> st(o);
  const std::array<double, 3> s0{1.0, 2.0, 0.0};
  st.Initialize(p, 0.0, s0, 1e-4);
  while (st.t() < 5.0) ASSERT_TRUE(st.Step(p));
  const Eigen::Vector2d exact = ExactLinear(p, Eigen::Vector2d(1.0, 2.0), st.t());
  // The global error over the slow decay: a few tolerances of the state (|y| ~ 1e-2 at t = 5).
  EXPECT_NEAR(st.x()[0], exact[0], 1e-10);
  EXPECT_NEAR(st.x()[1], exact[1], 1e-10);
  EXPECT_LT(st.accepted_steps(), 200);
  // Each trial: sum_{n=1..8} (n - 1) = 28 evaluations; each accepted step one more (f at its
  // end), and one at the start.
  const long trials = st.accepted_steps() + st.rejected_steps();
  EXPECT_EQ(st.rhs_evaluations(), 1 + 28 * trials + st.accepted_steps());
  EXPECT_EQ(p.calls, st.rhs_evaluations());
  EXPECT_EQ(st.jacobian_evaluations(), st.accepted_steps());
}

TEST(LinearlyImplicitExtrapolation, IntegratesTheExplicitBlockAsAQuadrature) {
  // q(t) = integral of |y|^2, with y from the matrix exponential: at lambda = 3 (not stiff)
  // y = V diag(e^-t, e^-3t) V^-1 y0, so |y|^2 is a sum of exponentials; the quadrature is
  // checked against a fine trapezoidal sum of the exact solution.
  StiffLinear p(3.0);
  ExtrapolationOptions o;
  o.rtol = 1e-11;
  LinearlyImplicitExtrapolation<3, 2, 1> st(o);
  st.Initialize(p, 0.0, {1.0, -0.5, 0.0}, 1e-3);
  while (st.t() < 2.0) ASSERT_TRUE(st.Step(p));
  const double T = st.t();
  const int n = 200000;
  double q = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 0.5 : 1.0;
    q += w * ExactLinear(p, Eigen::Vector2d(1.0, -0.5), T * i / n).squaredNorm();
  }
  q *= T / n;
  // The trapezoidal sum's error: T h^2 |f''| / 12 ~ 2 (1e-5)^2 * 4 / 12 ~ 1e-10.
  EXPECT_NEAR(st.x()[2], q, 3e-10);
}

TEST(LinearlyImplicitExtrapolation, InterpolatesByAnExactStepFromTheStepsStart) {
  Pendulum p;
  LinearlyImplicitExtrapolation<2, 2, 1> st;
  st.Initialize(p, 0.0, {1.0, 0.2}, 0.05);
  ASSERT_TRUE(st.Step(p));
  const double t0 = st.t_prev(), t1 = st.t();
  std::array<double, 2> out, exact;
  st.Interpolate(p, t0, out);
  EXPECT_EQ(out, st.x_prev());
  st.Interpolate(p, t1, out);
  EXPECT_NEAR(out[0], st.x()[0], 1e-15);
  EXPECT_NEAR(out[1], st.x()[1], 1e-15);
  // Inside: the step from the last step's start with its f and Jacobian, 28 evaluations.
  const double tm = t0 + 0.37 * (t1 - t0);
  const long before = st.rhs_evaluations();
  st.Interpolate(p, tm, out);
  EXPECT_EQ(st.rhs_evaluations() - before, 28);
  st.SingleStep(p, t0, st.x_prev(), tm - t0, exact);
  EXPECT_EQ(out, exact);
  EXPECT_EQ(st.jacobian_evaluations(), 1);  // the step's, reused
}

TEST(LinearlyImplicitExtrapolation, GivesUpOnANonFiniteFlow) {
  // y' = 2 + sqrt(1 - y): y reaches 1 at a finite time, beyond which the flow is NaN. Trials
  // reaching past it are rejected; the step that is accepted just past 1 (the extrapolated
  // value can be, by 1.5e-8) has a NaN f at its end, and Step() returns false there.
  struct Edge {
    void operator()(const std::array<double, 2>& s, std::array<double, 2>& ds, double) const {
      ds = {2.0 + std::sqrt(1.0 - s[0]), 0.0};
    }
    void StateJacobian(const std::array<double, 2>& s, Eigen::Matrix2d* J) const {
      *J << -0.5 / std::sqrt(1.0 - s[0]), 0.0, 0.0, 0.0;
    }
  } f;
  LinearlyImplicitExtrapolation<2, 2, 1> st;
  st.Initialize(f, 0.0, {0.0, 0.0}, 0.01);
  bool failed = false;
  for (int i = 0; i < 100000 && !failed; ++i) failed = !st.Step(f);
  EXPECT_TRUE(failed);
  EXPECT_LE(st.x()[0], 1.0);  // the last good state
  EXPECT_TRUE(std::isfinite(st.x()[0]));
}

TEST(StiffnessSwitching, HandsAStiffDecayToTheStiffMethodAndAgrees) {
  StiffLinear p(1e4);
  Dop853Options d;
  d.rtol = 1e-10;
  d.atol = 1e-12;
  d.error_components = 2;
  ExtrapolationOptions e;
  e.rtol = d.rtol;
  e.atol = d.atol;
  e.error_components = 2;
  StiffnessSwitching<3, 2, 1> st(d, e);
  st.Initialize(p, 0.0, {1.0, 2.0, 0.0});
  while (st.t() < 5.0) ASSERT_TRUE(st.Step(p));
  EXPECT_TRUE(st.stiff());
  EXPECT_EQ(st.switches(), 1);
  const Eigen::Vector2d exact = ExactLinear(p, Eigen::Vector2d(1.0, 2.0), st.t());
  EXPECT_NEAR(st.x()[0], exact[0], 1e-10);
  EXPECT_NEAR(st.x()[1], exact[1], 1e-10);
  EXPECT_EQ(p.calls, st.rhs_evaluations());
  // DOP853 alone: held at h ~ 6e-4 by the stability bound over the whole interval.
  StiffLinear q(1e4);
  Dop853<3> alone(d);
  alone.Initialize(q, 0.0, {1.0, 2.0, 0.0});
  while (alone.t() < 5.0) ASSERT_TRUE(alone.Step(q));
  EXPECT_LT(5 * st.rhs_evaluations(), alone.rhs_evaluations());
}

TEST(StiffnessSwitching, GoesOnWithDop853WhereTheStiffMethodFailsAtOnce) {
  // A Jacobian that is NaN: every trial of the stiff method is rejected until it gives up.
  // DOP853, which still holds its last step, goes on alone, exactly as without the switch.
  struct NoJacobian : StiffLinear {
    using StiffLinear::StiffLinear;
    void StateJacobian(const std::array<double, 3>&, Eigen::Matrix2d* J) const {
      J->setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  };
  NoJacobian p(1e4), q(1e4);
  Dop853Options d;
  d.rtol = 1e-10;
  d.error_components = 2;
  StiffnessSwitching<3, 2, 1> st(d, {});
  Dop853<3> alone(d);
  st.Initialize(p, 0.0, {1.0, 2.0, 0.0});
  alone.Initialize(q, 0.0, {1.0, 2.0, 0.0});
  while (alone.t() < 0.5) {
    ASSERT_TRUE(st.Step(p));
    ASSERT_TRUE(alone.Step(q));
    EXPECT_EQ(st.t(), alone.t());
    EXPECT_EQ(st.t_prev(), alone.t_prev());
  }
  EXPECT_EQ(st.switches(), 1);
  EXPECT_FALSE(st.stiff());
  EXPECT_EQ(st.x(), alone.x());
  EXPECT_EQ(st.x_prev(), alone.x_prev());
  // Counted: DOP853's evaluations and those of the stiff method's failed attempt.
  EXPECT_EQ(st.rhs_evaluations(), p.calls);
  EXPECT_GT(st.rhs_evaluations(), alone.rhs_evaluations());
}

TEST(StiffnessSwitching, StaysWithDop853ToTheBitWhereNothingIsStiff) {
  Pendulum p, q;
  Dop853Options d;
  d.rtol = 1e-11;
  StiffnessSwitching<2, 2, 1> st(d, {});
  Dop853<2> alone(d);
  st.Initialize(p, 0.0, {1.0, 0.2});
  alone.Initialize(q, 0.0, {1.0, 0.2});
  for (int i = 0; i < 200; ++i) {
    ASSERT_TRUE(st.Step(p));
    ASSERT_TRUE(alone.Step(q));
  }
  EXPECT_EQ(st.switches(), 0);
  EXPECT_EQ(st.x(), alone.x());
  EXPECT_EQ(st.t(), alone.t());
  EXPECT_EQ(st.rhs_evaluations(), alone.rhs_evaluations());
}

TEST(StiffnessSwitching, ReturnsToDop853WhenTheStiffnessEnds) {
  // y0' = -k(t) (y0 - cos t) with k falling from 1e4 to 0.1 over [0, 4]: stiff, then not.
  struct Fading {
    static double K(double t) { return 1e4 * std::pow(1e-5, std::min(t, 4.0) / 4.0); }
    // t rides as the second component (t' = 1), so the flow is autonomous.
    void operator()(const std::array<double, 2>& s, std::array<double, 2>& ds, double) const {
      ds = {-K(s[1]) * (s[0] - std::cos(s[1])), 1.0};
    }
    void StateJacobian(const std::array<double, 2>& s, Eigen::Matrix2d* J) const {
      const double k = K(s[1]);
      const double dk = s[1] < 4.0 ? k * std::log(1e-5) / 4.0 : 0.0;
      *J << -k, -dk * (s[0] - std::cos(s[1])) - k * std::sin(s[1]), 0.0, 0.0;
    }
  } f;
  Dop853Options d;
  d.rtol = 1e-10;
  StiffnessSwitching<2, 2, 1> st(d, {1e-10, 1e-12});
  st.Initialize(f, 0.0, {1.0, 0.0});
  bool was_stiff = false;
  while (st.t() < 8.0) {
    ASSERT_TRUE(st.Step(f));
    was_stiff = was_stiff || st.stiff();
  }
  EXPECT_TRUE(was_stiff);
  EXPECT_FALSE(st.stiff());
  EXPECT_GE(st.switches(), 2);
}

}  // namespace
}  // namespace gaitcont::sim
