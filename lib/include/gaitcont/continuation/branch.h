// Branches of periodic gaits: continuation of the fixed points of P(z; p) - z in a named
// parameter p, with the gait figures, the multipliers and the events along the way.
//
// Method (pseudo-arclength, as in AUTO and COCO; see docs/continuation.md):
//   unknowns      y = (z, q), q = p / sigma with sigma = parameter_scale, so that arclength
//                 ds^2 = dp^2 + sigma^2 ||dz||^2 is measured in the parameter's units;
//   residual      F(y) = P(z; p) - z, DP exact (ReturnMap::EvaluateWithJacobian), dP/dp by
//                 central differences through SetParameter on the continuation's own clone;
//   tangent       the null vector of [DP - I, sigma dP/dp], oriented along the branch;
//   predictor     y_pred = y_k + h t_k (plus the curvature through the previous point);
//   corrector     Newton on the bordered system F(y) = 0, t_k . (y - y_pred) = 0 (it stays
//                 regular at a fold, where DP - I is singular), a chord in the dP/dp column;
//   step control  h grows after quick corrections, shrinks after slow or failed ones and when
//                 the tangent turns by more than max_turn.
// Natural-parameter continuation (an option) fixes q = q_k + h instead; it cannot pass a fold.
//
// Events are detected by sign changes of test functions between accepted points
// (continuation/bifurcation.h) and located by the Illinois variant of regula falsi on the
// arclength of the step, each trial point corrected onto the branch, until the bracket is
// narrower than event_tolerance in the parameter. A branch along which the step starts to fail
// ends there: the boundary is located by bisection between the last good point and the
// failing one, to end_tolerance, and named by the failure (controller singularity, fall,
// no heel strike; an integrator that runs out of steps before the heel strike is a stall, no
// heel strike too; any other integrator failure or a non-finite state ends it as
// `end`/step_failed). A branch whose gait degenerates to standing still (speed or step
// length below degenerate_fraction of the start's) ends there as `end`/degenerate_gait.
//
// Bad options throw std::invalid_argument naming the field; numerical outcomes (no gait at
// the start, a corrector that fails at the smallest step) are reported in the summary.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitcont/continuation/bifurcation.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

enum class ContinuationMethod {
  kPseudoArclength,   // passes turning points
  kNaturalParameter,  // p stepped directly; stops at a turning point
};
std::string_view ToString(ContinuationMethod method);                    // "arclength", "natural"
ContinuationMethod ContinuationMethodFromString(std::string_view name);  // throws

// Reported after every accepted point (from the thread computing the branch; RunBranches
// serialises the calls).
struct ContinuationProgress {
  std::string_view label;  // the branch's label
  int points = 0;          // points accepted so far
  double parameter = 0.0;  // at the last point
  bool stable = false;
  double speed = 0.0;  // the gait figures of the last point
  double period = 0.0;
  double max_multiplier_abs = 0.0;  // the largest |multiplier| there
};

struct ContinuationOptions {
  // The continued parameter (one of the map's parameter_info() names) and the interval of
  // the branch: a branch ends where it leaves [min(from, to), max(from, to)], with a last
  // point exactly on the bound. from != to; both inside the parameter's allowed range.
  std::string parameter;
  double from = 0.0;
  double to = 0.0;
  // Where the first gait is solved; NaN means `from`. A start inside the interval continues
  // both ways (toward `to`, then toward `from`) and reports one branch from the `from` end.
  double start = std::numeric_limits<double>::quiet_NaN();
  // How the first gait is found (initial guess, warm-up walk, tolerance).
  FixedPointOptions start_solver = DefaultStartSolver();

  ContinuationMethod method = ContinuationMethod::kPseudoArclength;
  // Step lengths, in the parameter's units (the arclength metric above). 0 picks
  // |to - from| / 20 (max), min(|to - from| / 50, max_step) (initial) and 1e-9 |to - from|
  // (min). Larger
  // steps are cheaper; max_step also sets how densely a smooth branch is sampled.
  double initial_step = 0.0;
  double max_step = 0.0;
  double min_step = 0.0;
  // sigma of the metric; 0 picks |to - from|, which weighs a sweep of the whole interval
  // like a unit change of z.
  double parameter_scale = 0.0;
  // The branch stops after this many points (per direction from the start).
  int max_points = 5000;
  // Newton iterations of one correction; more are a failed step (retried with a shorter one).
  int max_corrector_iterations = 8;
  // A point is on the branch when ||P(z) - z||_inf <= residual_tolerance (as the gait solver;
  // the integration tolerance limits how far below this the residual can go).
  double residual_tolerance = 1e-12;
  // A step whose tangent turns by more than this (rad) is retried with half the step.
  double max_turn = 0.35;
  // Detect and locate fold, period-doubling and Neimark-Sacker points.
  bool detect_bifurcations = true;
  // Events are located to a bracket this wide in the parameter (its units).
  double event_tolerance = 1e-10;
  // The ends where the step starts to fail, likewise; 0 means event_tolerance. Each trial of
  // that bisection corrects a gait next to the failure, often the dearest gaits of a branch.
  double end_tolerance = 0.0;
  // Events that end the branch where they are located (e.g. kFold, kPeriodDoubling and
  // kNeimarkSacker to follow only the stable part of a branch that starts stable).
  std::vector<BranchEventType> stop_at;
  // Relative central-difference step of dP/dp (times max(1, |p|)); 0 picks
  // DefaultFiniteDifferenceStep(map), the same trade-off as the Jacobian of the gait solver.
  double fd_relative_step = 0.0;
  // Gait figures with the refined minimum of the monitor and the invariant drift (about one
  // extra map evaluation per point); off: the monitor minimum is taken at the integrator's
  // steps and the drift is not tracked.
  bool refine_figures = false;
  // A point whose speed or step length is below this fraction of the start gait's is a
  // degenerate gait (the walker standing still): the branch ends before it. 0: never.
  double degenerate_fraction = 1e-2;
  // The period-2 branch of a period doubling is started this far (inf-norm of z) from the
  // located period-1 point, along the critical eigenvector.
  double switch_offset = 1e-3;
  // Names the branch in progress reports and in the summary.
  std::string label;
  std::function<void(const ContinuationProgress&)> progress;

  static FixedPointOptions DefaultStartSolver();
  // Checks the fields that do not depend on the map; false and a reason naming the field.
  bool IsValid(std::string* why) const;
};

// Why one direction of a branch ended.
enum class BranchTermination {
  kReachedTo,       // a last point was placed exactly on p = to
  kReachedFrom,     // ... on p = from (the backward direction, or a branch that turned back)
  kStopEvent,       // an event listed in ContinuationOptions::stop_at was located
  kPhysicalEnd,     // beyond a located parameter the step fails (singularity, fall, ...)
  kStepFailed,      // ... fails numerically (integrator failure, non-finite state)
  kStepTooSmall,    // the corrector failed at steps below min_step (the message says why)
  kTurningPoint,    // natural-parameter continuation met a fold it cannot pass ("fold")
  kDegenerateGait,  // the gait degenerates to standing still (speed or step length -> 0)
  kMaxPoints,       // max_points accepted
  kStartFailed,     // no gait at the start (the start solver's message)
  kSwitchFailed,    // branch switching found no period-2 gait next to the period doubling
  kNotRun,          // that direction was not computed (the start is at `from`)
};
std::string_view ToString(BranchTermination termination);

// One gait on the branch.
struct BranchPoint {
  double parameter = 0.0;
  SectionVector z;
  GaitFigures figures;
  std::vector<Multiplier> multipliers;  // sorted by modulus, largest first
  double max_multiplier_abs = 0.0;
  bool stable = false;     // every |multiplier| < 1
  double residual = 0.0;   // ||P(z) - z||_inf
  double arclength = 0.0;  // signed, from the start point, in parameter units
  int corrector_iterations = 0;
};

// A located event, or an end of the branch.
struct BranchEvent {
  BranchEventType type = BranchEventType::kEnd;
  double parameter = 0.0;  // located value (for a physical end: the last parameter with a gait)
  double bracket = 0.0;    // width of the final bracket in the parameter
  bool located = false;    // bracket <= event_tolerance
  SectionVector z;         // the gait at `parameter`
  GaitFigures figures;
  std::vector<Multiplier> multipliers;
  bool stable = false;
  Multiplier critical;      // the multiplier the event is about (bifurcation.h)
  double test_value = 0.0;  // the test function at the located point
  double arclength = 0.0;
  int after_point = -1;  // lies between points[after_point] and points[after_point + 1]
  // For the ends of a branch (kEnd and the physical types): why, and for a physical end the
  // outcome of the failing step beyond `parameter`.
  BranchTermination termination = BranchTermination::kNotRun;
  StepOutcome outcome = StepOutcome::kHeelStrike;
  std::string message;
};

// An event's name in tables, CSV and JSON: "fold", "period_doubling", "neimark_sacker",
// "end", or for a physical end its outcome's name ("singularity", "fall", "no_heel_strike",
// a model's own kind).
std::string_view EventName(const BranchEvent& e);

struct [[nodiscard]] BranchSummary {
  std::string label;
  std::string parameter;
  double from = 0.0, to = 0.0, start = 0.0;
  int period = 1;  // steps of the walker per iteration of the map (2: a period-doubled branch)
  std::vector<std::pair<std::string, double>> settings;  // other parameters set for this branch
  ContinuationMethod method = ContinuationMethod::kPseudoArclength;
  FixedPointSummary start_solve;  // how the first gait was found
  std::string origin;             // for a switched branch: where it was started

  // Ordered along the branch from the `from` end (a switched branch: from the bifurcation).
  std::vector<BranchPoint> points;
  std::vector<BranchEvent> events;  // ordered along the branch, its ends included

  BranchTermination termination = BranchTermination::kNotRun;  // toward `to`
  std::string message;
  BranchTermination backward_termination = BranchTermination::kNotRun;  // toward `from`
  std::string backward_message;

  long map_evaluations = 0;       // evaluations of P without the Jacobian
  long jacobian_evaluations = 0;  // evaluations of P with DP
  // Evaluations of P, with or without DP, that the search for the start's gait took
  // (BranchJob::find_start), not counted above: the gait finder's, found or not.
  long start_search_evaluations = 0;
  int rejected_steps = 0;
  double seconds = 0.0;  // wall time, the search for the start included

  // A branch with at least one point (the start was found).
  bool IsSolutionUsable() const { return !points.empty(); }
  std::vector<const BranchEvent*> EventsOf(BranchEventType type) const;
  // The parameter range the branch covers (its points and located events with a gait), not
  // the interval asked for; false when it has no gait.
  bool CoveredRange(double* lo, double* hi) const;
  // How one end reads: a physical end by its event (singularity, fall, no_heel_strike), any
  // other by its termination (reached_to, fold, degenerate_gait, ...).
  std::string EndName(BranchTermination termination, bool backward) const;
  // One line: the points, the range covered (and the interval asked for), the bifurcations,
  // the ends.
  std::string BriefReport() const;
  std::string FullReport() const;
};

// Continues the gait of `map` (its current parameters) in options.parameter. The map is
// cloned; `map` itself is not changed. Throws std::invalid_argument for bad options (unknown
// parameter, from/to/start outside the interval or the parameter's range, ...).
BranchSummary ContinueBranch(const ReturnMap& map, const ContinuationOptions& options);

// Branch switching at a period doubling located on a branch of `map` (same parameters): the
// period-2 branch, fixed points of P o P (IteratedReturnMap), is started next to the located
// point along the critical eigenvector (offset switch_offset, orthogonal to the period-1
// tangent) and continued away from it within [from, to] of `options` (options.start is not
// used). Throws std::invalid_argument when `event` is not a period doubling.
BranchSummary ContinuePeriodDoubled(const ReturnMap& map, const BranchEvent& event,
                                    const ContinuationOptions& options);

// What the search for a branch's first gait found (BranchJob::find_start).
struct StartSearch {
  std::optional<SectionVector> z;  // the gait's fixed point; none found: empty
  std::string why;                 // without z: why there is none
  long map_evaluations = 0;        // evaluations of P, with or without DP, the search took
};

// One branch of a family: parameters set on a clone of the map, then a continuation.
struct BranchJob {
  std::string label;
  std::vector<std::pair<std::string, double>> settings;  // applied with SetParameters
  ContinuationOptions options;
  // Also continue the period-2 branch from every period doubling the branch locates.
  bool switch_period_doubling = false;
  // Finds the first gait on the job's map (settings applied, the continued parameter at the
  // start): its fixed point becomes the start solver's guess, or, when it finds none, the
  // branch has no start and the search's `why` says why; its evaluations are the branch's
  // start_search_evaluations. Empty: the start solver's own start.
  std::function<StartSearch(const ReturnMap& map)> find_start;
};

// Runs the jobs on `threads` threads (0: the machine's cores), each on its own clone of
// `map`. Returns, in job order, each job's branch followed by its period-2 branches: the
// result does not depend on the thread count. `progress` (optional) is called under a lock.
// Bad settings or options throw std::invalid_argument before any branch starts.
std::vector<BranchSummary> RunBranches(
    const ReturnMap& map, const std::vector<BranchJob>& jobs, int threads,
    const std::function<void(const ContinuationProgress&)>& progress = {});

// The jobs of `gaitcont continue --for NAME=V1,V2,...`: one per value, labelled "NAME=V".
std::vector<BranchJob> FamilyJobs(const ContinuationOptions& options,
                                  const std::string& family_parameter,
                                  const std::vector<double>& values,
                                  bool switch_period_doubling = false);

}  // namespace gaitcont
