// A scan set up on a map (scan/scan.h): the points it solves, line by line, and the CSV rows
// and signature they make.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/scan/scan_options.h"

namespace gaitcont {

// FNV-1a 64-bit hash (the checkpoint's signature and record checksums).
std::uint64_t Fnv1a64(std::string_view text);

struct ScanPoint {
  long index = 0;
  std::vector<double> coordinates;  // one per axis
  std::string status = "ok";        // "ok" or the failure (see above)
  bool ok() const { return status == "ok"; }
  // gait
  SectionVector z;   // z* (converged only)
  SectionMatrix dp;  // DP(z*) exact, when computed (the next cell's Broyden start; not written)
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
  int gaits = 0;             // all_gaits: distinct gaits found
  std::string other_gaits;   // all_gaits: the others, "speed/max_mu/stable;..."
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
  // The solved cells behind `previous` on its line, each one grid step further and reached
  // from the next farther one by Newton (one branch): what z* and DP are extrapolated from.
  struct Behind {
    const ScanPoint* one = nullptr;  // the cell before `previous`
    const ScanPoint* two = nullptr;  // the cell before `one` (only with `one`)
  };
  // Newton (Broyden from its DP) from the solved cell `previous`, with `work` at the cell's
  // parameters; a change of stability or a jump of z* checked by homotopy from `previous`.
  // With cells `behind`, first from z* and DP extrapolated through them and `previous`, then
  // from `previous` alone if that fails. Sets p's warm_start, found_by and branch_switch; true
  // with the gait in `out`.
  bool WarmStart(ReturnMap* work, const ScanPoint& previous, Behind behind, GaitResult* out,
                 ScanPoint* p) const;
  // First pass of a line: Newton from the previous solved cell (`behind`: see WarmStart),
  // else walking (cheap).
  ScanPoint SolveGaitPoint(ReturnMap* work, long index, const ScanPoint* previous, Behind behind,
                           bool* interrupted) const;
  // Second pass, where Newton from `source` fails: the solved cell `source` of the line
  // followed to cell `index` by homotopy;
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

}  // namespace gaitcont
