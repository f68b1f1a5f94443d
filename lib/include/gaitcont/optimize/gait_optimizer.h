// The fastest stable gait: walking speed maximised over named model parameters within bounds
// (by default the torso offset psi and the foot radius R of the seed walker), the other
// parameters held, in particular the virtual slope phi: under UVPDW the specific resistance
// equals tan(phi) ([UVPDW], Sec. V-A, the display after Eq. 43), so the search trades no
// efficiency for speed.
//
// Problem (docs/optimization.md):
//   maximise   v(p) = Delta X_g / T of the period-1 gait at parameters p       (Eq. 24)
//   subject to lower <= p <= upper,
//              a period-1 gait exists at p (a converged fixed point of P with v > 0),
//              c_1 = max |multiplier| - (1 - margin)              <= 0   (stable, with margin)
//              c_2 = epsilon - min over the stance of thetadot_H  <= 0   (away from the
//                    singularity of the UVPDW law, Eq. 42)
// A point without a gait (or with parameters the model refuses, e.g. R >= a + b when a or b
// is optimised too) has no objective: optimize/optimizer.h explains how each algorithm sees
// it (constraint values kUndefinedConstraintValue, or the documented penalty). Nothing is
// thrown to NLopt and no NaN reaches it.
//
// Each evaluation solves the gait with Newton from the fixed point solved at
// the nearest parameters so far (FixedPointCache, distances in bound-scaled coordinates). If
// that fails, or the gait it finds is infeasible, the gait is solved again by walking from
// the model's default start (cold_retry): a warm start may land on an unstable gait where a
// stable one exists, and walking finds the attracting one when its basin holds the default
// start. The warm start matters: at R = 0.5 the seed walker has stable gaits for psi up to
// about 0.088 rad, but walking from the default start falls beyond psi ~ 0.05.
//
// Other objectives (GaitObjective): the largest stability margin 1 - max |multiplier| (the
// fastest decay of perturbations), and the least specific resistance at a target speed
// (|v - target_speed| <= speed_tolerance as a further constraint); the constraints above hold
// for each.
//
// "Fixed tan(phi)": phi is held by default. Any numeric parameter may be optimised (phi too,
// in which case the specific resistance is no longer fixed: the report says so).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitcont/optimize/optimizer.h"
#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

// What the optimiser maximises (or minimises) over the feasible gaits.
enum class GaitObjective {
  kSpeed,               // "speed": the walking speed v (maximised)
  kStabilityMargin,     // "stability_margin": 1 - max |multiplier| (maximised)
  kSpecificResistance,  // "specific_resistance": at the target speed (minimised)
};
std::string_view ToString(GaitObjective objective);
// Throws std::invalid_argument naming the allowed names.
GaitObjective GaitObjectiveFromString(std::string_view name);

// Gaits with a specific resistance above this count as having none (the penalty's base lies
// below every feasible objective, optimize/optimizer.h).
inline constexpr double kMaxSpecificResistance = 1e3;

struct GaitOptimizationOptions {
  GaitObjective objective = GaitObjective::kSpeed;
  // For kSpecificResistance: the speed the gait must have (m/s), finite and > 0, within
  // speed_tolerance (m/s, > 0).
  double target_speed = std::numeric_limits<double>::quiet_NaN();
  double speed_tolerance = 0.01;
  // The optimised parameters (numeric parameters of the map, each once) with bounds inside
  // each parameter's admissible range. Empty: the model's design variables
  // (ReturnMap::design_variables(); the seed walker: psi in [-0.3, 0.3] rad, R in [0, 0.5] m).
  std::vector<OptimizationVariable> variables;
  // Stable with a margin: max |multiplier| <= 1 - margin. 0 <= margin < 1. A larger margin
  // asks for faster decay of perturbations (by a factor of at least 1 - margin per step).
  double margin = 0.05;
  // epsilon: the minimum over the stance of the model's monitor (ReturnMap::monitor(); the
  // seed walker: thetadot_H in rad/s) must be at least this. Unset: the monitor's threshold
  // (the seed walker: 0.05 rad/s, about half the Table I value, since the UVPDW torque grows
  // as 1 / thetadot_H, Eq. 42). -infinity drops the constraint.
  std::optional<double> min_monitor;
  // Algorithm, evaluation budget, tolerances, seed, progress (optimize/optimizer.h).
  OptimizerOptions optimizer;
  // Fixed points kept for warm starts. More cost a linear search per evaluation (negligible
  // against a gait solve); fewer forget regions the global search visited long ago.
  int cache_size = 64;
  // Solve again by walking from the default start when the warm-started solve fails or finds
  // an infeasible gait (see the file comment). Costs ~2.5 ms per such point on the seed walker.
  bool cold_retry = true;
  // The fixed-point solver of every evaluation; initial_guess is set per evaluation. Its
  // residual_tolerance is how exactly a gait is located (1e-12 by default).
  FixedPointOptions gait_solver = DefaultGaitSolver();

  // Newton with the central-difference Jacobian. The exact one costs fewer map evaluations,
  // but the line search then evaluates it at every trial point, and near the controller
  // singularity (thetadot_H -> 0) one step with its variational equations takes up to ~25 ms:
  // the default optimisation took 2.4 s of CPU with it and 0.94 s without (docs/optimization.md).
  static FixedPointOptions DefaultGaitSolver();
  // Checks what does not depend on the map; false and a reason naming the field.
  bool IsValid(std::string* why) const;
};

struct [[nodiscard]] GaitOptimizationSummary {
  OptimizerSummary optimizer;  // algorithm, phases, NLopt's results, evaluations, best point
  std::string model;
  GaitObjective objective = GaitObjective::kSpeed;
  double target_speed = 0.0, speed_tolerance = 0.0;  // kSpecificResistance
  std::vector<OptimizationVariable> variables;
  std::vector<std::string> units;  // of the variables, as the model states them
  double margin = 0.0;
  std::string monitor, monitor_symbol, monitor_unit;  // the model's (ReturnMap::monitor())
  double min_monitor = 0.0;        // the bound applied to its stance minimum (-inf: none)
  unsigned long seed = 0;          // of the stochastic algorithms (options.optimizer.seed)
  std::vector<std::string> notes;  // e.g. "phi is optimised: tan(phi) is not fixed"

  // The starting parameters (the map's values of the variables) and the gait there.
  std::vector<double> start;
  bool start_clamped = false;  // the start lay outside the bounds; NLopt began at the nearest
                               // point of the box
  GaitResult start_gait;       // converged or not
  bool start_feasible = false;

  // The optimum: the fastest feasible point evaluated (valid when feasible_found).
  bool feasible_found = false;
  std::vector<double> optimum;  // in the order of `variables`
  GaitResult gait;              // its gait, exact multipliers included
  double speed = 0.0;
  double objective_value = 0.0;  // the objective at the optimum (specific resistance: itself)

  // Work.
  long points_solved = 0;        // parameter sets whose gait was solved (Solve calls)
  long start_reused = 0;         // 1 when the first evaluation was the start, solved already
  long gait_solves = 0;          // SolveGait calls
  long warm_starts = 0;          // solves from a cached fixed point
  long warm_start_failures = 0;  // ... that did not converge
  long cold_starts = 0;          // solves by walking from the default start
  long inadmissible_points = 0;  // parameter sets the model refused
  long map_evaluations = 0;      // evaluations of P by the gait solves (Floquet included)
  double seconds = 0.0;

  OptimizerTermination termination = OptimizerTermination::kNoFeasiblePoint;
  std::string message;

  bool IsSolutionUsable() const { return optimizer.IsSolutionUsable(); }
  double start_speed() const { return start_gait.converged ? start_gait.figures.speed : 0.0; }
  // v(optimum) - v(start); meaningful when both gaits exist.
  double gain() const { return speed - start_speed(); }
  // The variables of the optimum that lie on a bound (within 1e-6 of the bound width), as
  // "psi = 0.3 rad is on its upper bound"; empty without an optimum.
  std::vector<std::string> OnBounds() const;
  std::string BriefReport() const;
  std::string FullReport() const;
};

// Optimises options.objective of `map`'s gait over options.variables (the map is cloned and
// not changed). Throws std::invalid_argument for bad options (unknown or duplicated names,
// bounds outside a parameter's admissible range, ...); numerical outcomes are reported.
GaitOptimizationSummary OptimizeGait(const ReturnMap& map, const GaitOptimizationOptions& options);

// Checks variables against the map: known numeric parameters, each named once, finite
// lower < upper, and both bounds admissible for the model with its other parameters as they
// are (e.g. R < a + b). Throws std::invalid_argument naming `field`, the variable and the range.
void CheckVariables(const ReturnMap& map, const std::vector<OptimizationVariable>& variables,
                    std::string_view field = "variables");

// Throws std::invalid_argument naming `field` unless every name is a numeric parameter of the
// map (the message lists the known ones).
void CheckParameterNames(const ReturnMap& map, const std::vector<std::string>& names,
                         std::string_view field);

// The model's design variables (ReturnMap::design_variables()) as optimisation variables;
// empty when the model proposes none.
std::vector<OptimizationVariable> DesignVariablesOf(const ReturnMap& map);

// The variables of `names` in that order (none: the model's design variables), bounds from
// `bounds` (which may name only variables of `names`) or else from the model's design
// variables. Throws std::invalid_argument naming `names_field` when no names are given and
// the model proposes no design variables, and naming `bounds_field` for a name with no bounds.
std::vector<OptimizationVariable> ResolveVariables(const ReturnMap& map,
                                                   const std::vector<std::string>& names,
                                                   const std::vector<OptimizationVariable>& bounds,
                                                   std::string_view names_field = "variables",
                                                   std::string_view bounds_field = "bounds");

}  // namespace gaitcont
