// The seed walker's stance and gait against its invariants: energy (Eq. 20) with u = 0,
// E - M g tan(phi) X_g (Eq. 41) under UVPDW, Eq. (43) against Eq. (42), the specific
// resistance tan(phi) of the paper and the step length between contact points at the
// Table I gait (its fixed point from FindFixedPoint).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gaitcont/model/torso_biped_model.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/model_return_map.h"
#include "gaitcont/sim/hybrid_step.h"
#include "model/test_util.h"

namespace gaitcont {
namespace {

using test_util::MatricesNear;
using State = TorsoBiped::State;

// The bound asked for the invariants; the integration runs at rtol 1e-11 (IntegratorOptions
// default), so a drift above 1e-10 means the equations, not the integrator, are off.
constexpr double kInvariantTolerance = 1e-10;
// Eq. (43) integrates the same vector field as Eq. (42) through different code paths.
constexpr double kSameGaitTolerance = 1e-9;
// Specific resistance: the input work is a quadrature integrated at rtol 1e-11 and the step
// length a difference of CoM positions; 1e-9 leaves two orders.
constexpr double kSpecificResistanceTolerance = 1e-9;
// The step length at the fixed point: limited by the fixed point's residual (1e-12) times
// the map's sensitivity.
constexpr double kStepLengthTolerance = 1e-10;
// Energies computed two ways from the same state, O(100) J.
constexpr double kRoundOff = 1e-13;
// Sampling interval of the recorded trajectories (s): ~60 samples a step.
constexpr double kSampleDt = 0.01;

// Records the trajectory on a uniform grid (the sampler shape of sim/hybrid_step.h).
struct Recorder {
  double dt = kSampleDt;
  double t_next = 0.0;
  std::vector<double> t;
  std::vector<State> x;
  double next() const { return t_next; }
  void operator()(double time, const State& s) {
    t.push_back(time);
    x.push_back(s);
    t_next += dt;
  }
};

struct Trajectory {
  StepRecord record;
  Recorder samples;
};

Trajectory Simulate(const TorsoBipedParams& p, const TorsoBiped::Section& z,
                    const IntegratorOptions& options = {}) {
  const TorsoBiped model(p);
  StepExtras extras;
  extras.track_invariant = true;
  Trajectory run;
  run.record = SimulateStep(model, model.Embed(z), options, extras, &run.samples);
  return run;
}

// Starts that end in a heel strike for each parameter set and law (found by simulation):
// the model's default start for Table I, a slower one for the others.
TorsoBiped::Section StartFor(const std::string& name) {
  return name == "TableI" ? TorsoBiped(TorsoBipedParams{}).DefaultStart()
                          : TorsoBiped::Section(-0.15, 0.8, -0.8);
}

double Weight(const TorsoBipedParams& p) { return p.total_mass() * p.g; }

// The test's Eq. (41) invariant, E - M g tan(phi) X_g, from the library's Energy and CoM.
double Eq41Invariant(const TorsoBipedParams& p, const State& x) {
  return torso_biped::Energy<double>(p, x) -
         Weight(p) * std::tan(p.phi) * torso_biped::CenterOfMass<double>(p, x[0], x[1])[0];
}

// Max relative deviation of f over the samples and at the heel strike from f(x(0)).
template <class F>
double MaxRelativeDrift(const Trajectory& run, F&& f) {
  const double f0 = f(State(run.record.x_start));
  double drift = std::abs(f(State(run.record.x_minus)) - f0);
  for (const State& x : run.samples.x) drift = std::max(drift, std::abs(f(x) - f0));
  return drift / std::abs(f0);
}

// With u = 0 the energy of Eq. (20) is conserved over a stance, level or sloped, to a
// relative 1e-10: from the integrator's own tracking and from the sampled trajectory.
// The hand-expanded StanceFlow (two sincos of the half angles) against StanceFlowReference
// (M, h and the law composed from their readable pieces, a sine and cosine per angle), over
// states with |theta_i| < pi/2 and parameter sets with a torso offset, a slope, no torso and
// no feet, under each control law. The accelerations are O(10-100) rad/s^2 and both are
// computed in double from the same formulas rearranged: they agree to a few ulp of the
// largest term, 1e-12 relative leaves a margin of ~1000 ulp.
TEST(TorsoBipedStance, StanceFlowAgreesWithTheReferenceToRoundOff) {
  std::vector<TorsoBipedParams> sets(5);
  sets[1].psi = 0.37;
  sets[1].gamma = 0.05;
  sets[2].l_T = 0.0;
  sets[2].control = Control::kPassive;
  sets[3].R = 0.0;
  sets[3].psi = -0.2;
  sets[4].control = Control::kUvpdwU2;
  std::uint64_t seed = 12345;
  auto uniform = [&seed](double lo, double hi) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(seed >> 11) * 0x1.0p-53;
  };
  int compared = 0;
  for (const auto& p : sets) {
    const torso_biped::StanceConstants k(p);
    for (int i = 0; i < 200; ++i) {
      const torso_biped::Vec4<double> x(uniform(-1.5, 1.5), uniform(-1.5, 1.5), uniform(-3, 3),
                                        uniform(-3, 3));
      if (std::abs(x[2] - x[3]) < 0.05) continue;  // the UVPDW law is singular at thetadot_H = 0
      const torso_biped::Vec4<double> fast = torso_biped::StanceFlow(k, x);
      const torso_biped::Vec4<double> ref = torso_biped::StanceFlowReference(p, x);
      const double scale = std::max(1.0, ref.lpNorm<Eigen::Infinity>());
      EXPECT_LE((fast - ref).lpNorm<Eigen::Infinity>(), 1e-12 * scale)
          << "x = " << x.transpose() << ", psi = " << p.psi << ", R = " << p.R;
      ++compared;
    }
  }
  EXPECT_GT(compared, 900);
}

// The invariant the stance loop tracks (Eq. 41), expanded from the two sincos of StanceFlow,
// against the one composed from Energy (Eq. 20, mass matrix and potential) and CenterOfMass
// (Eq. 33): the same sums in another order, so equal to round-off (1e-12 of the terms'
// size, E and M g tan(phi) X_g both O(100) J here).
TEST(TorsoBipedStance, StanceInvariantAgreesWithTheEnergyToRoundOff) {
  std::vector<TorsoBipedParams> sets(4);
  sets[1].psi = 0.37;
  sets[1].gamma = 0.05;
  sets[2].control = Control::kPassive;
  sets[3].R = 0.0;
  sets[3].phi = 0.2;
  std::uint64_t seed = 777;
  auto uniform = [&seed](double lo, double hi) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(seed >> 11) * 0x1.0p-53;
  };
  for (const auto& p : sets) {
    const torso_biped::StanceConstants k(p);
    for (int i = 0; i < 200; ++i) {
      const torso_biped::Vec4<double> x(uniform(-1.5, 1.5), uniform(-1.5, 1.5), uniform(-3, 3),
                                        uniform(-3, 3));
      const double energy = torso_biped::Energy(p, x);
      const double work = p.control == Control::kPassive
                              ? 0.0
                              : p.total_mass() * p.g * std::tan(p.phi) *
                                    torso_biped::CenterOfMass(p, x[0], x[1])[0];
      const double scale = std::max({1.0, std::abs(energy), std::abs(work)});
      EXPECT_NEAR(torso_biped::StanceInvariant(k, x), energy - work, 1e-12 * scale)
          << "x = " << x.transpose() << ", psi = " << p.psi << ", R = " << p.R;
    }
  }
}

TEST(TorsoBipedStance, PassiveStanceConservesEnergy) {
  for (auto named : test_util::AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    auto& p = named.params;
    p.control = Control::kPassive;
    const Trajectory run = Simulate(p, StartFor(name));
    ASSERT_TRUE(run.record.ok()) << name << ": " << run.record.message;
    ASSERT_GT(run.samples.x.size(), 10u) << name;
    const double drift =
        MaxRelativeDrift(run, [&](const State& x) { return torso_biped::Energy<double>(p, x); });
    EXPECT_LE(drift, kInvariantTolerance) << name;
    EXPECT_LE(run.record.invariant_drift, kInvariantTolerance) << name;
    RecordProperty(name + "_energy_drift", fmt::format("{:.3e}", drift));
    // Not vacuous: the kinetic energy changes by a good part of itself over the stance.
    const double K0 = torso_biped::KineticEnergy<double>(p, State(run.record.x_start));
    const double K1 = torso_biped::KineticEnergy<double>(p, State(run.record.x_minus));
    EXPECT_GT(std::abs(K1 - K0), 1e-3 * K0) << name;
  }
}

// Under UVPDW (Eq. 42) E - M g tan(phi) X_g is constant over a stance (Eq. 41) to 1e-10,
// at Table I and at the other parameter sets, while E itself changes by the input work.
TEST(TorsoBipedStance, UvpdwStanceConservesEquation41) {
  for (const auto& named : test_util::AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    ASSERT_EQ(p.control, Control::kUvpdw);
    const Trajectory run = Simulate(p, StartFor(name));
    ASSERT_TRUE(run.record.ok()) << name << ": " << run.record.message;
    const double drift = MaxRelativeDrift(run, [&](const State& x) { return Eq41Invariant(p, x); });
    EXPECT_LE(drift, kInvariantTolerance) << name;
    EXPECT_LE(run.record.invariant_drift, kInvariantTolerance) << name;
    RecordProperty(name + "_eq41_drift", fmt::format("{:.3e}", drift));
    // The model's invariant is this one.
    const State x1(run.record.x_minus);
    EXPECT_NEAR(TorsoBiped(p).Invariant(x1), Eq41Invariant(p, x1),
                1e-12 * std::abs(Eq41Invariant(p, x1)));
    // Not vacuous: the energy itself grows (by M g tan(phi) Delta X_g) far beyond the tolerance.
    const State x0(run.record.x_start);
    const double E0 = torso_biped::Energy<double>(p, x0);
    EXPECT_GT(torso_biped::Energy<double>(p, x1) - E0, 1e3 * kInvariantTolerance * E0) << name;
  }
}

// Eq. (43) (u1 = 0, u2 = -u1 of Eq. 42) generates the same step: section state after the
// step, period and input work, from a transient start and from the default start walked on.
TEST(TorsoBipedStance, Equation43StepsLikeEquation42) {
  TorsoBipedParams p42, p43;
  p43.control = Control::kUvpdwU2;
  for (const TorsoBiped::Section& z :
       {TorsoBiped(p42).DefaultStart(), TorsoBiped::Section(-0.15, 0.8, -0.8),
        TorsoBiped::Section(-0.25, 1.2, -0.8)}) {
    const Trajectory a = Simulate(p42, z), b = Simulate(p43, z);
    ASSERT_TRUE(a.record.ok()) << a.record.message;
    ASSERT_TRUE(b.record.ok()) << b.record.message;
    const TorsoBiped model(p42);
    EXPECT_TRUE(MatricesNear(model.Project(State(b.record.x_plus)),
                             model.Project(State(a.record.x_plus)), kSameGaitTolerance,
                             "section state after the step"));
    EXPECT_NEAR(b.record.duration, a.record.duration, kSameGaitTolerance);
    EXPECT_NEAR(b.record.input_work, a.record.input_work, kSameGaitTolerance);
    EXPECT_GT(a.record.input_work, 0.1);  // the law does work: the comparison is not 0 = 0
  }
}

// The Table I gait, once for the tests below.
class TableIGait : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const ModelReturnMap<TorsoBiped> map(TorsoBipedParams{});
    summary_.emplace(FindFixedPoint(map, FixedPointOptions{}));
  }
  static void TearDownTestSuite() { summary_.reset(); }
  static inline std::optional<FixedPointSummary> summary_;
};

// Xdot_g > 0 on a trajectory; the specific resistance is tan(phi) then (Sec. V-A).
void ExpectSpecificResistanceIsTanPhi(const TorsoBipedParams& p, const TorsoBiped::Section& z,
                                      const std::string& what) {
  const Trajectory run = Simulate(p, z);
  ASSERT_TRUE(run.record.ok()) << what << ": " << run.record.message;
  ASSERT_GT(run.samples.x.size(), 10u);
  double min_xg_dot = std::numeric_limits<double>::infinity();
  for (const State& x : run.samples.x) {
    const Eigen::Matrix2d J = torso_biped::CenterOfMassJacobian<double>(p, x[0], x[1]);
    min_xg_dot = std::min(min_xg_dot, J.row(0).dot(x.tail<2>()));
  }
  ASSERT_GT(min_xg_dot, 0.0) << what << ": the CoM moved backwards, the identity does not apply";
  EXPECT_NEAR(run.record.specific_resistance(), std::tan(p.phi), kSpecificResistanceTolerance)
      << what;
  ::testing::Test::RecordProperty(
      test_util::PropertyKey(what) + "_specific_resistance_error",
      fmt::format("{:.3e}", run.record.specific_resistance() - std::tan(p.phi)));
}

TEST_F(TableIGait, FixedPointConverges) {
  ASSERT_TRUE(summary_->IsSolutionUsable()) << summary_->FullReport();
  EXPECT_LE(summary_->residual, FixedPointOptions{}.residual_tolerance);
}

TEST_F(TableIGait, SpecificResistanceIsTanPhi) {
  ASSERT_TRUE(summary_->IsSolutionUsable()) << summary_->message;
  const TorsoBiped::Section z = summary_->z;
  ExpectSpecificResistanceIsTanPhi(TorsoBipedParams{}, z, "fixed point");
  ExpectSpecificResistanceIsTanPhi(TorsoBipedParams{},
                                   TorsoBiped(TorsoBipedParams{}).DefaultStart(), "transient step");
  ExpectSpecificResistanceIsTanPhi(test_util::OtherParams(), TorsoBiped::Section(-0.15, 0.8, -0.8),
                                   "other parameters, transient step");
}

// For a period-1 gait the CoM advances by the distance between successive contact points,
// 2 R alpha + 2 (l - R) sin(alpha), alpha = theta1 at impact.
TEST_F(TableIGait, StepLengthIsTheContactPointDistance) {
  ASSERT_TRUE(summary_->IsSolutionUsable()) << summary_->message;
  const TorsoBipedParams p;
  const Trajectory run = Simulate(p, TorsoBiped::Section(summary_->z));
  ASSERT_TRUE(run.record.ok()) << run.record.message;
  const double alpha = run.record.x_minus[0];
  EXPECT_NEAR(run.record.figures.alpha, alpha, 0.0);
  const double contact = 2 * p.R * alpha + 2 * (p.l() - p.R) * std::sin(alpha);
  EXPECT_NEAR(run.record.figures.step_length, contact, kStepLengthTolerance);
  RecordProperty("step_length_error",
                 fmt::format("{:.3e}", run.record.figures.step_length - contact));
  EXPECT_NEAR(run.record.figures.contact_step_length, contact, kStepLengthTolerance);
  // The start is the mirror image of the heel strike: theta1(0+) = -alpha.
  EXPECT_NEAR(run.record.x_start[0], -alpha, kStepLengthTolerance);
}

// The step's energies: before impact the state's energy, after it the energy less the
// kinetic energy the impact took; in the new stance frame the potential moves by the frame's
// shift along the slope.
TEST(TorsoBipedStance, StepFiguresEnergies) {
  for (const auto& named : test_util::AllParamSets()) {
    [[maybe_unused]] const std::string& name = named.name;
    const auto& p = named.params;
    const Trajectory run = Simulate(p, StartFor(name));
    ASSERT_TRUE(run.record.ok()) << name << ": " << run.record.message;
    const State xm(run.record.x_minus), xp(run.record.x_plus);
    const TorsoBiped model(p);
    const double E = torso_biped::Energy<double>(p, xm);
    EXPECT_NEAR(run.record.figures.energy_minus, E, kRoundOff * E) << name;
    const double shift = model.ProgressCoordinate(xm) - model.ProgressCoordinate(xp);
    EXPECT_NEAR(run.record.figures.energy_plus,
                torso_biped::Energy<double>(p, xp) - Weight(p) * std::sin(p.gamma) * shift,
                kRoundOff * E)
        << name;
    EXPECT_GT(run.record.impact_energy_loss(), 0.0) << name;
    EXPECT_NEAR(run.record.figures.weight, Weight(p), 0.0);
  }
}

}  // namespace
}  // namespace gaitcont
