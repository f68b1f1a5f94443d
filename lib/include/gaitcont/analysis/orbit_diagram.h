// The orbit (bifurcation) diagram of a walker over one parameter: at each value of a grid,
// a long walk from a start, its last `keep` section states kept. Goswami, Thuilot and Espiau
// ("A study of the passive gait of a compass-like biped robot: symmetry and chaos", IJRR
// 17(12), 1998) drew the compass gait's period-doubling cascade to chaos this way over the
// slope angle. Each value is walked independently from the same start, on several threads
// (internal::RunOnThreads), so the diagram does not depend on the thread count.
//
// The period of a column is the smallest p <= keep / 2 with ||z_{j+p} - z_j||_inf <=
// period_tolerance max(1, ||z_j||_inf) for every kept j; 0 when there is none (chaos, a
// longer period, or a walk not yet settled).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

struct OrbitDiagramOptions {
  std::string parameter;               // a parameter of the map
  double from = 0.0, to = 0.0;         // the grid: `points` values from `from` to `to`, both ends
  int points = 101;                    // 2 .. 100000
  int transient = 1000;                // steps walked before keeping (0 .. 10^7)
  int keep = 64;                       // steps kept (2 .. 100000)
  double period_tolerance = 1e-6;      // relative (1e-14 .. 1e-2)
  int threads = 0;                     // 0: all cores
  std::optional<SectionVector> start;  // the walks' start (default: the model's DefaultStart)
  // Called after each value is done (done values, total), from the worker threads, serialised.
  std::function<void(int done, int total)> progress;
  bool IsValid(std::string* why) const;
};

struct OrbitColumn {
  double value = 0.0;
  bool ok = false;                    // the walk completed every step
  std::string message;                // why not (the failed step's outcome and number)
  std::vector<SectionVector> states;  // the kept section states, in order
  int period = 0;                     // 0: no period found (see the top of this file)
};

struct OrbitDiagram {
  std::string parameter;
  std::vector<OrbitColumn> columns;  // in grid order
  bool interrupted = false;          // stopped on request: columns incomplete
  // The first grid value, going from `from` to `to`, of period 2 right after a column of
  // period 1: the first period doubling seen; none when no period-1 column is followed by a
  // period-2 one (a change from period 1 to no period, a longer period or a fall is not a
  // period doubling).
  std::optional<double> FirstPeriodDoubling() const;
};

// Throws std::invalid_argument for bad options (naming the field) or an unknown parameter.
OrbitDiagram ComputeOrbitDiagram(const ReturnMap& map, const OrbitDiagramOptions& options);

// The smallest period of `states` under the rule above.
int DetectPeriod(const std::vector<SectionVector>& states, double tolerance);

}  // namespace gaitcont
