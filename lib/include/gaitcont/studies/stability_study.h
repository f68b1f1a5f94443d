// The region of stable walking in planes of two parameters: for each plane (p1, p2) a design
// map of the largest |Floquet multiplier| over a grid (scan/scan.h), and the bifurcation
// curves that bound the stable region (continuation/bifurcation_curve.h).
//
// For each plane:
//   1. the branch of gaits in p1 over [from, to] at the map's value of p2 (continuation/
//      branch.h) locates the folds, period doublings and Neimark-Sacker points;
//   2. each of them is followed as a curve in (p1, p2) while p2 stays in [from2, to2] and p1
//      in [from, to] (a curve ends on those bounds, at a codimension-two point that ends it,
//      or where the walker's step fails);
//   3. the scan solves the gait at every point of the grid p2 (slow) x p1 (fast), warm
//      started along p1.
// The two are independent computations of one boundary: where a scan line's gaits turn from
// stable to unstable, a curve crosses that line (tests/continuation/stability_study_test.cc).
// The region's other edges are the ends of the gaits themselves (the controller singularity,
// a fall, a step that never strikes the ground), where the scan's points fail.
//
// For the seed walker the default planes are (psi, R) and (l_T, R), the other parameters as
// Table I: in (psi, R) a fold bounds stable walking at large psi and the slow gaits near the
// controller singularity at negative psi; in (l_T, R) a period doubling at long torsos.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

struct StabilityPlane {
  std::string parameter;  // p1, drawn across
  double from = 0.0;
  double to = 0.0;
  int points = 31;         // grid values of p1
  std::string parameter2;  // p2, drawn up
  double from2 = 0.0;
  double to2 = 0.0;
  int points2 = 19;  // grid values of p2

  // "psi_R": the stem of the plane's files.
  std::string Name() const;
};

struct StabilityStudyOptions {
  std::vector<StabilityPlane> planes = DefaultPlanes();
  // A step that has not struck the ground after this long fails (s). The slowest gaits of the
  // default planes, next to the controller singularity, have periods of a few seconds.
  double max_step_time = 3.0;
  int threads = 0;  // 0: all cores
  // Called between the stages of the study with a line saying what comes next.
  std::function<void(const std::string&)> progress;

  // (psi, R): psi in [-0.2, 0.1] rad, R in [0, 0.45] m; (l_T, R): l_T in [0, 1.2] m, R in
  // [0, 0.45] m. Grids of 31 x 19 points.
  static std::vector<StabilityPlane> DefaultPlanes();
  // False and a reason naming the field when an option is out of range for `map`.
  bool IsValid(const ReturnMap& map, std::string* why) const;
};

struct StabilityPlaneResult {
  StabilityPlane plane;
  std::string scan_csv;  // the scan's CSV (scan/scan.h columns); empty if interrupted
  long scan_points = 0;
  long stable_points = 0;
  BranchSummary branch;              // in p1 at the map's p2: where the curves start
  std::vector<CurveSummary> curves;  // one per bifurcation located on the branch, in order
  double seconds = 0.0;
};

struct [[nodiscard]] StabilityStudy {
  std::string model;
  std::vector<StabilityPlaneResult> planes;
  bool interrupted = false;
  double seconds = 0.0;

  // Every plane's scan is complete (a plane without curves is a result: no bifurcation).
  bool IsSolutionUsable() const;
};

// Runs the study on `map` (its parameters are the base point of every plane). Throws
// std::invalid_argument for bad options.
StabilityStudy RunStabilityStudy(const ReturnMap& map, const StabilityStudyOptions& options);

// The files of a plane, in the study's output directory: the scan and each curve (CurveCsv's
// columns), numbered in the order of the branch's events.
std::string StabilityScanFile(const StabilityPlane& plane);  // stability_psi_R_scan.csv
std::string StabilityCurveFile(const StabilityPlane& plane, const CurveSummary& curve,
                               int k);  // stability_psi_R_fold_1.csv

// A table per plane: the grid, the stable points, each curve's kind, range and ends.
std::string StabilityReport(const StabilityStudy& study);

}  // namespace gaitcont
