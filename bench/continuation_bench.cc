// Continuation: the whole Fig. 10 study (3 sweeps x 4 foot radii, multipliers at every point;
// target: at most 1 s wall on the project's 2-core machine) and one branch on one thread.
// Figures go to docs/continuation.md, "Performance".
#include <benchmark/benchmark.h>

#include <algorithm>

#include "gaitcont/continuation/branch.h"
#include "gaitcont/models.h"
#include "gaitcont/studies/fig10_study.h"

namespace {

using namespace gaitcont;

void BM_Fig10Study(benchmark::State& state) {
  Fig10Options o;
  o.threads = static_cast<int>(state.range(0));
  long points = 0, min_points = 1 << 30, evaluations = 0;
  for (auto _ : state) {
    const Fig10Study study = RunFig10Study(o);
    points = 0;
    evaluations = 0;
    for (const auto& b : study.branches) {
      points += static_cast<long>(b.points.size());
      min_points = std::min(min_points, static_cast<long>(b.points.size()));
      evaluations += b.map_evaluations + b.jacobian_evaluations;
    }
    benchmark::DoNotOptimize(study.branches.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["min_points_per_branch"] = static_cast<double>(min_points);
  state.counters["map_evaluations"] = static_cast<double>(evaluations);
}
// Wall time is what the target is about: two threads share the work of 12 branches.
BENCHMARK(BM_Fig10Study)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

// One smooth branch (l_T from 0 to 1 m at Table I, 60 points and a period doubling).
void BM_BranchLT(benchmark::State& state) {
  auto map = MakeReturnMap("torso_biped");
  ContinuationOptions o;
  o.parameter = "l_T";
  o.from = 0.0;
  o.to = 1.0;
  o.start = 0.3;
  o.max_step = 1.0 / 60;
  o.initial_step = o.max_step;
  o.start_solver.initial_guess = FindFixedPoint(*map, ContinuationOptions::DefaultStartSolver()).z;
  long points = 0, evaluations = 0, jacobians = 0;
  for (auto _ : state) {
    const BranchSummary b = ContinueBranch(*map, o);
    points = static_cast<long>(b.points.size());
    evaluations = b.map_evaluations;
    jacobians = b.jacobian_evaluations;
    benchmark::DoNotOptimize(b.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["maps_per_point"] = static_cast<double>(evaluations) / static_cast<double>(points);
  state.counters["jacobians_per_point"] =
      static_cast<double>(jacobians) / static_cast<double>(points);
}
BENCHMARK(BM_BranchLT)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
