// What a scan computes and how (scan/scan.h): its kind, grid, gait options, threads and
// checkpoint, and the progress it reports.
#pragma once

#include <functional>
#include <string>
#include <string_view>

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

}  // namespace gaitcont
