// Steps onto a displaced floor (sim/floor_step.h, ReturnMap::EvaluateFromState): the model's
// own step at height 0, the heel strike where the swing foot meets the displaced floor, the
// exact derivative of the post-impact state with respect to the height, and models without
// the hook refusing floor disturbances.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/analysis_test_util.h"
#include "gaitcont/analysis/disturbance.h"

namespace gaitcont {
namespace {

using analysis_test::SolveOrDie;
using analysis_test::TableOne;

// The heel strike's time is located to 1e-14 s (IntegratorOptions) with rates ~1 rad/s: the
// foot's height there is the floor's to ~1e-13 m; 1e-11 leaves room for the round-off of the
// stick figure's sums.
constexpr double kStrikeHeightTolerance = 1e-11;
// Central differences of x_plus over the height, Richardson-extrapolated from steps s = 4e-5
// and 2e-5 m: the strike moves fast with the floor (the foot meets it at a shallow angle), a
// plain central difference at 1e-4 is off by ~1e-6 (measured on the kneed walker); the
// extrapolation leaves s^4 terms (~1e-12) and the integration error (rtol 1e-12) over s,
// ~1e-7. 1e-6 relative to max(1, |dx/dh|) leaves a factor of 10.
constexpr double kDerivativeTolerance = 1e-6;

StateVector HeightDerivativeByDifferences(const ReturnMap& map, const StateVector& x) {
  auto central = [&](double s) {
    const StepRecord p = map.EvaluateFromState(x, s, nullptr, nullptr);
    const StepRecord m = map.EvaluateFromState(x, -s, nullptr, nullptr);
    EXPECT_TRUE(p.ok() && m.ok());
    return StateVector((p.x_plus - m.x_plus) / (2 * s));
  };
  const StateVector fine = central(2e-5), coarse = central(4e-5);
  return StateVector((4 * fine - coarse) / 3);
}

TEST(FloorStepTest, HeightZeroIsTheMapsOwnStep) {
  auto map = TableOne();
  const GaitResult g = SolveOrDie(*map);
  const StepRecord a = map->Evaluate(g.fixed_point.z);
  const StepRecord b = map->EvaluateFromState(map->Embed(g.fixed_point.z), 0.0, nullptr, nullptr);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.z_next, b.z_next);  // the same code path, bit for bit
  EXPECT_EQ(a.duration, b.duration);
}

TEST(FloorStepTest, TheSwingFootStrikesTheDisplacedFloor) {
  auto map = TableOne();
  const GaitResult g = SolveOrDie(*map);
  const StepRecord nominal = map->Evaluate(g.fixed_point.z);
  for (double h : {-0.01, -0.002, 0.002, 0.01}) {
    const StepRecord r = map->EvaluateFromState(map->Embed(g.fixed_point.z), h, nullptr, nullptr);
    ASSERT_TRUE(r.ok()) << h << ": " << r.message;
    // The swing foot's lowest point from the stick figure (its own geometry, model/drawing.h):
    // the swing foot's circle's centre less its radius, relative to the stance foot's ground.
    double lowest = std::nan("");
    for (const Shape& s : map->Draw(r.x_minus, 0.0)) {
      if (s.role == std::string("swing_foot")) lowest = s.z0 - s.radius;
    }
    EXPECT_NEAR(lowest, h, kStrikeHeightTolerance) << h;
    // A floor that rises ahead is met earlier, one that falls away later.
    if (h > 0) {
      EXPECT_LT(r.duration, nominal.duration);
    } else {
      EXPECT_GT(r.duration, nominal.duration);
    }
    // After the strike the state is off the section: theta1 + theta2 = 0 is the level guard.
    EXPECT_GT(std::abs(r.x_plus[0] + r.x_plus[1]), 1e-4) << h;
  }
}

TEST(FloorStepTest, ExactHeightDerivativeMatchesCentralDifferences) {
  auto map = TableOne();
  const GaitResult g = SolveOrDie(*map);
  const StateVector x = map->Embed(g.fixed_point.z);
  StateMatrix J;
  StateVector b;
  const StepRecord r = map->EvaluateFromState(x, 0.0, &J, &b);
  ASSERT_TRUE(r.ok());
  const StateVector fd = HeightDerivativeByDifferences(*map, x);
  ASSERT_EQ(b.size(), fd.size());
  for (int i = 0; i < b.size(); ++i) {
    EXPECT_NEAR(b[i], fd[i], kDerivativeTolerance * std::max(1.0, std::abs(fd[i]))) << i;
  }
  // The state Jacobian restricted to the section is DP.
  SectionMatrix DP;
  ASSERT_TRUE(map->EvaluateWithJacobian(g.fixed_point.z, &DP).ok());
  const auto* model = map.get();
  for (int j = 0; j < map->dim(); ++j) {
    SectionVector e = SectionVector::Zero(map->dim());
    e[j] = 1.0;
    const StateVector dx = map->Embed(g.fixed_point.z + e) - map->Embed(g.fixed_point.z);
    const SectionVector col = model->Project(StateVector(J * dx));
    for (int i = 0; i < map->dim(); ++i) EXPECT_NEAR(col[i], DP(i, j), 1e-12) << i << "," << j;
  }
}

// The kneed walker, a two-phase model: the floor moves its heel strike (the last phase) only.
TEST(FloorStepTest, KneedWalkerStrikesTheDisplacedFloorInItsLastPhase) {
  auto map = MakeReturnMap("kneed_walker");
  IntegratorOptions io = map->integrator();
  io.rtol = 1e-12;
  io.atol = 1e-14;
  map->set_integrator(io);
  ASSERT_TRUE(map->has_floor_height());
  const GaitResult g = SolveOrDie(*map);
  const StateVector x = map->Embed(g.fixed_point.z);
  const double gamma = map->GetParameter("gamma");
  const double L = map->GetParameter("l_t") + map->GetParameter("l_s");
  for (double h : {-0.005, 0.005}) {
    const StepRecord r = map->EvaluateFromState(x, h, nullptr, nullptr);
    ASSERT_TRUE(r.ok()) << r.message;
    // The swing foot from the chain's positions, L e(q1) - l_t e(q2) - l_s e(q3) with
    // e(q) = (-sin q, cos q) from the true vertical, projected on the slope's normal
    // (sin gamma, cos gamma) (the slope descends towards +x).
    auto e = [](double q) { return Eigen::Vector2d(-std::sin(q), std::cos(q)); };
    const Eigen::Vector2d p_foot = L * e(r.x_minus[0]) -
                                   map->GetParameter("l_t") * e(r.x_minus[1]) -
                                   map->GetParameter("l_s") * e(r.x_minus[2]);
    const double foot = p_foot.dot(Eigen::Vector2d(std::sin(gamma), std::cos(gamma)));
    EXPECT_NEAR(foot, h, kStrikeHeightTolerance) << h;
    // The knee is locked at the heel strike (the floor does not move the knee strike).
    EXPECT_NEAR(r.x_minus[2], r.x_minus[1], 1e-12);
  }
  StateMatrix J;
  StateVector b;
  ASSERT_TRUE(map->EvaluateFromState(x, 0.0, &J, &b).ok());
  const StateVector fd = HeightDerivativeByDifferences(*map, x);
  for (int i = 0; i < b.size(); ++i) {
    EXPECT_NEAR(b[i], fd[i], kDerivativeTolerance * std::max(1.0, std::abs(fd[i]))) << i;
  }
}

// The rimless wheel: the next spoke's tip lands on the displaced floor, and the exact height
// derivative against differences.
TEST(FloorStepTest, RimlessWheelLandsItsNextSpokeOnTheDisplacedFloor) {
  auto map = MakeReturnMap("rimless_wheel");
  IntegratorOptions io = map->integrator();
  io.rtol = 1e-12;
  io.atol = 1e-14;
  map->set_integrator(io);
  ASSERT_TRUE(map->has_floor_height());
  const GaitResult g = SolveOrDie(*map);
  const StateVector x = map->Embed(g.fixed_point.z);
  const double l = map->GetParameter("l"), alpha = map->GetParameter("alpha");
  for (double h : {-0.02, 0.02}) {
    const StepRecord r = map->EvaluateFromState(x, h, nullptr, nullptr);
    ASSERT_TRUE(r.ok()) << r.message;
    // The hub at l (-sin theta, cos theta) from the contact; the next spoke's tip l further
    // along the direction at theta - 2 alpha, downwards.
    const double hub = l * std::cos(r.x_minus[0]);
    const double tip = hub - l * std::cos(r.x_minus[0] - 2 * alpha);
    EXPECT_NEAR(tip, h, kStrikeHeightTolerance) << h;
    // A lower floor is met later, with the stance spoke further past the normal.
    if (h < 0) {
      EXPECT_GT(r.x_minus[0], alpha);
    } else {
      EXPECT_LT(r.x_minus[0], alpha);
    }
  }
  StateMatrix J;
  StateVector b;
  ASSERT_TRUE(map->EvaluateFromState(x, 0.0, &J, &b).ok());
  const StateVector fd = HeightDerivativeByDifferences(*map, x);
  for (int i = 0; i < b.size(); ++i) {
    EXPECT_NEAR(b[i], fd[i], kDerivativeTolerance * std::max(1.0, std::abs(fd[i]))) << i;
  }
}

TEST(FloorStepTest, ModelsWithoutTheHookRefuseFloorDisturbances) {
  // The simplest walker's reset is written for the symmetric strike: no hook.
  auto walker = MakeReturnMap("simplest_walker");
  EXPECT_FALSE(walker->has_floor_height());
  const StateVector x = walker->Embed(walker->DefaultStart());
  EXPECT_THROW((void)walker->EvaluateFromState(x, 0.01, nullptr, nullptr), std::invalid_argument);
  try {
    (void)ParseDisturbance(*walker, "floor", "--disturbance");
    FAIL() << "floor accepted for the simplest walker";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--disturbance"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("push:NAME with NAME one of theta, thetadot, phidot"),
              std::string::npos)
        << e.what();
  }
  // A push is generic.
  const Disturbance d = ParseDisturbance(*walker, "push:phidot");
  EXPECT_EQ(d.kind, Disturbance::Kind::kPush);
  EXPECT_EQ(d.coordinate, 2);
  // The torso biped has the hook; a push names a section coordinate.
  auto biped = TableOne();
  EXPECT_TRUE(biped->has_floor_height());
  EXPECT_EQ(ParseDisturbance(*biped, "push:thetadot2").coordinate, 2);
  EXPECT_THROW((void)ParseDisturbance(*biped, "push:nope"), std::invalid_argument);
  EXPECT_THROW((void)ParseDisturbance(*biped, "wind"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitcont
