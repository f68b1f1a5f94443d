// The anticipation of a failure's zero (sim/failure_approach.h) on synthetic failure values
// sampled as an integrator would: it ends the stiff linear crawl and the square-root collapse
// of a singular failure, and leaves alone the values that level off, decay exponentially,
// turn round, or fall fast onto a positive floor.

#include "gaitcont/sim/failure_approach.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace gaitcont::internal {
namespace {

struct Outcome {
  bool anticipated = false;
  long step = 0;
  double t = 0.0;
  double f = 0.0;
};

// Samples f from t = 0 by steps h(t) up to t_end (or until f <= 0), starting the watcher
// at f(0) = 1.
Outcome Watch(const std::function<double(double)>& f, const std::function<double(double)>& h,
              double t_end, long max_steps = 1000000) {
  FailureApproach a;
  a.Start(f(0.0));
  double t = 0.0;
  for (long n = 1; n <= max_steps && t < t_end; ++n) {
    t += h(t);
    const double v = f(t);
    if (!(v > 0.0)) break;
    if (a.Update(t, v, n)) return {true, n, t, v};
  }
  return {};
}

// f = 1 - t reaches 0 at t = 1 linearly; a stiff stepper's step shrinks with the distance
// (h = 0.5 % of it, as on the seed walker next to its UVPDW singularity): anticipated while
// f is small, after a few hundred steps, not the ~7000 that reach round-off.
TEST(FailureApproach, EndsTheStiffLinearCrawl) {
  const Outcome o = Watch([](double t) { return 1.0 - t; },
                          [](double t) { return t < 0.9 ? 0.01 : 0.005 * (1.0 - t); }, 2.0);
  ASSERT_TRUE(o.anticipated);
  EXPECT_LT(o.f, FailureApproach::kSmall);
  EXPECT_LT(o.step, 1000);
}

// f = sqrt(1 - t): the rate of fall doubles per halving; accuracy-limited steps of a third
// of the distance.
TEST(FailureApproach, EndsTheSquareRootCollapse) {
  const Outcome o = Watch([](double t) { return std::sqrt(std::max(0.0, 1.0 - t)); },
                          [](double t) { return std::min(0.05, (1.0 - t) / 3.0); }, 2.0);
  ASSERT_TRUE(o.anticipated);
  EXPECT_LT(o.f, FailureApproach::kSmall);
}

// Exponential decay to 0 (f never reaches it): the rate halves with the value.
TEST(FailureApproach, LeavesAnExponentialDecayAlone) {
  const Outcome o = Watch([](double t) { return std::exp(-t); }, [](double) { return 1e-3; }, 40.0);
  EXPECT_FALSE(o.anticipated) << o.t;
}

// A dip to 1e-4 that turns round, sampled finely on the way down and up.
TEST(FailureApproach, LeavesADipThatTurnsRoundAlone) {
  const Outcome o = Watch([](double t) { return 1e-4 + (t - 1.0) * (t - 1.0); },
                          [](double t) { return 1e-4 + 0.01 * std::abs(t - 1.0); }, 2.0);
  EXPECT_FALSE(o.anticipated) << o.t;
}

// A fast fall onto a stiff floor at 5e-4 (the value then creeps up): what a step that lands
// on the slow manifold of a singular law does before it recovers and strikes the ground.
TEST(FailureApproach, LeavesAFallOntoAPositiveFloorAlone) {
  const Outcome o = Watch([](double t) { return 5e-4 * (1.0 + t) + std::exp(-20.0 * t); },
                          [](double) { return 1e-4; }, 3.0);
  EXPECT_FALSE(o.anticipated) << o.t;
}

// A value that is small from the start relative to nothing larger (f_max is its own start)
// and constant: nothing to anticipate.
TEST(FailureApproach, LeavesAConstantValueAlone) {
  const Outcome o = Watch([](double) { return 1.0; }, [](double) { return 1e-3; }, 5.0);
  EXPECT_FALSE(o.anticipated);
}

}  // namespace
}  // namespace gaitcont::internal
