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

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/scan/grid.h"

namespace gaitcont {

enum class ScanKind { kGait, kBasin };
std::string_view ToString(ScanKind kind);  // "gait", "basin"
// Throws std::invalid_argument "FIELD: 'TEXT' is not allowed: gait or basin".
ScanKind ScanKindFromString(std::string_view text, std::string_view field = "--what");

struct ScanProgress {
  long lines_done = 0;  // finished lines, resumed ones included
  long lines_total = 0;
  long points_done = 0;  // points of the finished lines
  long points_total = 0;
  long points_this_run = 0;  // points computed by this run (the rate's numerator)
  double seconds = 0.0;      // since this run started
};
// "scan: 1530/3111 points (49.2%), 412.3 points/s, 3.8 s left".
std::string ProgressLine(const ScanProgress& p);

struct ScanOptions {
  ScanKind kind = ScanKind::kGait;
  Grid grid;
  // The gait solver at each point (and for the basin's z*). Default: Newton with the exact
  // Jacobian, multipliers from the variational equations only (the fd ones would triple the
  // cost of a point for a cross-check that `gaitcont gait` already offers).
  GaitOptions gait = DefaultGait();
  // Warm starts along a line: the previous converged point's z* is the next initial guess; a
  // warm solve that fails is retried from the cold start (walking from the default start).
  bool warm_start = true;
  // Gait: at every cell also run every strategy of the gait finder and report how many
  // distinct gaits were found and the others' speed, max |multiplier| and stability (columns
  // gaits, other_gaits: "speed/max_mu/stable;..."). Slower.
  bool all_gaits = false;
  // Basin: steps walked at most from each initial state, and the distance to z* that counts
  // as arrived (inf-norm in section coordinates).
  int max_steps = 100;
  double tolerance = 1e-6;
  int threads = 0;  // 0: the machine's cores
  // The checkpoint file (empty: none). Finished lines are appended as they finish; a run with
  // the same signature resumes from them. A file of another signature is refused
  // (std::invalid_argument) unless `fresh`, which discards it.
  std::string checkpoint;
  bool fresh = false;
  // Testing aid: stop taking new lines once this many were computed by this run (0: never).
  // The run ends as if interrupted, its checkpoint consistent.
  long stop_after_lines = 0;
  // Called (serialised) after every finished line.
  std::function<void(const ScanProgress&)> progress;

  static GaitOptions DefaultGait();
  bool IsValid(std::string* why) const;
};

// One grid point's result.
struct ScanPoint {
  long index = 0;
  std::vector<double> coordinates;  // one per axis
  std::string status = "ok";        // "ok" or the failure (see above)
  bool ok() const { return status == "ok"; }
  // gait
  SectionVector z;  // z* (converged only)
  GaitFigures figures;
  double max_multiplier_abs = 0.0;
  bool stable = false;
  double residual = 0.0;
  int iterations = 0;
  bool warm_start = false;  // started from the previous point's z*
  std::string found_by;     // the strategy that found the gait (GaitStrategy's name)
  // The gait is not on the branch of the previous cell's gait: following that gait to this
  // cell failed (a fold between them), and the gait here was found otherwise.
  bool branch_switch = false;
  double step_change = 0.0;  // ||z* - z* of the previous cell||_inf (0: no previous cell)
  int gaits = 0;                    // all_gaits: distinct gaits found
  std::string other_gaits;          // all_gaits: the others, "speed/max_mu/stable;..."
  // basin
  int steps = -1;         // steps to arrive (ok only)
  double distance = 0.0;  // ||z_k - z*||_inf at the last state reached
};

// The scan's fixed part: the options checked against the map, the CSV header, and for a basin
// the gait z*. Solves lines; used alike by the threads of RunScan and by MPI ranks.
class ScanSetup {
 public:
  // Throws std::invalid_argument naming the field (--grid, --what, ...) for bad options or an
  // axis that is not a parameter (gait) / section coordinate (basin) of the map, or an axis
  // range the model rejects.
  ScanSetup(const ReturnMap& map, const ScanOptions& options);

  const ScanOptions& options() const { return options_; }
  const Grid& grid() const { return options_.grid; }
  const ReturnMap& map() const { return *map_; }
  // Basin: was the gait found? (A gait scan is always usable.)
  bool usable() const { return failure_.empty(); }
  const std::string& failure() const { return failure_; }
  const SectionVector& gait_z() const { return z_star_; }

  std::string Header() const;  // the CSV header line, "\n"-terminated
  // Everything that determines the results: model, parameters, choices, integrator, kind,
  // grid, solver and basin options. Its hash keys the checkpoint.
  std::string Signature() const;
  std::uint64_t SignatureHash() const;

  // Solves line `line` on `work` (a clone of map(); its parameters are changed). A point
  // stopped by InterruptRequested() leaves the line incomplete: `interrupted` is set and
  // the result must be discarded.
  std::vector<ScanPoint> SolveLine(ReturnMap* work, long line, bool* interrupted) const;
  // The CSV rows of a solved line.
  std::string LineCsv(const std::vector<ScanPoint>& points) const;
  // Header plus the lines' rows in line order; every line must be present.
  std::string Csv(const std::map<long, std::string>& lines) const;

 private:
  // First pass of a line: Newton from the previous solved cell, else walking (cheap).
  ScanPoint SolveGaitPoint(ReturnMap* work, long index, const ScanPoint* previous,
                           bool* interrupted) const;
  // Second pass: the solved cell `source` of the line followed to cell `index` by homotopy;
  // with no source, the gait finder from the model's references. `end_located` is set when
  // the branch followed ends (fold, physical end) before the cell.
  ScanPoint FollowToPoint(ReturnMap* work, long index, const ScanPoint* source,
                          bool* end_located) const;
  // The gait cells of a line, both passes.
  std::vector<ScanPoint> SolveGaitLine(ReturnMap* work, long line, bool* interrupted) const;
  // The solved cell `point` as a starting gait for the gait finder's homotopy.
  HomotopySource Source(const ReturnMap& work, const ScanPoint& point) const;
  ScanPoint WalkBasinPoint(const ReturnMap& work, long index, bool* interrupted) const;

  ScanOptions options_;
  std::unique_ptr<ReturnMap> map_;
  std::vector<int> section_axis_;  // basin: section index of each axis
  SectionVector z_star_;
  std::string failure_;
};

// Finished lines kept in a file: a header with the signature's hash, then one record per
// line. A record is written whole by one write(2) and closed by a checksum line, so a killed
// run leaves at worst a truncated last record, which the next open drops.
//
//   gaitcont-scan-checkpoint 1 <hash> <lines>
//   line <k> <bytes> <fnv1a64 of the text>
//   <text: the line's CSV rows>
//   end <k>
class ScanCheckpoint {
 public:
  // Opens `path` (creating it) for the setup's signature and reads its finished lines.
  // Holds an exclusive lock (flock on PATH.lock) until destroyed or Remove(). Throws
  // std::invalid_argument when another run holds the lock, when the file holds another
  // signature (unless `fresh`, which starts it anew), or is not a regular file of at most
  // kMaxCheckpointBytes (common/input_file.h); std::runtime_error on I/O failure.
  ScanCheckpoint(std::string path, const ScanSetup& setup, bool fresh);
  ~ScanCheckpoint();
  ScanCheckpoint(const ScanCheckpoint&) = delete;
  ScanCheckpoint& operator=(const ScanCheckpoint&) = delete;

  const std::string& path() const { return path_; }
  // The lines read at open (line -> CSV rows).
  const std::map<long, std::string>& resumed() const { return resumed_; }
  // Appends a finished line; thread-safe. Throws std::runtime_error on I/O failure.
  void Append(long line, const std::string& text);
  // Deletes the file and its lock (after the final CSV was written).
  void Remove();

 private:
  std::string path_;
  void Lock();
  void Unlock();
  void Open(const ScanSetup& setup, bool fresh);  // reads, cleans and opens for appends

  std::map<long, std::string> resumed_;
  int fd_ = -1;
  int lock_fd_ = -1;
  std::mutex mutex_;
};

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

// FNV-1a 64-bit hash (the checkpoint's signature and record checksums).
std::uint64_t Fnv1a64(std::string_view text);

}  // namespace gaitcont
