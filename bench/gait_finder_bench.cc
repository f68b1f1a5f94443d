// The gait finder from the parameters alone: Table I (the reference itself), single
// parameters changed from Table I (found by homotopy from it), and a target beyond the psi
// fold (every strategy fails). Each iteration is a whole cold `gaitcont gait` solve, the
// reference's fixed point solved once per process and cached as in the command line.
// Figures go to docs/performance.md.
#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <vector>

#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/models.h"

namespace {

using namespace gaitcont;

void Find(benchmark::State& state, std::vector<std::pair<std::string, double>> values,
          bool expect_found) {
  auto map = MakeReturnMap("torso_biped");
  map->SetParameters(values, {});
  GaitFinderOptions o;  // as `gaitcont gait`: Newton, both kinds of multipliers
  o.gait.floquet_fd = true;
  long evaluations = 0;
  for (auto _ : state) {
    const GaitResult g = FindGait(*map, o);
    if (g.converged != expect_found) state.SkipWithError("unexpected outcome");
    evaluations += g.fixed_point.map_evaluations;
    benchmark::DoNotOptimize(g.fixed_point.z.data());
  }
  state.counters["map_evals"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
}

void BM_FindGait_TableI(benchmark::State& s) { Find(s, {}, true); }
void BM_FindGait_lT_0_7(benchmark::State& s) { Find(s, {{"l_T", 0.7}}, true); }
void BM_FindGait_mT_10(benchmark::State& s) { Find(s, {{"m_T", 10.0}}, true); }
void BM_FindGait_R_0(benchmark::State& s) { Find(s, {{"R", 0.0}}, true); }
void BM_FindGait_psi_m0_1(benchmark::State& s) { Find(s, {{"psi", -0.1}}, true); }
void BM_FindGait_R_0_1_lT_0_9(benchmark::State& s) { Find(s, {{"R", 0.1}, {"l_T", 0.9}}, true); }
void BM_FindGait_BeyondFold_psi_0_1(benchmark::State& s) { Find(s, {{"psi", 0.1}}, false); }

BENCHMARK(BM_FindGait_TableI)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindGait_lT_0_7)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindGait_mT_10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindGait_R_0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindGait_psi_m0_1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindGait_R_0_1_lT_0_9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FindGait_BeyondFold_psi_0_1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
