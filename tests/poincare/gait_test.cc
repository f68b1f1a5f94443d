// Periodic gaits of the seed walker: fixed points by Newton and Ceres, Floquet multipliers by
// finite differences and exactly, and the gait's figures.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/walk.h"

namespace gaitcont {
namespace {

// The solver's own convergence threshold on ||P(z) - z||_inf.
constexpr double kResidualTolerance = 1e-12;
// Two solvers converging to 1e-12 residual on a map whose DP - I has condition ~10 agree to
// about 1e-11; 1e-10 leaves a decade for the conditioning.
constexpr double kSolverAgreement = 1e-10;
// FD multipliers (h = 1.1e-5, truncation ~2e-8 in DP, docs/validation.md) against exact:
// measured 1.2e-8 at Table I; we claim 7 digits.
constexpr double kFdExactAgreement = 1e-7;
// Specific resistance equals tan(phi) exactly in theory; the input-work quadrature and the
// CoM progress are each integrated to rtol 1e-11.
constexpr double kSpecificResistanceTolerance = 1e-9;

std::unique_ptr<ReturnMap> TableOne() { return MakeReturnMap("torso_biped"); }

GaitResult Solve(const ReturnMap& map,
                 FixedPointSolverType solver = FixedPointSolverType::kNewton) {
  GaitOptions o;
  o.fixed_point.solver = solver;
  o.floquet_fd = true;
  o.floquet_exact = true;
  return SolveGait(map, o);
}

TEST(GaitTest, NewtonFindsTableOneGaitWithTinyResidual) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  ASSERT_TRUE(g.converged) << g.fixed_point.FullReport();
  EXPECT_LE(g.fixed_point.residual, kResidualTolerance);
  // Independent check of the residual: evaluate P once more.
  const StepRecord r = map->Evaluate(g.fixed_point.z);
  ASSERT_TRUE(r.ok());
  EXPECT_LE((r.z_next - g.fixed_point.z).lpNorm<Eigen::Infinity>(), kResidualTolerance);
  // The section: just after heel strike the new stance leg is behind the vertical.
  EXPECT_LT(g.fixed_point.z[0], 0.0);
  EXPECT_GT(g.figures.speed, 0.0);
  EXPECT_GT(g.figures.monitor_min, 0.0);  // the UVPDW law stays regular (paper, Fig. 8b)
}

TEST(GaitTest, NewtonAndCeresAgree) {
  auto map = TableOne();
  const GaitResult n = Solve(*map, FixedPointSolverType::kNewton);
  const GaitResult c = Solve(*map, FixedPointSolverType::kCeres);
  ASSERT_TRUE(n.converged) << n.fixed_point.FullReport();
  ASSERT_TRUE(c.converged) << c.fixed_point.FullReport();
  EXPECT_LE(c.fixed_point.residual, kResidualTolerance);
  EXPECT_LE((n.fixed_point.z - c.fixed_point.z).lpNorm<Eigen::Infinity>(), kSolverAgreement);
}

TEST(GaitTest, NewtonWithExactJacobianAgreesAndConvergesQuadratically) {
  auto map = TableOne();
  FixedPointOptions o;
  o.jacobian = JacobianMethod::kExact;
  o.warmup_steps = 3;  // start far enough to see several Newton steps
  const FixedPointSummary s = FindFixedPoint(*map, o);
  ASSERT_TRUE(s.IsSolutionUsable()) << s.FullReport();
  const FixedPointSummary ref = FindFixedPoint(*map, FixedPointOptions{});
  ASSERT_TRUE(ref.IsSolutionUsable());
  EXPECT_LE((s.z - ref.z).lpNorm<Eigen::Infinity>(), kSolverAgreement);
  // Quadratic convergence: once the residual is small, each step squares it (up to a
  // constant); e_{k+1} <= C e_k^2 with C well below 1e3 for this well-conditioned map.
  const auto& h = s.residual_history;
  ASSERT_GE(h.size(), 3u) << s.FullReport();
  for (std::size_t k = 0; k + 1 < h.size(); ++k) {
    if (h[k] < 1e-3 && h[k + 1] > 1e-13) {
      EXPECT_LE(h[k + 1], 1e3 * h[k] * h[k]) << s.FullReport();
    }
  }
}

// Newton with the exact Jacobian has DP at z* in hand when it converges: the gait's exact
// multipliers are its eigenvalues, bit for bit what a second evaluation at z* gives, at no
// map evaluation. A solve without it (finite differences) evaluates DP(z*) once.
TEST(GaitTest, ExactNewtonsLastJacobianGivesTheMultipliers) {
  auto map = TableOne();
  GaitOptions o;
  o.fixed_point.jacobian = JacobianMethod::kExact;
  const GaitResult g = SolveGait(*map, o);
  ASSERT_TRUE(g.converged) << g.fixed_point.FullReport();
  ASSERT_TRUE(g.floquet_exact && g.floquet_exact->ok);
  EXPECT_EQ(g.floquet_exact->map_evaluations, 0);
  EXPECT_EQ(g.fixed_point.exact_jacobian.rows(), 3);
  const FloquetResult again = ComputeFloquet(*map, g.fixed_point.z, FloquetMethod::kExact);
  ASSERT_TRUE(again.ok);
  EXPECT_EQ(again.map_evaluations, 1);
  EXPECT_EQ(g.floquet_exact->jacobian, again.jacobian);
  ASSERT_EQ(g.floquet_exact->multipliers.size(), again.multipliers.size());
  for (std::size_t i = 0; i < again.multipliers.size(); ++i) {
    EXPECT_EQ(g.floquet_exact->multipliers[i].re, again.multipliers[i].re);
    EXPECT_EQ(g.floquet_exact->multipliers[i].im, again.multipliers[i].im);
  }
  const GaitResult fd = SolveGait(*map, GaitOptions{});
  ASSERT_TRUE(fd.converged && fd.floquet_exact);
  EXPECT_EQ(fd.fixed_point.exact_jacobian.size(), 0);
  EXPECT_EQ(fd.floquet_exact->map_evaluations, 1);
}

TEST(GaitTest, BroydenFromANeighboursJacobianFindsTheSameGaitWithFewerMaps) {
  // The neighbour: Table I's gait and its exact DP. The target: psi 0.01 rad away, started
  // from the neighbour's fixed point, as the optimiser's warm starts are.
  auto map = TableOne();
  const GaitResult near = Solve(*map);
  ASSERT_TRUE(near.converged && near.floquet_exact && near.floquet_exact->ok);
  map->SetParameter("psi", map->GetParameter("psi") + 0.01);
  FixedPointOptions plain;
  plain.initial_guess = near.fixed_point.z;
  const FixedPointSummary newton = FindFixedPoint(*map, plain);
  FixedPointOptions broyden = plain;
  broyden.initial_jacobian = near.floquet_exact->jacobian;
  const FixedPointSummary b = FindFixedPoint(*map, broyden);
  ASSERT_TRUE(newton.IsSolutionUsable()) << newton.FullReport();
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  EXPECT_LE(b.residual, kResidualTolerance);
  EXPECT_LE((b.z - newton.z).lpNorm<Eigen::Infinity>(), kSolverAgreement);
  EXPECT_GT(b.broyden_iterations, 0) << b.FullReport();
  EXPECT_LT(b.map_evaluations, newton.map_evaluations) << b.FullReport() << newton.FullReport();
  // A useless initial Jacobian (DP = 0: plain iteration of P) still finds the gait: the
  // iterations that do not halve the residual hand over to Newton.
  FixedPointOptions poor = plain;
  poor.initial_jacobian = SectionMatrix::Zero(3, 3);
  const FixedPointSummary p = FindFixedPoint(*map, poor);
  ASSERT_TRUE(p.IsSolutionUsable()) << p.FullReport();
  EXPECT_LE((p.z - newton.z).lpNorm<Eigen::Infinity>(), kSolverAgreement);
  // With the exact Jacobian (a scan's warm starts): the Broyden iterations evaluate P alone,
  // against one map with the variational equations per Newton iteration; the same gait. A
  // useless start hands over to Newton with DP evaluated where Broyden stopped, and that DP
  // (at z*) is what the multipliers are computed from.
  FixedPointOptions exact = plain;
  exact.jacobian = JacobianMethod::kExact;
  const FixedPointSummary en = FindFixedPoint(*map, exact);
  exact.initial_jacobian = near.floquet_exact->jacobian;
  const FixedPointSummary eb = FindFixedPoint(*map, exact);
  ASSERT_TRUE(en.IsSolutionUsable() && eb.IsSolutionUsable()) << eb.FullReport();
  EXPECT_LE((eb.z - newton.z).lpNorm<Eigen::Infinity>(), kSolverAgreement);
  EXPECT_EQ(eb.broyden_iterations, eb.iterations) << eb.FullReport();
  EXPECT_EQ(eb.exact_jacobian.size(), 0);  // no DP at z*: the multipliers evaluate it
  SectionMatrix dp(3, 3);
  (void)map->EvaluateWithJacobian(en.z, &dp);
  EXPECT_EQ(en.exact_jacobian, dp);
  // DP = 2 I: J = I steps away from the fixed point of this stable map (z - F).
  exact.initial_jacobian = 2.0 * SectionMatrix::Identity(3, 3);
  const FixedPointSummary ep = FindFixedPoint(*map, exact);
  ASSERT_TRUE(ep.IsSolutionUsable()) << ep.FullReport();
  EXPECT_LE((ep.z - newton.z).lpNorm<Eigen::Infinity>(), kSolverAgreement);
  EXPECT_LT(ep.broyden_iterations, ep.iterations) << ep.FullReport();
  (void)map->EvaluateWithJacobian(ep.z, &dp);
  EXPECT_EQ(ep.exact_jacobian, dp);
  // A Jacobian of the wrong size or with a NaN is refused by name.
  FixedPointOptions bad = plain;
  bad.initial_jacobian = SectionMatrix::Zero(2, 2);
  EXPECT_THROW((void)FindFixedPoint(*map, bad), std::invalid_argument);
  bad.initial_jacobian = SectionMatrix::Constant(3, 3, std::nan(""));
  try {
    (void)FindFixedPoint(*map, bad);
    ADD_FAILURE() << "a NaN Jacobian was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("initial_jacobian"), std::string::npos) << e.what();
  }
}

TEST(GaitTest, FiniteDifferenceAndExactMultipliersAgree) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  ASSERT_TRUE(g.converged);
  ASSERT_TRUE(g.floquet_fd && g.floquet_fd->ok);
  ASSERT_TRUE(g.floquet_exact && g.floquet_exact->ok);
  ASSERT_EQ(g.floquet_fd->multipliers.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(g.floquet_fd->multipliers[i].re, g.floquet_exact->multipliers[i].re,
                kFdExactAgreement);
    EXPECT_NEAR(g.floquet_fd->multipliers[i].im, g.floquet_exact->multipliers[i].im,
                kFdExactAgreement);
  }
  EXPECT_LE((g.floquet_fd->jacobian - g.floquet_exact->jacobian).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_TRUE(g.stable());
  EXPECT_LT(g.max_multiplier_abs(), 1.0);
}

TEST(GaitTest, MultipliersAreEigenvaluesSortedByModulus) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  ASSERT_TRUE(g.converged);
  const FloquetResult& f = *g.floquet_exact;
  for (std::size_t i = 0; i + 1 < f.multipliers.size(); ++i) {
    EXPECT_GE(f.multipliers[i].abs, f.multipliers[i + 1].abs);
  }
  // Each reported multiplier is an eigenvalue: det(DP - mu I) ~ 0 relative to ||DP||^3.
  for (const auto& m : f.multipliers) {
    const Eigen::MatrixXcd A = f.jacobian.cast<std::complex<double>>() -
                               std::complex<double>(m.re, m.im) * Eigen::MatrixXcd::Identity(3, 3);
    EXPECT_LT(std::abs(A.determinant()), 1e-12 * std::pow(f.jacobian.norm() + 1.0, 3));
    EXPECT_NEAR(m.abs, std::hypot(m.re, m.im), 1e-15);
  }
}

TEST(GaitTest, ExactJacobianMatchesFiniteDifferencesAwayFromTheFixedPoint) {
  // The variational equations and saltation hold on any step, not only on the gait.
  auto map = TableOne();
  SectionVector z(3);
  z << -0.24, 0.9, 0.6;
  SectionMatrix DP(3, 3), FD(3, 3);
  ASSERT_TRUE(map->EvaluateWithJacobian(z, &DP).ok());
  long evals = 0;
  ASSERT_TRUE(FiniteDifferenceJacobian(*map, z, 1e-5, &FD, &evals));
  // Central differences at h = 1e-5: truncation ~ h^2 |P'''| ~ 1e-8 (docs/validation.md).
  EXPECT_LE((DP - FD).lpNorm<Eigen::Infinity>(), 1e-6) << "exact\n" << DP << "\nfd\n" << FD;
}

// IntegratorOptions::sensitivity_error_control. On (the default), DOP853 controls the step
// by the sensitivities' error too: DP at rtol 1e-11 is within 1.2e-12 of DP at rtol 1e-13
// (measured; |DP| = 1.5). Off, the step is controlled by the state's error alone and the
// sensitivities ride on the state's steps: the map with its Jacobian takes the plain map's
// steps (55 against 54: the event's landing differs; 76 with the sensitivities in the norm),
// P(z*) is the plain map's to 2e-13, and DP is within 2.5e-11 of the tight one (1e-10 leaves
// a margin of 4).
TEST(GaitTest, SensitivitiesOutOfTheErrorNormRideOnTheStatesSteps) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  ASSERT_TRUE(g.converged);
  const SectionVector& z = g.fixed_point.z;
  IntegratorOptions io = map->integrator();
  SectionMatrix controlled(3, 3), riding(3, 3), tight(3, 3);
  const StepRecord c = map->EvaluateWithJacobian(z, &controlled);
  io.sensitivity_error_control = false;
  map->set_integrator(io);
  const StepRecord r = map->EvaluateWithJacobian(z, &riding);
  const StepRecord plain = map->Evaluate(z);
  ASSERT_TRUE(c.ok() && r.ok() && plain.ok());
  EXPECT_LE(r.integration_steps, plain.integration_steps + 2);
  EXPECT_GT(c.integration_steps, r.integration_steps + 5);
  EXPECT_LE((r.z_next - plain.z_next).lpNorm<Eigen::Infinity>(), 1e-11);
  io.sensitivity_error_control = true;
  io.rtol = 1e-13;
  io.atol = 1e-15;
  map->set_integrator(io);
  ASSERT_TRUE(map->EvaluateWithJacobian(z, &tight).ok());
  EXPECT_LE((controlled - tight).lpNorm<Eigen::Infinity>(), 1e-11) << controlled << "\n" << tight;
  EXPECT_LE((riding - tight).lpNorm<Eigen::Infinity>(), 1e-10) << riding << "\n" << tight;
}

TEST(GaitTest, SpecificResistanceIsTanPhiAtTableOne) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  ASSERT_TRUE(g.converged);
  EXPECT_NEAR(g.figures.specific_resistance, std::tan(map->GetParameter("phi")),
              kSpecificResistanceTolerance);
  // Speed is step length over period (Eq. 24), and the step length is the contact-point
  // distance 2 R alpha + 2 (l - R) sin(alpha) on a period-1 gait.
  EXPECT_DOUBLE_EQ(g.figures.speed, g.figures.step_length / g.figures.period);
  const double R = map->GetParameter("R"), l = map->GetParameter("a") + map->GetParameter("b");
  EXPECT_NEAR(g.figures.step_length,
              2 * R * g.figures.alpha + 2 * (l - R) * std::sin(g.figures.alpha), 1e-10);
  EXPECT_NEAR(g.figures.alpha, -g.fixed_point.z[0], 1e-10);  // symmetric gait
  EXPECT_GT(g.figures.impact_energy_loss, 0.0);
  // Energy balance over the period: the hip's work replaces what the impact takes.
  EXPECT_NEAR(g.figures.input_work, g.figures.impact_energy_loss, 1e-9);
}

TEST(GaitTest, WithoutRecordExtrasTheSolversLastStepIsTheRecord) {
  auto map = TableOne();
  GaitOptions full;  // finite-difference Newton: its last map is the plain map at z*
  const GaitResult a = SolveGait(*map, full);
  GaitOptions lean = full;
  lean.record_extras = false;
  const GaitResult b = SolveGait(*map, lean);
  ASSERT_TRUE(a.converged && b.converged);
  ASSERT_EQ(a.fixed_point.z, b.fixed_point.z);
  // The same step from the same z* by the same integrator: the same figures to the bit.
  EXPECT_EQ(b.figures.period, a.figures.period);
  EXPECT_EQ(b.figures.speed, a.figures.speed);
  EXPECT_EQ(b.figures.step_length, a.figures.step_length);
  EXPECT_EQ(b.figures.input_work, a.figures.input_work);
  EXPECT_EQ(b.record.z_next, b.fixed_point.record.z_next);
  // What only the extra step gives: the invariant's drift (tracked, nonzero at rtol 1e-11)
  // and the monitor's minimum on the dense output, at or below the one at the steps.
  EXPECT_GT(a.figures.invariant_drift, 0.0);
  EXPECT_EQ(b.figures.invariant_drift, 0.0);
  EXPECT_LE(a.figures.monitor_min, b.figures.monitor_min);
  EXPECT_NEAR(a.figures.monitor_min, b.figures.monitor_min, 1e-3 * b.figures.monitor_min);
}

TEST(GaitTest, EquationFortyThreeTwinHasTheSameGaitAndMultipliers) {
  auto a = TableOne();
  auto b = TableOne();
  b->SetChoice("control", "uvpdw_u2");
  const GaitResult ga = Solve(*a), gb = Solve(*b);
  ASSERT_TRUE(ga.converged && gb.converged);
  EXPECT_LE((ga.fixed_point.z - gb.fixed_point.z).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_NEAR(ga.figures.speed, gb.figures.speed, 1e-10);
  EXPECT_NEAR(ga.figures.specific_resistance, gb.figures.specific_resistance, 1e-10);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(ga.floquet_exact->multipliers[i].re, gb.floquet_exact->multipliers[i].re, 1e-9);
  }
}

TEST(GaitTest, FiftyStepsFromTheFixedPointStayOnIt) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  ASSERT_TRUE(g.converged);
  WalkOptions wo;
  wo.steps = 50;
  const WalkResult w = Walk(*map, g.fixed_point.z, wo);
  ASSERT_TRUE(w.completed);
  for (const auto& r : w.steps) {
    // A stable gait damps the 1e-13 residual: every step stays within 1e-11 of z*.
    EXPECT_LE((r.z_next - g.fixed_point.z).lpNorm<Eigen::Infinity>(), 1e-11);
  }
}

TEST(GaitTest, TrajectoriesBeyondTheRowLimitAreEstimatedFromTheFirstStep) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  ASSERT_TRUE(g.converged);
  WalkOptions wo;
  wo.steps = 20;  // 20 x 10 s (the step-time limit) / 0.01 s: 2e4 rows, no walk needed
  EXPECT_FALSE(TrajectoryBeyondLimit(*map, g.fixed_point.z, wo));
  wo.steps = 40;
  wo.sample_dt = 1e-6;  // 40 steps of the period sampled every microsecond: 4.2e7 rows
  const auto beyond = TrajectoryBeyondLimit(*map, g.fixed_point.z, wo);
  ASSERT_TRUE(beyond);
  EXPECT_NEAR(beyond->step_duration, g.figures.period, 1e-9);  // the first step: the period
  EXPECT_DOUBLE_EQ(beyond->rows, 40 * beyond->step_duration / 1e-6);
  wo.steps = 9;  // 9 periods every microsecond: 9.4e6 rows, within the limit after the walk
  EXPECT_FALSE(TrajectoryBeyondLimit(*map, g.fixed_point.z, wo));
}

TEST(GaitTest, PerturbationShrinksAtTheRateOfTheLargestMultiplier) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  ASSERT_TRUE(g.converged);
  const FloquetResult& f = *g.floquet_exact;
  const double mu = f.multipliers.front().re;  // real, dominant (0.646 at Table I)
  ASSERT_EQ(f.multipliers.front().im, 0.0);
  // Perturb along the dominant eigenvector; the deviation then scales by mu each step.
  Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(f.jacobian));
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(es.eigenvalues()[i].real() - mu) < 1e-12) k = i;
  }
  const Eigen::VectorXd v = es.eigenvectors().col(k).real().normalized();
  constexpr double kEps = 1e-6;  // small enough that the quadratic term (~eps^2) is negligible
  SectionVector z = g.fixed_point.z + kEps * SectionVector(v);
  double prev = kEps;
  for (int step = 0; step < 5; ++step) {
    const StepRecord r = map->Evaluate(z);
    ASSERT_TRUE(r.ok());
    const double dev = (r.z_next - g.fixed_point.z).norm();
    // The ratio is mu up to the nonlinear term O(dev) and the 1e-13 residual over dev.
    EXPECT_NEAR(dev / prev, std::abs(mu), 1e-4) << "step " << step;
    prev = dev;
    z = r.z_next;
  }
}

TEST(GaitTest, BothIntegratorsGiveTheSameGait) {
  auto a = TableOne();
  auto b = TableOne();
  IntegratorOptions io;
  io.method = IntegrationMethod::kDopri5;
  io.rtol = 1e-12;
  b->set_integrator(io);
  const GaitResult ga = Solve(*a), gb = Solve(*b);
  ASSERT_TRUE(ga.converged && gb.converged);
  // Each integrator's global error at its tolerance is ~1e-10 over a step.
  EXPECT_LE((ga.fixed_point.z - gb.fixed_point.z).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_NEAR(ga.floquet_exact->max_abs, gb.floquet_exact->max_abs, 1e-8);
}

TEST(GaitTest, UnstableOrMissingGaitsEndWithAReasonInBoundedTime) {
  // phi = 0 with UVPDW is passive level walking: no energy input, no gait.
  auto map = TableOne();
  map->SetParameter("phi", 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  const GaitResult g = Solve(*map);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(g.converged);
  EXPECT_FALSE(g.fixed_point.message.empty());
  EXPECT_LT(seconds, 10.0);
  // A far guess is reported, not thrown.
  auto map2 = TableOne();
  GaitOptions o;
  SectionVector far(3);
  far << -1.2, 0.01, -5.0;
  o.fixed_point.initial_guess = far;
  const GaitResult g2 = SolveGait(*map2, o);
  EXPECT_FALSE(g2.converged);
  EXPECT_NE(g2.fixed_point.termination, FixedPointTermination::kConverged);
  EXPECT_FALSE(g2.fixed_point.message.empty());
}

TEST(GaitTest, BadOptionsAreRefusedNamingTheField) {
  auto map = TableOne();
  FixedPointOptions o;
  o.max_iterations = 0;
  try {
    (void)FindFixedPoint(*map, o);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_iterations"), std::string::npos) << e.what();
  }
  FixedPointOptions o2;
  o2.initial_guess = SectionVector::Zero(2);
  EXPECT_THROW((void)FindFixedPoint(*map, o2), std::invalid_argument);
  IntegratorOptions io;
  io.rtol = -1;
  try {
    map->set_integrator(io);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rtol"), std::string::npos);
  }
}

TEST(GaitTest, SummaryReportsDescribeTheSolve) {
  auto map = TableOne();
  const GaitResult g = Solve(*map);
  const std::string brief = g.fixed_point.BriefReport();
  EXPECT_NE(brief.find("converged"), std::string::npos) << brief;
  const std::string full = g.fixed_point.FullReport();
  EXPECT_NE(full.find("residual history"), std::string::npos);
  EXPECT_GT(g.fixed_point.map_evaluations, g.fixed_point.iterations);
  EXPECT_EQ(g.fixed_point.residual_history.size(),
            static_cast<std::size_t>(g.fixed_point.iterations) + 1);
}

}  // namespace
}  // namespace gaitcont
