// Multi-phase steps (sim/hybrid_step.h) on a model whose answer is known: the simplest walker
// with its step split in two by an event that changes nothing (the stance leg passing the
// slope normal, theta = 0, with the identity as reset). The split step is the same map, so
// its result, its exact Jacobian (two saltations and two reset Jacobians chained) and its
// multipliers must equal the unsplit ones. Also the model concept's per-requirement checks
// (model/hybrid_model.h) on models that miss something.

#include <gtest/gtest.h>

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "gaitcont/model/simplest_walker.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/model_return_map.h"
#include "gaitcont/sim/hybrid_step.h"
#include "model/test_util.h"

namespace gaitcont {
namespace {

using test_util::MatricesNear;

// The split and the unsplit step integrate the same flow with different step sequences (the
// split one restarts at theta = 0): they agree to the integration's global error, ~1e-12 at
// rtol 1e-12 over a step of tau ~ 4; 1e-10 leaves a margin of 100.
constexpr double kSameMap = 1e-10;
// The exact Jacobians: the same variational equations, the same error: ~1e-11 relative to
// entries ~1; 1e-9.
constexpr double kSameJacobian = 1e-9;

// The simplest walker, its step split at theta = 0 (phase 0: from heel strike until the
// stance leg passes the slope normal; phase 1: until heel strike).
class SplitSimplestWalker {
 public:
  using Params = SimplestWalkerParams;
  static constexpr const char* kName = "split_simplest_walker";
  static constexpr int kStateDim = 4, kSectionDim = 3, kQuadratureDim = 0, kNumFailures = 1;
  static constexpr int kNumPhases = 2;
  using State = SimplestWalker::State;
  using Section = SimplestWalker::Section;

  explicit SplitSimplestWalker(const Params& p) : w_(p) {}
  const Params& params() const { return w_.params(); }
  static std::vector<std::string> SectionNames() { return SimplestWalker::SectionNames(); }
  static std::string SectionDescription() { return SimplestWalker::SectionDescription(); }
  static std::vector<std::string> TrajectoryColumns() {
    return SimplestWalker::TrajectoryColumns();
  }
  std::vector<double> TrajectoryRow(const State& x, double o) const {
    return w_.TrajectoryRow(x, o);
  }

  template <class T>
  Eigen::Matrix<T, 4, 1> Flow(const Eigen::Matrix<T, 4, 1>& x, int) const {
    return w_.Flow<T>(x);
  }
  // Phase 0 ends where theta crosses 0 downwards (-theta upwards).
  double Guard(const State& x, int phase) const { return phase == 0 ? -x[0] : w_.Guard(x); }
  Eigen::Matrix<double, 1, 4> GuardGradient(const State& x, int phase) const {
    return phase == 0 ? Eigen::Matrix<double, 1, 4>(-1.0, 0.0, 0.0, 0.0) : w_.GuardGradient(x);
  }
  // Phase 1 starts at theta = 0 (to the event tolerance): the heel strike needs theta < 0.
  bool GuardArmed(const State& x, int phase) const { return phase == 0 || w_.GuardArmed(x); }
  template <class T>
  Eigen::Matrix<T, 4, 1> Reset(const Eigen::Matrix<T, 4, 1>& x, int phase) const {
    return phase == 0 ? x : w_.Reset<T>(x);
  }

  std::array<double, 1> FailureValues(const State& x) const { return w_.FailureValues(x); }
  StepOutcome FailureOutcome(int k) const { return w_.FailureOutcome(k); }
  const char* FailureText(int k) const { return w_.FailureText(k); }
  Eigen::Matrix<double, 0, 1> Integrands(const State&) const { return {}; }
  double Invariant(const State& x) const { return w_.Invariant(x); }
  double Monitor(const State& x) const { return w_.Monitor(x); }
  double ProgressCoordinate(const State& x) const { return w_.ProgressCoordinate(x); }
  State Embed(const Section& z) const { return w_.Embed(z); }
  Eigen::Matrix<double, 4, 3> EmbedJacobian() const { return w_.EmbedJacobian(); }
  Section Project(const State& x) const { return w_.Project(x); }
  Eigen::Matrix<double, 3, 4> ProjectJacobian() const { return w_.ProjectJacobian(); }
  Section DefaultStart() const { return w_.DefaultStart(); }
  StepFigures Figures(const State& a, const State& b, const State& c) const {
    return w_.Figures(a, b, c);
  }

 private:
  SimplestWalker w_;
};

static_assert(CheckModel<SplitSimplestWalker>());

// --- Models that miss something: each requirement is its own concept ---
struct Empty {};
struct OnlyDimensions {
  static constexpr int kStateDim = 2, kSectionDim = 1, kQuadratureDim = 0, kNumFailures = 0;
};
// A one-phase model that declares two phases: its flow, guard and reset lack the phase.
struct SimplestAsTwoPhases : SimplestWalker {
  using SimplestWalker::SimplestWalker;
  static constexpr int kNumPhases = 2;
};
// Dimensions beyond the records' storage (kMaxStateDim, kMaxSectionDim) or inconsistent.
struct TenStates {
  static constexpr int kStateDim = 10, kSectionDim = 3, kQuadratureDim = 0, kNumFailures = 0;
};
struct SevenSections {
  static constexpr int kStateDim = 8, kSectionDim = 7, kQuadratureDim = 0, kNumFailures = 0;
};
struct SectionBeyondState {
  static constexpr int kStateDim = 2, kSectionDim = 3, kQuadratureDim = 0, kNumFailures = 0;
};
namespace req = model_requirements;
static_assert(!HybridModel<Empty> && !req::HasDimensions<Empty> && !req::HasName<Empty>);
static_assert(req::HasDimensions<OnlyDimensions> && !req::HasTypes<OnlyDimensions>);
static_assert(req::HasDimensionsInRange<OnlyDimensions>);
static_assert(req::HasDimensions<TenStates> && !req::HasDimensionsInRange<TenStates>);
static_assert(!req::HasDimensionsInRange<SevenSections>);
static_assert(!req::HasDimensionsInRange<SectionBeyondState>);
static_assert(HybridModel<SimplestWalker>);
static_assert(!HybridModel<SimplestAsTwoPhases>);
static_assert(!req::HasFlowAndReset<SimplestAsTwoPhases>);
static_assert(!req::HasGuard<SimplestAsTwoPhases>);
static_assert(req::HasSection<SimplestAsTwoPhases> && req::HasParams<SimplestAsTwoPhases>);
static_assert(NumPhases<SimplestWalker>() == 1 && NumPhases<SplitSimplestWalker>() == 2);

IntegratorOptions Accurate() {
  IntegratorOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  return o;
}

TEST(MultiPhaseStep, AStepSplitByAnIdentityResetIsTheSameMap) {
  ModelReturnMap<SimplestWalker> one(SimplestWalkerParams{});
  ModelReturnMap<SplitSimplestWalker> two(SimplestWalkerParams{});
  one.set_integrator(Accurate());
  two.set_integrator(Accurate());
  const SectionVector z = one.DefaultStart();
  const StepRecord a = one.Evaluate(z, StepExtras{});
  const StepRecord b = two.Evaluate(z, StepExtras{});
  ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
  EXPECT_TRUE(MatricesNear(a.z_next, b.z_next, kSameMap, "P(z)"));
  EXPECT_NEAR(a.duration, b.duration, kSameMap);
  SectionMatrix Ja, Jb;
  ASSERT_TRUE(one.EvaluateWithJacobian(z, &Ja).ok());
  ASSERT_TRUE(two.EvaluateWithJacobian(z, &Jb).ok());
  EXPECT_TRUE(MatricesNear(Ja, Jb, kSameJacobian, "DP"));
}

TEST(MultiPhaseStep, SplitGaitHasTheSameMultipliers) {
  ModelReturnMap<SimplestWalker> one(SimplestWalkerParams{});
  ModelReturnMap<SplitSimplestWalker> two(SimplestWalkerParams{});
  one.set_integrator(Accurate());
  two.set_integrator(Accurate());
  FixedPointOptions o;
  o.jacobian = JacobianMethod::kExact;
  const FixedPointSummary fa = FindFixedPoint(one, o), fb = FindFixedPoint(two, o);
  ASSERT_TRUE(fa.IsSolutionUsable() && fb.IsSolutionUsable());
  EXPECT_TRUE(MatricesNear(fa.z, fb.z, kSameMap, "z*"));
  const FloquetResult ea = ComputeFloquet(one, fa.z, FloquetMethod::kExact);
  const FloquetResult eb = ComputeFloquet(two, fb.z, FloquetMethod::kExact);
  const FloquetResult fd = ComputeFloquet(two, fb.z, FloquetMethod::kFiniteDifference);
  ASSERT_TRUE(ea.ok && eb.ok && fd.ok);
  ASSERT_EQ(ea.multipliers.size(), eb.multipliers.size());
  for (size_t i = 0; i < ea.multipliers.size(); ++i) {
    EXPECT_NEAR(ea.multipliers[i].re, eb.multipliers[i].re, kSameJacobian) << i;
    EXPECT_NEAR(ea.multipliers[i].im, eb.multipliers[i].im, kSameJacobian) << i;
  }
  // Central differences (step 5e-6, noise ~2e-7) against the chained exact Jacobian.
  EXPECT_TRUE(MatricesNear(eb.jacobian, fd.jacobian, 1e-6, "exact vs central"));
}

TEST(MultiPhaseStep, TimeAndSamplesRunOnAcrossPhases) {
  const SplitSimplestWalker w{SimplestWalkerParams{}};
  const SimplestWalker::State x0 = w.Embed(w.DefaultStart());
  struct Grid {
    double dt = 0.05;
    int k = 0;
    std::vector<double> t;
    double next() const { return k * dt; }
    void operator()(double ti, const SimplestWalker::State&) {
      t.push_back(ti);
      ++k;
    }
  } grid;
  const StepRecord r = SimulateStep(w, x0, Accurate(), StepExtras{}, &grid);
  ASSERT_TRUE(r.ok());
  const StepRecord p0 = SimulatePhase(w, 0, x0, Accurate());
  EXPECT_GT(p0.duration, 0.0);
  EXPECT_LT(p0.duration, r.duration);
  // One sample per grid time over the whole step, in order, none lost at the phase change.
  ASSERT_FALSE(grid.t.empty());
  for (size_t i = 0; i < grid.t.size(); ++i) EXPECT_NEAR(grid.t[i], i * grid.dt, 1e-12) << i;
  EXPECT_GE(grid.t.back() + grid.dt, r.duration);
}

// A model whose flow is NaN (a defect of the model, or a region where it is undefined): the
// step's outcome is non_finite, the flow named, not an integrator that gave up.
struct NanFlowWalker : SimplestWalker {
  using SimplestWalker::SimplestWalker;
  template <class T>
  Eigen::Matrix<T, 4, 1> Flow(const Eigen::Matrix<T, 4, 1>& x) const {
    Eigen::Matrix<T, 4, 1> f = SimplestWalker::Flow<T>(x);
    f[1] = T(std::numeric_limits<double>::quiet_NaN());
    return f;
  }
};

TEST(HybridStepDefects, ANonFiniteFlowIsNamed) {
  const NanFlowWalker w{SimplestWalkerParams{}};
  const SimplestWalker::State x0 = w.Embed(w.DefaultStart());
  for (IntegrationMethod method : {IntegrationMethod::kDop853, IntegrationMethod::kDopri5}) {
    IntegratorOptions o = Accurate();
    o.method = method;
    const StepRecord r = SimulateStep(w, x0, o);
    EXPECT_EQ(r.outcome, StepOutcome::kNonFinite) << ToString(r.outcome) << ": " << r.message;
    EXPECT_EQ(r.message, "the model's flow is not finite at t = 0");
    Eigen::Matrix<double, 4, 4> J;
    const StepRecord rj = SimulateStepWithJacobian(w, x0, o, &J);
    EXPECT_EQ(rj.outcome, StepOutcome::kNonFinite) << rj.message;
  }
}

}  // namespace
}  // namespace gaitcont
