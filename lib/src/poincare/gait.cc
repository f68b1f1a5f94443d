#include "gaitcont/poincare/gait.h"

namespace gaitcont {

const FloquetResult* GaitResult::floquet() const {
  if (floquet_exact) return &*floquet_exact;
  if (floquet_fd) return &*floquet_fd;
  return nullptr;
}

const GaitAttempt* GaitResult::found_by() const {
  if (!converged) return nullptr;
  for (const auto& a : attempts) {
    if (a.found) return &a;
  }
  return nullptr;
}

bool GaitResult::stable() const {
  const FloquetResult* f = floquet();
  return converged && f != nullptr && f->stable();
}

double GaitResult::max_multiplier_abs() const {
  const FloquetResult* f = floquet();
  return f != nullptr && f->ok ? f->max_abs : 0.0;
}

GaitFigures FiguresOf(const StepRecord& r) {
  GaitFigures f;
  f.period = r.duration;
  f.step_length = r.figures.step_length;
  f.speed = r.speed();
  f.specific_resistance = r.specific_resistance();
  f.alpha = r.figures.alpha;
  f.monitor_min = r.min_monitor;
  f.impact_energy_loss = r.impact_energy_loss();
  f.input_work = r.input_work;
  f.invariant_drift = r.invariant_drift;
  return f;
}

std::string_view ToString(GaitStrategy strategy) {
  switch (strategy) {
    case GaitStrategy::kGuess:
      return "guess";
    case GaitStrategy::kHomotopy:
      return "homotopy";
    case GaitStrategy::kWarmup:
      return "warmup";
    case GaitStrategy::kMultiStart:
      return "multistart";
    case GaitStrategy::kWarmStart:
      return "warm_start";
  }
  return "unknown";
}

GaitResult SolveGait(const ReturnMap& map, const GaitOptions& options) {
  return CompleteGait(map, FindFixedPoint(map, options.fixed_point), options);
}

GaitResult CompleteGait(const ReturnMap& map, FixedPointSummary fixed_point,
                        const GaitOptions& options) {
  GaitResult g;
  g.fixed_point = std::move(fixed_point);
  g.converged = g.fixed_point.IsSolutionUsable();
  if (!g.converged) return g;
  if (!options.record_extras && g.fixed_point.record.ok()) {
    g.record = g.fixed_point.record;  // the step from z* (FixedPointSummary::record)
  } else {
    StepExtras extras;
    extras.track_invariant = true;
    extras.refine_monitor_min = true;
    g.record = map.Evaluate(g.fixed_point.z, extras);
  }
  g.figures = FiguresOf(g.record);
  if (options.floquet_fd) {
    g.floquet_fd = ComputeFloquet(map, g.fixed_point.z, FloquetMethod::kFiniteDifference);
  }
  if (options.floquet_exact) {
    // The solver's last exact DP, when it is at z* (Newton with the exact Jacobian), is what
    // ComputeFloquet would evaluate again.
    const SectionMatrix& dp = g.fixed_point.exact_jacobian;
    g.floquet_exact = dp.rows() == map.dim()
                          ? FloquetFromJacobian(dp, FloquetMethod::kExact)
                          : ComputeFloquet(map, g.fixed_point.z, FloquetMethod::kExact);
  }
  return g;
}

}  // namespace gaitcont
