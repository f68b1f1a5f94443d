function(gaitcont_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gaitcont::gaitcont gaitcont::studies benchmark::benchmark)
  gaitcont_set_warnings(${name})
  gaitcont_pch(${name} bench ${GAITCONT_PCH_COMMON} <benchmark/benchmark.h>)
endfunction()

# Without the precompiled headers: this benchmark instantiates odeint's own steppers, whose
# false -Wuninitialized (g++ 12) its source silences around the odeint include; through a
# precompiled header that include would come before the pragma.
add_executable(dop853_bench dop853_bench.cc)
target_link_libraries(dop853_bench PRIVATE gaitcont::gaitcont benchmark::benchmark)
gaitcont_set_warnings(dop853_bench)
gaitcont_add_bench(return_map_bench return_map_bench.cc)
gaitcont_add_bench(optimize_bench optimize_bench.cc)
gaitcont_add_bench(continuation_bench continuation_bench.cc)
gaitcont_add_bench(scan_bench scan_bench.cc)
gaitcont_add_bench(gait_finder_bench gait_finder_bench.cc)
