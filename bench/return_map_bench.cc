// The hot path: one return map of the Table I walker, its exact Jacobian, one right-hand side,
// and the whole gait solve. Figures go to docs/performance.md.
#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <cmath>

#include "gaitcont/internal/sincos.h"
#include "gaitcont/model/torso_biped_model.h"
#include "gaitcont/models.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/model_return_map.h"
#include "gaitcont/poincare/walk.h"

namespace {

using namespace gaitcont;

SectionVector TableOneFixedPoint(const ReturnMap& map) {
  GaitOptions o;
  o.floquet_exact = false;
  return SolveGait(map, o).fixed_point.z;
}

void BM_StanceFlow(benchmark::State& state) {
  const TorsoBiped model{TorsoBipedParams{}};
  TorsoBiped::State x(0.1, -0.2, 0.9, -0.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    auto dx = model.Flow<double>(x);
    benchmark::DoNotOptimize(dx);
  }
}
BENCHMARK(BM_StanceFlow);

void BM_StanceFlowJet(benchmark::State& state) {
  const TorsoBiped model{TorsoBipedParams{}};
  using Jet = ceres::Jet<double, 4>;
  Eigen::Matrix<Jet, 4, 1> x(Jet(0.1, 0), Jet(-0.2, 1), Jet(0.9, 2), Jet(-0.5, 3));
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    auto dx = model.Flow<Jet>(x);
    benchmark::DoNotOptimize(dx);
  }
}
BENCHMARK(BM_StanceFlowJet);

// The stance flow's two half-angle sincos, each pair waiting for the last (as the flow's
// stages wait for their sines): /0 the C library's sin and cos, /1 internal::SinCos's
// inlined kernels.
void BM_SinCosHalfAngles(benchmark::State& state) {
  const bool kernel = state.range(0) == 1;
  double a = 0.3, b = -0.2;
  for (auto _ : state) {
    double sa, ca, sb, cb;
    if (kernel) {
      internal::SinCos(a, &sa, &ca);
      internal::SinCos(b, &sb, &cb);
    } else {
      sa = std::sin(a), ca = std::cos(a), sb = std::sin(b), cb = std::cos(b);
    }
    a = 0.5 * (sa * cb + ca * sb) + 0.1;  // stays within pi/4
    b = 0.5 * (ca * cb - sa * sb) - 0.4;
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_SinCosHalfAngles)->Arg(0)->Arg(1);

void ReturnMapAt(benchmark::State& state, IntegrationMethod method, double rtol) {
  auto map = MakeReturnMap("torso_biped");
  IntegratorOptions io;
  io.method = method;
  io.rtol = rtol;
  map->set_integrator(io);
  const SectionVector z = TableOneFixedPoint(*map);
  long rhs = 0, steps = 0;
  for (auto _ : state) {
    const StepRecord r = map->Evaluate(z);
    rhs = r.rhs_evaluations;
    steps = r.integration_steps;
    benchmark::DoNotOptimize(r.z_next);
  }
  state.counters["rhs_per_map"] = static_cast<double>(rhs);
  state.counters["steps_per_map"] = static_cast<double>(steps);
}

void BM_ReturnMap_Dop853(benchmark::State& s) {
  ReturnMapAt(s, IntegrationMethod::kDop853, s.range(0) == 10 ? 1e-10 : 1e-11);
}
BENCHMARK(BM_ReturnMap_Dop853)->Arg(10)->Arg(11)->Unit(benchmark::kMicrosecond);
void BM_ReturnMap_OdeintDopri5(benchmark::State& s) {
  ReturnMapAt(s, IntegrationMethod::kDopri5, s.range(0) == 10 ? 1e-10 : 1e-11);
}
BENCHMARK(BM_ReturnMap_OdeintDopri5)->Arg(10)->Arg(11)->Unit(benchmark::kMicrosecond);

// `simulate`'s work per step, at the solvers' default rtol 1e-11 (compare with
// BM_ReturnMap_Dop853/11): 20 steps from the Table I fixed point, without a trajectory
// (Arg 0: the per-step table) and with one sampled every 0.01 s into a sink that keeps
// nothing (Arg 1: what --csv adds besides writing the text).
void BM_WalkPerStep(benchmark::State& state) {
  auto map = MakeReturnMap("torso_biped");
  const SectionVector z = TableOneFixedPoint(*map);
  WalkOptions o;
  o.steps = 20;
  long rows = 0;
  const TrajectorySink sink = [&rows](double, const std::vector<double>& row) {
    benchmark::DoNotOptimize(row.data());
    ++rows;
  };
  long rhs = 0;
  for (auto _ : state) {
    const WalkResult w = Walk(*map, z, o, state.range(0) == 1 ? &sink : nullptr);
    rhs = 0;
    for (const StepRecord& r : w.steps) rhs += r.rhs_evaluations;
    benchmark::DoNotOptimize(w.total_time);
  }
  state.SetItemsProcessed(state.iterations() * o.steps);
  state.counters["rhs_per_step"] = static_cast<double>(rhs) / o.steps;
}
BENCHMARK(BM_WalkPerStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// state.range(0) = 1: the sensitivities in DOP853's error norm (the default); 0: they ride
// on the state's steps (IntegratorOptions::sensitivity_error_control, as scans use it).
void BM_ReturnMapWithJacobian(benchmark::State& state) {
  auto map = MakeReturnMap("torso_biped");
  const SectionVector z = TableOneFixedPoint(*map);
  IntegratorOptions io = map->integrator();
  io.sensitivity_error_control = state.range(0) != 0;
  map->set_integrator(io);
  SectionMatrix DP(3, 3);
  long rhs = 0;
  for (auto _ : state) {
    const StepRecord r = map->EvaluateWithJacobian(z, &DP);
    rhs = r.rhs_evaluations;
    benchmark::DoNotOptimize(DP);
  }
  state.counters["rhs_per_map"] = static_cast<double>(rhs);
}
BENCHMARK(BM_ReturnMapWithJacobian)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// A stiff stance: the gait at psi = -0.2, R = 0.4, next to the branch's end, where for 1.6 s
// of its 2.57 s stance thetadot_H stays near 0.004 rad/s on the UVPDW law's slow manifold.
// range(0) = 1: IntegratorOptions::stiff_switching (the default), 0: DOP853 alone; range(1) =
// 1: with the Jacobian (variational equations, sensitivities out of the error norm as in scans).
void BM_ReturnMapStiff(benchmark::State& state) {
  auto map = MakeReturnMap("torso_biped");
  map->SetParameters({{"psi", -0.2}, {"R", 0.4}}, {});
  // Its fixed point (`gaitcont gait --set psi=-0.2,R=0.4`, found by the homotopy).
  SectionVector z(3);
  z << -0.320915264693212, 0.895404418344830, 0.627151090824913;
  IntegratorOptions io = map->integrator();
  io.stiff_switching = state.range(0) != 0;
  io.sensitivity_error_control = false;
  map->set_integrator(io);
  const bool jacobian = state.range(1) != 0;
  SectionMatrix DP(3, 3);
  long rhs = 0;
  StepOutcome outcome = StepOutcome::kHeelStrike;
  for (auto _ : state) {
    const StepRecord r = jacobian ? map->EvaluateWithJacobian(z, &DP) : map->Evaluate(z);
    rhs = r.rhs_evaluations;
    outcome = r.outcome;
    benchmark::DoNotOptimize(r.z_next);
  }
  state.counters["rhs_per_map"] = static_cast<double>(rhs);
  state.SetLabel(std::string(ToString(outcome)));
}
BENCHMARK(BM_ReturnMapStiff)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMicrosecond);

void BM_GaitSolve(benchmark::State& state) {
  auto map = MakeReturnMap("torso_biped");
  GaitOptions o;  // no guess: walk from the default start, Newton (FD), exact multipliers
  long evals = 0;
  for (auto _ : state) {
    const GaitResult g = SolveGait(*map, o);
    evals = g.fixed_point.map_evaluations;
    benchmark::DoNotOptimize(g.figures.speed);
  }
  state.counters["map_evaluations"] = static_cast<double>(evals);
}
BENCHMARK(BM_GaitSolve)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
