// Benchmark of gaitcont::sim::Dop853 against Boost.Odeint on a 4-state,
// trig-heavy ODE (planar double pendulum) over 1 s at tolerance 1e-10.
//
// Counters: rhs_evals and accepted steps per integration, and error = max-norm
// distance of the end state from a tight reference (odeint RKF78 at 1e-15),
// so that cost can be compared at the accuracy actually obtained.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "gaitcont/sim/dop853.h"

// Odeint's steppers copy default-initialized std::array scratch members;
// after inlining, GCC's -Wuninitialized reports that inside the Boost header.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace {

namespace odeint = boost::numeric::odeint;
using gaitcont::sim::Dop853;
using gaitcont::sim::Dop853Options;
using State = std::array<double, 4>;

constexpr double kTol = 1e-10;  // rtol = atol for all integrators
constexpr double kEndTime = 1.0;
constexpr State kInitialState = {2.0, 1.0, 0.0, 0.0};  // large swing

// Planar double pendulum, unit masses and lengths, state
// (theta1, theta2, omega1, omega2). Counts its evaluations.
struct DoublePendulum {
  long* evaluations;
  void operator()(const State& x, State& dx, double /*t*/) const {
    ++*evaluations;
    constexpr double kG = 9.81;
    const double d = x[0] - x[1];
    const double sd = std::sin(d);
    const double cd = std::cos(d);
    const double den = 3.0 - std::cos(2.0 * d);  // 2 m1 + m2 - m2 cos(2d)
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = (-3.0 * kG * std::sin(x[0]) - kG * std::sin(x[0] - 2.0 * x[1]) -
             2.0 * sd * (x[3] * x[3] + x[2] * x[2] * cd)) /
            den;
    dx[3] = 2.0 * sd * (2.0 * x[2] * x[2] + 2.0 * kG * std::cos(x[0]) + x[3] * x[3] * cd) / den;
  }
};

double MaxAbsDiff(const State& a, const State& b) {
  double d = 0.0;
  for (int i = 0; i < 4; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

const State& Reference() {
  static const State reference = [] {
    long unused = 0;
    State x = kInitialState;
    odeint::integrate_adaptive(
        odeint::make_controlled(1e-15, 1e-15, odeint::runge_kutta_fehlberg78<State>()),
        DoublePendulum{&unused}, x, 0.0, kEndTime, 1e-4);
    return x;
  }();
  return reference;
}

void SetCounters(benchmark::State& state, long evaluations, long steps, const State& x) {
  state.counters["rhs_evals"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
  state.counters["steps"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  state.counters["error"] = MaxAbsDiff(x, Reference());
}

// Steps past the end time and lands on it with the (lazy) dense output, as
// a Poincare-map evaluation would land on its event.
void BM_Dop853(benchmark::State& state) {
  long evaluations = 0;
  long steps = 0;
  DoublePendulum f{&evaluations};
  Dop853Options options;
  options.rtol = kTol;
  options.atol = kTol;
  State x{};
  for (auto _ : state) {
    Dop853<4> solver(options);
    solver.Initialize(f, 0.0, kInitialState);
    while (solver.t() < kEndTime) {
      if (!solver.Step(f)) state.SkipWithError("Dop853 step failed");
    }
    solver.Interpolate(f, kEndTime, x);
    steps += solver.accepted_steps();
    benchmark::DoNotOptimize(x);
  }
  SetCounters(state, evaluations, steps, x);
}
BENCHMARK(BM_Dop853);

template <class Stepper>
void RunOdeint(benchmark::State& state) {
  long evaluations = 0;
  long steps = 0;
  State x{};
  for (auto _ : state) {
    x = kInitialState;
    steps += static_cast<long>(
        odeint::integrate_adaptive(odeint::make_controlled(kTol, kTol, Stepper()),
                                   DoublePendulum{&evaluations}, x, 0.0, kEndTime, 1e-3));
    benchmark::DoNotOptimize(x);
  }
  SetCounters(state, evaluations, steps, x);
}

void BM_OdeintDopri5(benchmark::State& state) {
  RunOdeint<odeint::runge_kutta_dopri5<State>>(state);
}
BENCHMARK(BM_OdeintDopri5);

// For reference: odeint's highest order controlled stepper.
void BM_OdeintRkf78(benchmark::State& state) {
  RunOdeint<odeint::runge_kutta_fehlberg78<State>>(state);
}
BENCHMARK(BM_OdeintRkf78);

}  // namespace

BENCHMARK_MAIN();
