// Design maps and basins of attraction over a grid (scan/grid.h), on threads, with a
// checkpoint that a rerun resumes from.
//
// Two kinds of scan:
//   gait   each grid point sets model parameters; the gait is solved there (SolveGait),
//          warm-started from the previous converged point of its line (continuation along
//          the grid's fastest axis), and its speed, period, step length, largest |Floquet
//          multiplier| and stability are reported, or the named failure.
//   basin  each grid point is an initial section state (the axes name section coordinates,
//          the others keep the gait's value); the walker is stepped from it until
//          ||z_k - z*||_inf < tolerance (z* the gait at the map's parameters), and the number
//          of steps k is reported, or the failure that stopped it.
//
// Determinism: a line (the points along the last axis) is solved sequentially on one clone of
// the map, each line from the same cold start, so a line's rows depend on nothing but the
// line; lines are shared among threads (or MPI ranks, apps/gaitcont/scan_mpi.cc) in any order
// and the CSV is assembled in line order. The CSV is therefore byte-identical whatever the
// number of threads or ranks, and whether the run was resumed.
//
// CSV columns (gait):
//   index, <axis names>, status, speed, period, step_length, max_multiplier_abs, stable,
//   <section names> (z*), residual, iterations, warm_start
// CSV columns (basin):
//   index, <axis names>, status, steps, distance
// `status` is "ok" or the failure: for a gait singularity, fall, no_heel_strike, non_finite,
// integrator_failure (the step that failed), max_iterations, no_progress, singular_jacobian
// (the solver), floquet_failed, invalid_parameters (the point's parameter set is rejected by
// the model, e.g. R >= a + b); for a basin the step outcome of the failed step, or
// not_converged (max_steps walked without reaching the gait). Numbers are written in the
// shortest form that reads back to the same double; a number that does not exist at a failed
// point is an empty field, never NaN.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gaitcont/scan/checkpoint.h"
#include "gaitcont/scan/scan_options.h"
#include "gaitcont/scan/scan_setup.h"

namespace gaitcont {

struct LinesRun {
  long computed = 0;
  bool interrupted = false;  // InterruptRequested() was seen
  bool stopped = false;      // stop_after_lines reached
};

// Solves `lines` on `threads` threads (0: the machine's cores), each thread on its own clone
// of the setup's map; `sink` receives each finished line's CSV rows, serialised, as it
// finishes. Threads take no new line once interrupted or stop_after lines were computed
// (0: no limit). Exceptions from `sink` or a line are rethrown after the threads joined.
LinesRun ComputeLines(const ScanSetup& setup, const std::vector<long>& lines, int threads,
                      long stop_after,
                      const std::function<void(long line, const std::string& text)>& sink);

struct [[nodiscard]] ScanResult {
  std::string csv;  // the whole CSV when complete, else empty
  long lines_total = 0;
  long lines_resumed = 0;   // read from the checkpoint
  long lines_computed = 0;  // computed by this run
  long points_computed = 0;
  bool complete = false;
  bool interrupted = false;  // Ctrl-C (InterruptRequested) or stop_after_lines
  std::string failure;       // basin: the gait could not be found (then no points)
  double seconds = 0.0;
  bool IsSolutionUsable() const { return complete && failure.empty(); }
};

// The whole scan in this process: opens the checkpoint (when options.checkpoint is set),
// computes the missing lines on threads, appends each to the checkpoint, and assembles the
// CSV. Does not write the CSV or remove the checkpoint: the caller writes the CSV atomically
// and then removes the checkpoint (so a kill in between loses nothing). Throws
// std::invalid_argument for bad options.
ScanResult RunScan(const ReturnMap& map, const ScanOptions& options,
                   std::function<void(const std::string&)> log = {});

}  // namespace gaitcont
