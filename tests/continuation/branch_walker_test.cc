// Continuation on the walkers: branch points agree with independent gait solves (seed
// walker), and the simplest walker's period doubling and period-2 "limping" gait
// (Garcia 1998) are found where data/benchmarks/simplest_walker.yaml puts them.
#include <gtest/gtest.h>

#include <cmath>

#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/iterated_return_map.h"
#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"

namespace gaitcont {
namespace {

// Both the branch's corrector and the gait solver stop at ||P(z) - z|| <= 1e-12; with
// |(I - DP)^-1| <= 1 / (1 - 0.78) on these stable gaits the two fixed points differ by
// less than ~1e-11: 1e-10 is the accuracy required of located events, with that margin.
constexpr double kFixedPointAgreement = 1e-10;
// Figures are smooth functions of z (their relative change is below ~10 |dz|).
constexpr double kFigureAgreement = 1e-9;
// The specific resistance uses the input work of the central differences in p, which is
// second order in the step h ~ 1e-5 (relative error ~1e-10), see branch.h.
constexpr double kSpecificResistanceAgreement = 1e-8;
// The multipliers of the same DP at fixed points 1e-11 apart: eigenvalues of this
// well-separated spectrum move by about as much.
constexpr double kMultiplierAgreement = 1e-8;

TEST(SeedWalkerBranchTest, PointsAgreeWithIndependentGaitSolves) {
  auto map = MakeReturnMap("torso_biped");  // Table I
  ContinuationOptions o;
  o.parameter = "R";
  o.from = 0.25;
  o.to = 0.45;
  o.max_step = 0.02;
  const BranchSummary b = ContinueBranch(*map, o);
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  EXPECT_EQ(b.termination, BranchTermination::kReachedTo) << b.FullReport();
  ASSERT_GE(b.points.size(), 10u);
  for (std::size_t i :
       {std::size_t{0}, b.points.size() / 3, b.points.size() / 2, b.points.size() - 1}) {
    const BranchPoint& pt = b.points[i];
    auto other = MakeReturnMap("torso_biped");
    other->SetParameter("R", pt.parameter);
    GaitOptions go;  // from the default start by walking: independent of the branch
    go.fixed_point.jacobian = JacobianMethod::kExact;
    const GaitResult g = SolveGait(*other, go);
    ASSERT_TRUE(g.converged) << "R = " << pt.parameter;
    EXPECT_LE((pt.z - g.fixed_point.z).lpNorm<Eigen::Infinity>(), kFixedPointAgreement)
        << "R = " << pt.parameter;
    EXPECT_NEAR(pt.figures.speed, g.figures.speed, kFigureAgreement * g.figures.speed);
    EXPECT_NEAR(pt.figures.period, g.figures.period, kFigureAgreement * g.figures.period);
    EXPECT_NEAR(pt.figures.step_length, g.figures.step_length,
                kFigureAgreement * g.figures.step_length);
    EXPECT_NEAR(pt.figures.specific_resistance, g.figures.specific_resistance,
                kSpecificResistanceAgreement * g.figures.specific_resistance);
    const auto& mu = g.floquet()->multipliers;
    ASSERT_EQ(pt.multipliers.size(), mu.size());
    for (std::size_t k = 0; k < mu.size(); ++k) {
      EXPECT_NEAR(pt.multipliers[k].re, mu[k].re, kMultiplierAgreement);
      EXPECT_NEAR(pt.multipliers[k].im, mu[k].im, kMultiplierAgreement);
    }
    EXPECT_EQ(pt.stable, g.stable());
  }
  // UVPDW's specific resistance is tan(phi) exactly where Xdot_g > 0 ([UVPDW] Sec. V-A).
  for (const BranchPoint& pt : b.points) {
    EXPECT_NEAR(pt.figures.specific_resistance, std::tan(0.01), kSpecificResistanceAgreement)
        << "R = " << pt.parameter;
  }
}

// Beyond its fold in psi (0.0833) the seed walker's branch turns back with its heel strike
// ever more tangential, and ends by grazing: after mid-stance the swing foot comes up out of
// the ground line ever later and no longer clears it before the strike. The last gaits the
// continuation computes depend on the integrator's tolerance (the map's derivative grows like
// 1 / strike rate, and the steps stall); the grazing extrapolated from their strike rates does
// not: at rtol 1e-11 and 1e-13 the two estimates agree within their errors. (The end used to
// be a fall located where a step first missed the strike: psi = 0.0179, 0.0194, 0.0211 at rtol
// 1e-11, 1e-12, 1e-13; a denser branch at rtol 1e-11 puts the grazing at 0.017123.)
TEST(SeedWalkerBranchTest, TheBranchBeyondThePsiFoldEndsByGrazing) {
  double previous = 0.0, previous_error = -1.0;
  for (const double rtol : {1e-11, 1e-13}) {
    auto map = MakeReturnMap("torso_biped");  // Table I, psi = 0
    IntegratorOptions io = map->integrator();
    io.rtol = rtol;
    map->set_integrator(io);
    ContinuationOptions o;
    o.parameter = "psi";
    o.from = 0.0;
    o.to = 0.1;
    const BranchSummary b = ContinueBranch(*map, o);
    ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
    const auto folds = b.EventsOf(BranchEventType::kFold);
    ASSERT_EQ(folds.size(), 1u) << b.FullReport();
    EXPECT_NEAR(folds.front()->parameter, 0.08326656, 1e-8);
    const BranchEvent& end = b.events.back();
    EXPECT_EQ(b.termination, BranchTermination::kPhysicalEnd) << b.FullReport();
    EXPECT_EQ(EventName(end), "grazing") << b.FullReport();
    EXPECT_LT(end.bracket, 1e-5) << "rtol " << rtol;
    EXPECT_NEAR(end.parameter, 0.017123, 2e-5) << "rtol " << rtol;
    // The grazing lies beyond the last gait (the branch runs back towards smaller psi).
    EXPECT_LT(end.parameter, b.points.back().parameter);
    if (previous_error >= 0.0) {
      EXPECT_NEAR(end.parameter, previous, end.bracket + previous_error) << b.FullReport();
    }
    previous = end.parameter;
    previous_error = end.bracket;
  }
}

TEST(SeedWalkerBranchTest, NaturalAndArclengthGiveTheSameGaits) {
  auto map = MakeReturnMap("torso_biped");
  ContinuationOptions o;
  o.parameter = "l_T";
  o.from = 0.3;
  o.to = 0.4;
  o.max_step = 0.05;
  o.initial_step = 0.05;
  o.method = ContinuationMethod::kNaturalParameter;
  const BranchSummary natural = ContinueBranch(*map, o);
  ASSERT_TRUE(natural.IsSolutionUsable());
  // Natural steps land on 0.35 and 0.4 exactly; the arclength branch's last point is 0.4.
  ASSERT_EQ(natural.points.back().parameter, 0.4);
  o.method = ContinuationMethod::kPseudoArclength;
  const BranchSummary arc = ContinueBranch(*map, o);
  ASSERT_EQ(arc.points.back().parameter, 0.4);
  EXPECT_LE((arc.points.back().z - natural.points.back().z).lpNorm<Eigen::Infinity>(),
            kFixedPointAgreement);
}

TEST(SeedWalkerBranchTest, PeriodDoublingInTorsoLengthIsLocated) {
  auto map = MakeReturnMap("torso_biped");
  ContinuationOptions o;
  o.parameter = "l_T";
  o.from = 0.3;  // Table I: its gait is reached by walking from the default start
  o.to = 0.8;
  const BranchSummary b = ContinueBranch(*map, o);
  ASSERT_TRUE(b.IsSolutionUsable()) << b.FullReport();
  const auto pds = b.EventsOf(BranchEventType::kPeriodDoubling);
  ASSERT_EQ(pds.size(), 1u) << b.FullReport();
  const BranchEvent& pd = *pds.front();
  EXPECT_TRUE(pd.located);
  EXPECT_LE(pd.bracket, 1e-8);
  EXPECT_NEAR(pd.critical.re, -1.0, 1e-6);
  // Independent check: multipliers of gaits solved on either side of the located value.
  for (double side : {-1.0, 1.0}) {
    auto other = MakeReturnMap("torso_biped");
    other->SetParameter("l_T", pd.parameter + side * 1e-4);
    GaitOptions go;
    go.fixed_point.initial_guess = pd.z;
    go.fixed_point.jacobian = JacobianMethod::kExact;
    const GaitResult g = SolveGait(*other, go);
    ASSERT_TRUE(g.converged);
    EXPECT_EQ(g.stable(), side < 0) << "l_T = " << pd.parameter + side * 1e-4;
  }
}

// --- The simplest walker (Garcia, Chatterjee, Ruina, Coleman 1998) ---------------------
// data/benchmarks/simplest_walker.yaml:
//   stable_gait_gamma_0009_bhounsule2014: the stable gait at gamma = 0.009 (status
//     unverified location, reproduced to 8e-14), section (theta, thetadot, phidot);
//   stable_period1_upper_limit_text: gamma_max = 0.0151 (3 digits, Garcia Sec. 5.1 per a
//     transcription), checks.reproduced_flip_gamma = 0.0150884 (+-2e-7);
//   period_doubling_cascade.reproduced: period2_example_gamma_00155 theta_plus =
//     [0.2352361, 0.2429234], step_periods [3.83685, 3.97854], multipliers of the two-step
//     map [0.614274, 0.142142] (7/6 digits); period4_onset_gamma = 0.017669.
constexpr double kGammaStart = 0.009;
constexpr double kFlipReproduced = 0.0150884;
constexpr double kFlipReproducedUncertainty = 2e-7;
constexpr double kFlipGarcia = 0.0151;           // 3 digits: +-5e-5
constexpr double kPeriod4Reproduced = 0.017669;  // 5 digits: +-5e-7 (+ its own error)
constexpr double kLimpGamma = 0.0155;
constexpr double kLimpTheta[2] = {0.2352361, 0.2429234};
constexpr double kLimpStepPeriods[2] = {3.83685, 3.97854};
constexpr double kLimpMultipliers[2] = {0.614274, 0.142142};

SectionVector StableGait0009() {
  SectionVector z(3);
  z << 0.200310900544287, -0.199832473004977, -0.015822999948318;
  return z;
}

class SimplestWalkerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    map_ = MakeReturnMap("simplest_walker").release();
    ContinuationOptions o;
    o.parameter = "gamma";
    o.from = kGammaStart;
    o.to = 0.019;
    o.max_step = 0.0005;
    o.start_solver.initial_guess = StableGait0009();
    options_ = new ContinuationOptions(o);
    branch_ = new BranchSummary(ContinueBranch(*map_, o));
  }
  static void TearDownTestSuite() {
    delete branch_;
    delete options_;
    delete map_;
  }
  static ReturnMap* map_;
  static ContinuationOptions* options_;
  static BranchSummary* branch_;
};
ReturnMap* SimplestWalkerTest::map_ = nullptr;
ContinuationOptions* SimplestWalkerTest::options_ = nullptr;
BranchSummary* SimplestWalkerTest::branch_ = nullptr;

TEST_F(SimplestWalkerTest, StableGaitEndsInAPeriodDoublingWhereGarciaSays) {
  ASSERT_TRUE(branch_->IsSolutionUsable()) << branch_->FullReport();
  const auto pds = branch_->EventsOf(BranchEventType::kPeriodDoubling);
  ASSERT_EQ(pds.size(), 1u) << branch_->FullReport();
  const BranchEvent& pd = *pds.front();
  EXPECT_TRUE(pd.located);
  EXPECT_LE(pd.bracket, 1e-8);
  EXPECT_NEAR(pd.parameter, kFlipReproduced, kFlipReproducedUncertainty);
  EXPECT_NEAR(pd.parameter, kFlipGarcia, 5e-5);
  EXPECT_NEAR(pd.critical.re, -1.0, 1e-6);
  // Stable below, unstable above; no other event of the period-1 gait up to 0.019.
  for (const BranchPoint& pt : branch_->points) EXPECT_EQ(pt.stable, pt.parameter < pd.parameter);
  EXPECT_TRUE(branch_->EventsOf(BranchEventType::kFold).empty());
  EXPECT_TRUE(branch_->EventsOf(BranchEventType::kNeimarkSacker).empty());
}

TEST_F(SimplestWalkerTest, PeriodTwoBranchIsGarciasLimpingGait) {
  const auto pds = branch_->EventsOf(BranchEventType::kPeriodDoubling);
  ASSERT_EQ(pds.size(), 1u);
  const BranchSummary b2 = ContinuePeriodDoubled(*map_, *pds.front(), *options_);
  ASSERT_TRUE(b2.IsSolutionUsable()) << b2.FullReport();
  EXPECT_EQ(b2.period, 2);
  ASSERT_GE(b2.points.size(), 10u);
  auto one = map_->Clone();
  const IteratedReturnMap twice(map_->Clone(), 2);
  // Supercritical: the period-2 branch exists above the flip.
  for (const BranchPoint& pt : b2.points) {
    EXPECT_GT(pt.parameter, pds.front()->parameter);
    one->SetParameter("gamma", pt.parameter);
    const StepRecord r1 = one->Evaluate(pt.z);
    ASSERT_TRUE(r1.ok());
    // A fixed point of P o P (to the corrector's tolerance) and not of P.
    EXPECT_GT((r1.z_next - pt.z).lpNorm<Eigen::Infinity>(), 1e-4) << "gamma " << pt.parameter;
    EXPECT_LE(pt.residual, 1e-12);
    const StepRecord r2 = one->Evaluate(r1.z_next);
    ASSERT_TRUE(r2.ok());
    EXPECT_LE((r2.z_next - pt.z).lpNorm<Eigen::Infinity>(), 1e-11);
  }
  // Stable between the flip and the period-4 onset, where Garcia reports limping.
  const auto pd4 = b2.EventsOf(BranchEventType::kPeriodDoubling);
  ASSERT_EQ(pd4.size(), 1u) << b2.FullReport();
  EXPECT_NEAR(pd4.front()->parameter, kPeriod4Reproduced, 2e-6);
  for (const BranchPoint& pt : b2.points) {
    EXPECT_EQ(pt.stable, pt.parameter < pd4.front()->parameter) << "gamma " << pt.parameter;
  }
  // The limping gait at gamma = 0.0155, solved as a fixed point of P o P from the branch.
  const BranchPoint* nearest = &b2.points.front();
  for (const BranchPoint& pt : b2.points) {
    if (std::abs(pt.parameter - kLimpGamma) < std::abs(nearest->parameter - kLimpGamma)) {
      nearest = &pt;
    }
  }
  IteratedReturnMap limp(map_->Clone(), 2);
  limp.SetParameter("gamma", kLimpGamma);
  GaitOptions go;
  go.fixed_point.initial_guess = nearest->z;
  go.fixed_point.jacobian = JacobianMethod::kExact;
  const GaitResult g = SolveGait(limp, go);
  ASSERT_TRUE(g.converged);
  one->SetParameter("gamma", kLimpGamma);
  const StepRecord s1 = one->Evaluate(g.fixed_point.z);
  const double thetas[2] = {std::min(g.fixed_point.z[0], s1.z_next[0]),
                            std::max(g.fixed_point.z[0], s1.z_next[0])};
  EXPECT_NEAR(thetas[0], kLimpTheta[0], 1e-6);  // 7 digits given
  EXPECT_NEAR(thetas[1], kLimpTheta[1], 1e-6);
  EXPECT_NEAR(g.figures.period, kLimpStepPeriods[0] + kLimpStepPeriods[1], 2e-5);
  const auto& mu = g.floquet()->multipliers;  // the structural zero last
  EXPECT_NEAR(mu[0].abs, kLimpMultipliers[0], 2e-6);
  EXPECT_NEAR(mu[1].abs, kLimpMultipliers[1], 2e-6);
  EXPECT_TRUE(g.stable());
}

}  // namespace
}  // namespace gaitcont
