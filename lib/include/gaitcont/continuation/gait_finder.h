// The gait finder: a periodic gait from the parameters alone, wherever one exists, and where
// none is found a reason from every strategy tried.
//
// Strategies, in order, each reported in GaitResult::attempts:
//   1. guess       the solver from the user's guess, when given;
//   2. homotopy    from each of the model's reference gaits (ReturnMap::ReferenceGaits) whose
//                  choices (e.g. the control law) are the target's: the reference is solved,
//                  then its fixed point is followed along the straight line from the
//                  reference's parameters to the target's by pseudo-arclength continuation in
//                  the homotopy parameter lambda (HomotopyReturnMap), so that a fold on the way
//                  is passed and reported. When the straight line fails, the parameters are
//                  changed one at a time, in the order of their relative change (largest
//                  last), as a second path. The gait found is the one on the branch connected
//                  to the reference;
//   3. warmup      walking from the model's default start, then the solver (stable gaits);
//   4. multistart  walking from default starts scaled by a few factors, then the solver.
// The first gait found ends the search (unless all_gaits); it is polished at the target by the
// requested solver (Newton or Ceres) so that its residual and multipliers are those of the
// requested method.
//
// Model-agnostic: it sees only the ReturnMap interface.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitcont/continuation/branch.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

// A solved gait to follow by homotopy instead of the model's references (e.g. a neighbouring
// cell of a scan, the base gait of a continuation family).
struct HomotopySource {
  std::string name;                                    // e.g. "psi = -0.05, R = 0.1"
  std::vector<std::pair<std::string, double>> values;  // its numeric parameters (all)
  SectionVector z;                                     // its fixed point
};

struct GaitFinderOptions {
  // Solver, tolerances and Floquet multipliers of the final gait; gait.fixed_point.initial_guess
  // is the user's guess (strategy 1).
  GaitOptions gait;
  bool homotopy = true;
  bool references = true;  // homotopy from the model's references (else from `source` only)
  bool warmup = true;
  bool multistart = true;
  // Followed before the model's references when given.
  std::optional<HomotopySource> source;
  // The period-k gait (1..8): fixed points of the k-th iterate of the map. For k > 1 the
  // homotopy follows the period-1 gait and switches to the period-k branch at a period
  // doubling on the way (k = 2); the other strategies solve P^k directly.
  int period = 1;
  // Try every strategy even after a gait was found, and report every distinct gait in
  // GaitResult::other_gaits (the first found stays the result).
  bool all_gaits = false;
  // Bounds the points of one homotopy (a guard against a path that winds on and on).
  int max_homotopy_points = 400;
  // Where a homotopy's path ends before the target (a fold, or a step that fails), the end is
  // located to this fraction of the path. The steps next to the controller singularity are
  // stiff (tens of milliseconds each); a caller that only needs to know that the path does not
  // reach the target (a scan's neighbouring cell) can ask for far less than the default.
  double homotopy_end_tolerance = 1e-4;
  // The largest step of a homotopy, as a fraction of its path (the first step is half of it).
  // A tenth crosses a long path (from a reference gait far away) in about a dozen points; a
  // path between neighbouring cells of a scan is short and can take larger steps.
  double homotopy_max_step = 0.1;

  bool IsValid(std::string* why) const;
};

// Sets the finder's strategies from their names, "guess", "homotopy", "warmup" and
// "multistart" (any subset, any order; the finder's order is fixed). Without "guess" the
// user's initial guess is dropped. Throws std::invalid_argument "FIELD: ..." (`field`: how
// the caller's user names the list) for an unknown name, an empty list, or "guess" alone with
// no initial guess (`guess_field`: where it is given).
void SetGaitStrategies(const std::vector<std::string>& names, std::string_view field,
                       std::string_view guess_field, GaitFinderOptions* options);

// Finds the gait of `map` at its current parameters. Bad options throw std::invalid_argument;
// every numerical outcome is in the result: converged with the strategy that found it last in
// `attempts`, or not converged (no fixed point, residual or figures) with each attempt's
// reason. The map is not changed.
GaitResult FindGait(const ReturnMap& map, const GaitFinderOptions& options);

// One line on how the gait was found, or why none was ("homotopy from Table I: ...; warmup:
// ...").
std::string GaitSearchSummary(const GaitResult& result);

// The value where a branch of `parameter` over [from, to] starts when none is given: the
// map's own value when it lies in the interval, else the nearer end. Throws
// std::invalid_argument for an unknown parameter.
double DefaultBranchStart(const ReturnMap& map, const std::string& parameter, double from,
                          double to);

// A branch's start search (BranchJob::find_start) from the gait finder's result: its fixed
// point when it found a gait, else why not; the finder's evaluations of P either way.
StartSearch StartSearchOf(const GaitResult& result);

// Gives every job the gait finder as its find_start (`gaitcont continue` and Python's
// continue_/branch): the base gait (`map` with the continued parameter at options.start,
// found from `guess` or by the finder) is solved once here, and each job's first gait is
// followed from it by homotopy before the model's references and the other strategies.
void UseGaitFinder(const ReturnMap& map, const ContinuationOptions& options,
                   const std::optional<SectionVector>& guess, std::vector<BranchJob>* jobs);

}  // namespace gaitcont
