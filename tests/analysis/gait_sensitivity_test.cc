// The gait sensitivity norm (Hobbelen and Wisse 2007) on the Table I gait, against direct
// simulation: walks with a small disturbance of either sign, their indicators differenced
// step by step, must reproduce the linearised response e_k and its norm.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/analysis_test_util.h"
#include "gaitcont/analysis/gait_sensitivity.h"

namespace gaitcont {
namespace {

using analysis_test::CompassGait;
using analysis_test::SolveOrDie;
using analysis_test::TableOne;

// Direct simulation against the linearised response, relative to max(1, |e_k|). The
// simulation's response is the central difference D(eps) = (I(+eps) - I(-eps)) / (2 eps) of
// walks disturbed by +-eps (m, or rad/s for a push), Richardson-extrapolated:
// (4 D(eps) - D(2 eps)) / 3 with eps = 2e-5. The response to a floor change is strongly
// curved (the swing foot meets the floor at a shallow angle, so the strike time moves fast
// with the floor): a plain central difference at eps = 1e-4 is off by 5e-5 relative (measured),
// i.e. D(eps) = e (1 + (eps / L)^2 + ...) with L ~ 1.4e-2 m. The extrapolation leaves
// (eps / L)^4 ~ 1e-11, and the integration error (rtol 1e-12) over eps adds ~1e-7. The
// linearised response has A and B exact and C, D by central differences with a relative
// step of 1e-5 (the same curvature gives ~5e-7 at worst; measured below 1e-7). 1e-6 holds
// with room; a wrong B, saltation or indicator derivative shows up at 1e-3 or more.
constexpr double kAgreement = 1e-6;
constexpr double kEps = 2e-5;
constexpr int kSteps = 40;  // |mu_max|^40 = 0.646^40 ~ 3e-8: the rest of the sum is below 1e-14

// The Richardson-extrapolated simulated response e_k[i] for k < kSteps.
std::vector<std::vector<double>> SimulatedResponse(const ReturnMap& map,
                                                   const SectionVector& z_star,
                                                   const SensitivityOptions& o,
                                                   const Disturbance& d) {
  auto central = [&](double eps) {
    const std::vector<StepRecord> plus = DisturbedWalk(map, z_star, d, eps, kSteps);
    const std::vector<StepRecord> minus = DisturbedWalk(map, z_star, d, -eps, kSteps);
    EXPECT_EQ(plus.size(), static_cast<std::size_t>(kSteps));
    EXPECT_EQ(minus.size(), static_cast<std::size_t>(kSteps));
    std::vector<std::vector<double>> e(kSteps, std::vector<double>(o.indicators.size()));
    for (std::size_t k = 0; k < plus.size() && k < minus.size(); ++k) {
      EXPECT_TRUE(plus[k].ok() && minus[k].ok()) << k;
      for (std::size_t i = 0; i < o.indicators.size(); ++i) {
        e[k][i] =
            (IndicatorValue(o.indicators[i], plus[k]) - IndicatorValue(o.indicators[i], minus[k])) /
            (2 * eps);
      }
    }
    return e;
  };
  const auto fine = central(kEps), coarse = central(2 * kEps);
  auto e = fine;
  for (std::size_t k = 0; k < e.size(); ++k)
    for (std::size_t i = 0; i < e[k].size(); ++i) e[k][i] = (4 * fine[k][i] - coarse[k][i]) / 3;
  return e;
}

void ExpectMatchesSimulation(const ReturnMap& map, const SectionVector& z_star,
                             const SensitivityOptions& o, const DisturbanceResponse& r) {
  const auto sim = SimulatedResponse(map, z_star, o, r.disturbance);
  double sum = 0.0, worst = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    for (std::size_t i = 0; i < o.indicators.size(); ++i) {
      const double lin = r.e[k][i];
      const double scale = std::max(1.0, std::abs(lin));
      EXPECT_NEAR(lin, sim[k][i], kAgreement * scale)
          << r.disturbance.name << " step " << k << " " << ToString(o.indicators[i]);
      worst = std::max(worst, std::abs(lin - sim[k][i]) / scale);
      sum += sim[k][i] * sim[k][i];
    }
  }
  std::printf("%s: norm %.9g, simulated %.9g, worst step difference %.1e\n",
              r.disturbance.name.c_str(), r.norm, std::sqrt(sum), worst);
  EXPECT_NEAR(r.norm, std::sqrt(sum), kAgreement * std::max(1.0, r.norm)) << r.disturbance.name;
}

TEST(GaitSensitivityTest, TableOneMatchesDirectSimulation) {
  auto map = TableOne();
  const GaitResult g = SolveOrDie(*map);
  SensitivityOptions o;
  for (const char* d : {"floor", "push:thetadot1", "push:thetadot2"}) {
    o.disturbances.push_back(ParseDisturbance(*map, d));
  }
  const SensitivityResult s = GaitSensitivity(*map, g.fixed_point.z, o);
  ASSERT_TRUE(s.ok) << s.message;
  ASSERT_EQ(s.responses.size(), 3u);
  EXPECT_NEAR(s.max_multiplier_abs, g.max_multiplier_abs(), 1e-12);
  for (const DisturbanceResponse& r : s.responses) {
    EXPECT_GT(r.norm, 0.0);
    // The sum was carried until its terms no longer count.
    EXPECT_GT(r.e.size(), static_cast<std::size_t>(kSteps));
    ExpectMatchesSimulation(*map, g.fixed_point.z, o, r);
  }
  // A floor that rises shortens the disturbed step (e_0 of the step time is negative).
  EXPECT_LT(s.responses[0].e[0][0], 0.0);
}

// A second model through the same hook: the compass gait (point feet, the seed model's
// limit) at 3 deg, whose swing foot meets the floor at a steeper angle than Table I's
// semicircular feet.
TEST(GaitSensitivityTest, CompassGaitMatchesDirectSimulation) {
  auto map = CompassGait(3 * M_PI / 180);
  IntegratorOptions io = map->integrator();
  io.rtol = 1e-12;
  io.atol = 1e-14;
  map->set_integrator(io);
  const GaitResult g = analysis_test::CompassGaitAt(*map);
  ASSERT_TRUE(g.converged);
  SensitivityOptions o;
  o.disturbances = {ParseDisturbance(*map, "floor"), ParseDisturbance(*map, "push:thetadot1")};
  const SensitivityResult s = GaitSensitivity(*map, g.fixed_point.z, o);
  ASSERT_TRUE(s.ok) << s.message;
  for (const DisturbanceResponse& r : s.responses) {
    ExpectMatchesSimulation(*map, g.fixed_point.z, o, r);
  }
}

// A two-phase model through the same hook: the kneed walker's default gait.
TEST(GaitSensitivityTest, KneedWalkerMatchesDirectSimulation) {
  auto map = MakeReturnMap("kneed_walker");
  IntegratorOptions io = map->integrator();
  io.rtol = 1e-12;
  io.atol = 1e-14;
  map->set_integrator(io);
  const GaitResult g = SolveOrDie(*map);
  SensitivityOptions o;
  o.disturbances = {ParseDisturbance(*map, "floor"), ParseDisturbance(*map, "push:q1dot")};
  const SensitivityResult s = GaitSensitivity(*map, g.fixed_point.z, o);
  ASSERT_TRUE(s.ok) << s.message;
  for (const DisturbanceResponse& r : s.responses) {
    ExpectMatchesSimulation(*map, g.fixed_point.z, o, r);
  }
}

// A one-dimensional section: the rimless wheel.
TEST(GaitSensitivityTest, RimlessWheelMatchesDirectSimulation) {
  auto map = MakeReturnMap("rimless_wheel");
  IntegratorOptions io = map->integrator();
  io.rtol = 1e-12;
  io.atol = 1e-14;
  map->set_integrator(io);
  const GaitResult g = SolveOrDie(*map);
  SensitivityOptions o;
  o.disturbances = {ParseDisturbance(*map, "floor"), ParseDisturbance(*map, "push:thetadot")};
  const SensitivityResult s = GaitSensitivity(*map, g.fixed_point.z, o);
  ASSERT_TRUE(s.ok) << s.message;
  for (const DisturbanceResponse& r : s.responses) {
    ExpectMatchesSimulation(*map, g.fixed_point.z, o, r);
  }
}

TEST(GaitSensitivityTest, OneIndicatorIsItsOwnNorm) {
  auto map = TableOne();
  const GaitResult g = SolveOrDie(*map);
  SensitivityOptions all, one;
  all.disturbances = one.disturbances = {ParseDisturbance(*map, "floor")};
  one.indicators = {Indicator::kStepTime};
  const SensitivityResult a = GaitSensitivity(*map, g.fixed_point.z, all);
  const SensitivityResult b = GaitSensitivity(*map, g.fixed_point.z, one);
  ASSERT_TRUE(a.ok && b.ok);
  // The step-time column of the three-indicator response is the one-indicator response.
  ASSERT_EQ(a.responses[0].e.size(), b.responses[0].e.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < a.responses[0].e.size(); ++k) {
    EXPECT_EQ(a.responses[0].e[k][0], b.responses[0].e[k][0]);
    sum += a.responses[0].e[k][0] * a.responses[0].e[k][0];
  }
  EXPECT_NEAR(b.responses[0].norm, std::sqrt(sum), 1e-15 * b.responses[0].norm);
  EXPECT_LT(b.responses[0].norm, a.responses[0].norm);
}

TEST(GaitSensitivityTest, AnUnstableGaitHasNoNorm) {
  // The compass gait's period-1 gait past its first period doubling (4.39 deg): unstable,
  // found by Newton from the gaits below.
  auto above = CompassGait(4.6 * M_PI / 180);
  const GaitResult g = analysis_test::CompassGaitAt(*above);
  ASSERT_TRUE(g.converged) << g.fixed_point.FullReport();
  ASSERT_GT(g.max_multiplier_abs(), 1.0);
  SensitivityOptions o;
  o.disturbances = {ParseDisturbance(*above, "floor")};
  const SensitivityResult s = GaitSensitivity(*above, g.fixed_point.z, o);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("not stable"), std::string::npos) << s.message;
  EXPECT_TRUE(s.responses.empty());
}

TEST(GaitSensitivityTest, BadOptionsAreRefusedNamingTheField) {
  auto map = TableOne();
  const SectionVector z = map->DefaultStart();
  SensitivityOptions o;
  EXPECT_THROW((void)GaitSensitivity(*map, z, o), std::invalid_argument);  // no disturbance
  o.disturbances = {ParseDisturbance(*map, "floor")};
  o.fd_step = 0.0;
  try {
    (void)GaitSensitivity(*map, z, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fd_step"), std::string::npos) << e.what();
  }
  o.fd_step = 1e-5;
  o.indicators.clear();
  EXPECT_THROW((void)GaitSensitivity(*map, z, o), std::invalid_argument);
  EXPECT_THROW((void)IndicatorFromString("cadence", "--indicators"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitcont
