// The default two-parameter optimisation (psi in [-0.3, 0.3], R in [0, 0.5],
// margin 0.05, min thetadot_H >= 0.05) with each algorithm. Budget: the default (direct-l)
// run in at most 10 s on this machine. Figures go to docs/optimization.md ("Performance").
#include <benchmark/benchmark.h>

#include "gaitcont/models.h"
#include "gaitcont/optimize/gait_optimizer.h"

namespace {

using namespace gaitcont;

void Optimize(benchmark::State& state, OptimizationAlgorithm algorithm) {
  auto map = MakeReturnMap("torso_biped");
  GaitOptimizationOptions o;
  o.optimizer.algorithm = algorithm;
  GaitOptimizationSummary s;
  for (auto _ : state) {
    s = OptimizeGait(*map, o);
    // A copy: DoNotOptimize on the member itself left it 0 here (benchmark 1.7, g++ 12).
    double speed = s.speed;
    benchmark::DoNotOptimize(speed);
  }
  if (!s.IsSolutionUsable()) state.SkipWithError(s.message.c_str());
  state.counters["evaluations"] = static_cast<double>(s.optimizer.evaluations);
  state.counters["gait_solves"] = static_cast<double>(s.gait_solves);
  state.counters["cold_starts"] = static_cast<double>(s.cold_starts);
  state.counters["map_evals"] = static_cast<double>(s.map_evaluations);
  state.counters["speed_mm_per_s"] = 1000.0 * s.speed;
}

void BM_OptimizeDirectL(benchmark::State& state) {
  Optimize(state, OptimizationAlgorithm::kDirectL);
}
void BM_OptimizeCobyla(benchmark::State& state) { Optimize(state, OptimizationAlgorithm::kCobyla); }
void BM_OptimizeMlsl(benchmark::State& state) { Optimize(state, OptimizationAlgorithm::kMlsl); }
void BM_OptimizeIsres(benchmark::State& state) { Optimize(state, OptimizationAlgorithm::kIsres); }

// Wall time is what the budget is about; CPU time is reported beside it (the machine is
// shared, so wall time is inflated by other work).
BENCHMARK(BM_OptimizeDirectL)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_OptimizeCobyla)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_OptimizeMlsl)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_OptimizeIsres)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
