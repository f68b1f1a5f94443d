// Design-map scans (scan/scan.h): the 61 x 51 gait map of the issue (psi in [-0.2, 0.1] rad
// by R in [0, 0.5] m at Table I otherwise, 3111 gait solves with multipliers) on 1 and 2
// threads, reported as points per second and per core; and a small basin. The 1 -> 2 rank
// MPI speed-up is measured with the command line (docs/performance.md, "Scans").
#include <benchmark/benchmark.h>

#include <thread>

#include "gaitcont/io/specs.h"
#include "gaitcont/models.h"
#include "gaitcont/scan/scan.h"

namespace {

using namespace gaitcont;

std::unique_ptr<ReturnMap> SeedMap() {
  auto map = MakeReturnMap("torso_biped");  // Table I
  IntegratorOptions io = map->integrator();
  io.max_time = 3.0;  // `gaitcont scan`'s default --max-step-time
  map->set_integrator(io);
  return map;
}

void Report(benchmark::State& state, long points, long ok, int threads) {
  const double per_iteration = static_cast<double>(points);
  state.counters["points"] = per_iteration;
  state.counters["gaits"] = static_cast<double>(ok);
  state.counters["points_per_s"] =
      benchmark::Counter(per_iteration, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["points_per_s_per_core"] =
      benchmark::Counter(per_iteration / threads, benchmark::Counter::kIsIterationInvariantRate);
}

long CountOk(const std::string& csv) {
  long ok = 0;
  for (std::size_t p = 0; (p = csv.find(",ok,", p)) != std::string::npos; ++p) ++ok;
  return ok;
}

// The 61 x 51 (psi, R) map of the seed walker on state.range(0) threads, with or without the
// anticipation of singular failures (sim/failure_approach.h) and the stiff method
// (sim/stiffness_switching.h).
void GaitMap61x51(benchmark::State& state, bool anticipate, bool stiff_switching = true) {
  auto map = SeedMap();
  IntegratorOptions io = map->integrator();
  io.anticipate_failures = anticipate;
  io.stiff_switching = stiff_switching;
  map->set_integrator(io);
  ScanOptions o;
  o.grid = ParseGrid("psi=-0.2:0.1:61,R=0:0.5:51");
  o.threads = static_cast<int>(state.range(0));
  long ok = 0;
  for (auto _ : state) {
    const ScanResult r = RunScan(*map, o);
    ok = CountOk(r.csv);
    benchmark::DoNotOptimize(r.csv.data());
  }
  Report(state, o.grid.size(), ok, o.threads);
}

void BM_GaitMap61x51(benchmark::State& state) { GaitMap61x51(state, true); }
BENCHMARK(BM_GaitMap61x51)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The same map with steps integrated on into a singular failure's zero: what ending them
// early buys.
void BM_GaitMap61x51NoAnticipation(benchmark::State& state) { GaitMap61x51(state, false); }
BENCHMARK(BM_GaitMap61x51NoAnticipation)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// The same map with every stance integrated by DOP853 alone: what the stiff method buys.
void BM_GaitMap61x51NoStiffSwitching(benchmark::State& state) { GaitMap61x51(state, true, false); }
BENCHMARK(BM_GaitMap61x51NoStiffSwitching)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// The same map without warm starts: what continuation along the lines buys.
void BM_GaitMap61x51Cold(benchmark::State& state) {
  auto map = SeedMap();
  ScanOptions o;
  o.grid = ParseGrid("psi=-0.2:0.1:61,R=0:0.5:51");
  o.threads = 1;
  o.warm_start = false;
  long ok = 0;
  for (auto _ : state) {
    const ScanResult r = RunScan(*map, o);
    ok = CountOk(r.csv);
    benchmark::DoNotOptimize(r.csv.data());
  }
  Report(state, o.grid.size(), ok, 1);
}
BENCHMARK(BM_GaitMap61x51Cold)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// A 21 x 21 basin in (theta1, thetadot1) around Table I's gait, up to 100 steps each.
void BM_Basin21x21(benchmark::State& state) {
  auto map = SeedMap();
  ScanOptions o;
  o.kind = ScanKind::kBasin;
  o.grid = ParseGrid("theta1=-0.3:-0.15:21,thetadot1=0.7:1.1:21");
  o.threads = 1;
  long ok = 0;
  for (auto _ : state) {
    const ScanResult r = RunScan(*map, o);
    ok = CountOk(r.csv);
    benchmark::DoNotOptimize(r.csv.data());
  }
  Report(state, o.grid.size(), ok, 1);
}
BENCHMARK(BM_Basin21x21)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
