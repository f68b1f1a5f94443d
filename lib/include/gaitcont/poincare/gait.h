// A periodic gait: its fixed point, figures and Floquet multipliers, in one call.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"

namespace gaitcont {

struct GaitOptions {
  FixedPointOptions fixed_point;
  bool floquet_fd = false;    // multipliers by finite differences
  bool floquet_exact = true;  // multipliers from the variational equations
  // The gait's step walked once more from z* with the model's invariant tracked and the
  // monitor's minimum located on the dense output (GaitFigures::invariant_drift and
  // monitor_min). Off, the solver's own last step from z* is the record, one map fewer (a
  // scan, which reports neither): the same figures otherwise, invariant_drift 0 and
  // monitor_min the smallest value at the integrator's steps.
  bool record_extras = true;
};

// The figures of a periodic gait (units of the model; seed walker in SI).
struct GaitFigures {
  double period = 0.0;               // T
  double step_length = 0.0;          // Delta X_g (Eq. 24)
  double speed = 0.0;                // v = Delta X_g / T (Eq. 24)
  double specific_resistance = 0.0;  // p / (M g v) (Eq. 23)
  double alpha = 0.0;                // half inter-leg angle at heel strike
  double monitor_min = 0.0;  // min over the stance of the model's monitor (ReturnMap::monitor())
  double impact_energy_loss = 0.0;  // E- - E+
  double input_work = 0.0;          // work of the hip torque per step
  double invariant_drift = 0.0;     // relative drift of the stance invariant (Eq. 41)
};

// How a gait was looked for: one strategy of the gait finder (continuation/gait_finder.h).
enum class GaitStrategy {
  kGuess,       // Newton (or Ceres) from the user's guess
  kHomotopy,    // the fixed point followed from a reference gait to the requested parameters
  kWarmup,      // walking from the model's default start, then the solver
  kMultiStart,  // walking from scaled default starts, then the solver
  kWarmStart,   // from a neighbour's gait (scans, optimisation): the solver from its z
};
std::string_view ToString(GaitStrategy strategy);

struct GaitAttempt {
  GaitStrategy strategy = GaitStrategy::kGuess;
  bool found = false;
  std::string detail;   // e.g. "from Table I", "start 2 of 6"
  std::string message;  // why it failed, or what it found
  // For a homotopy that did not arrive: what ended its branch before the target, "fold" or
  // the failing step's outcome at a located physical end ("singularity", "fall", ...);
  // empty otherwise.
  std::string end;
  long map_evaluations = 0;
  double seconds = 0.0;
};

struct [[nodiscard]] GaitResult {
  FixedPointSummary fixed_point;
  bool converged = false;
  // Steps of the walker per iteration of the map whose fixed point this is (2: period-2 gait).
  int period = 1;
  // The strategies tried, in order (empty for a plain SolveGait); the last found the gait
  // when converged.
  std::vector<GaitAttempt> attempts;
  // Further distinct gaits at the same parameters (the gait finder with all_gaits).
  std::vector<GaitResult> other_gaits;
  GaitFigures figures;  // valid when converged
  StepRecord record;    // the step from z*, with the invariant tracked
  std::optional<FloquetResult> floquet_fd;
  std::optional<FloquetResult> floquet_exact;

  // The attempt that found the gait (the first that found one), or null.
  const GaitAttempt* found_by() const;

  // The multipliers reported: the exact ones when computed, else the finite-difference ones.
  const FloquetResult* floquet() const;
  bool stable() const;
  double max_multiplier_abs() const;
};

GaitFigures FiguresOf(const StepRecord& record);

// The fixed point by FindFixedPoint (from options.fixed_point's guess, else by walking from the
// default start), then CompleteGait.
GaitResult SolveGait(const ReturnMap& map, const GaitOptions& options);

// A gait from a solved fixed point: its figures and multipliers (none unless converged).
GaitResult CompleteGait(const ReturnMap& map, FixedPointSummary fixed_point,
                        const GaitOptions& options);

}  // namespace gaitcont
