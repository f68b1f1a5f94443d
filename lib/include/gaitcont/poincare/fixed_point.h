// Fixed points z* = P(z*) of a return map: Newton with a damped line search, or Ceres.
// Options and Summary follow Ceres' Solver::Options / Solver::Summary.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

enum class FixedPointSolverType {
  kNewton,  // Newton on P(z) - z with a backtracking line search
  kCeres,   // ceres::Problem over the residuals P(z) - z (Levenberg-Marquardt, dense QR)
};
std::string_view ToString(FixedPointSolverType type);
FixedPointSolverType FixedPointSolverTypeFromString(std::string_view name);  // throws

enum class JacobianMethod {
  kFiniteDifference,  // central differences of P
  kExact,             // variational equations + saltation (ReturnMap::EvaluateWithJacobian)
};
std::string_view ToString(JacobianMethod method);

struct FixedPointOptions {
  FixedPointSolverType solver = FixedPointSolverType::kNewton;
  // Where to start. Empty: walk `warmup_steps` steps from the model's default start and start
  // from the last section state (finds stable gaits); with a guess unstable gaits are found too.
  std::optional<SectionVector> initial_guess;
  int warmup_steps = 40;
  // Where the warm-up walk starts; empty: the model's DefaultStart().
  std::optional<SectionVector> warmup_start;
  // Walking stops early once successive section states differ by less than this (inf-norm).
  double warmup_tolerance = 1e-7;
  int max_iterations = 25;
  // Converged when ||P(z) - z||_inf <= residual_tolerance. The integration's local tolerance
  // (1e-11 by default) limits how far below this the residual can be pushed.
  double residual_tolerance = 1e-12;
  // For kNewton: the Jacobian of P(z) - z.
  JacobianMethod jacobian = JacobianMethod::kFiniteDifference;
  // Central-difference step, relative to max(1, |z_i|); 0 chooses 0.05 cbrt(rtol) of the
  // integrator (DefaultFiniteDifferenceStep explains why).
  double fd_relative_step = 0.0;
  // For kNewton: DP at a nearby point (a neighbouring gait's exact Jacobian, e.g. in an
  // optimisation or a scan). The solve then begins with Broyden iterations on J = DP - I from
  // it, one map evaluation each (instead of a finite-difference Jacobian's 2n + 1, or a map
  // with the variational equations, about 2.5 maps' cost), and hands over to Newton at the
  // first iteration that does not halve the residual. The fixed point is the same:
  // convergence is judged by the residual alone.
  std::optional<SectionMatrix> initial_jacobian;

  bool IsValid(std::string* why) const;
};

enum class FixedPointTermination {
  kConverged,         // ||P(z) - z||_inf <= residual_tolerance
  kMaxIterations,     // max_iterations reached with the residual above tolerance
  kNoProgress,        // the line search (or Ceres) could not reduce the residual further
  kStepFailed,        // P could not be evaluated at the start (the walker failed there)
  kSingularJacobian,  // DP - I was numerically singular
  kWarmupFailed,      // walking from the default start failed before the solve began
};
std::string_view ToString(FixedPointTermination termination);

struct [[nodiscard]] FixedPointSummary {
  FixedPointTermination termination = FixedPointTermination::kMaxIterations;
  std::string message;  // quotes the measured value and the threshold
  FixedPointSolverType solver = FixedPointSolverType::kNewton;
  JacobianMethod jacobian = JacobianMethod::kFiniteDifference;
  SectionVector initial;  // where the solve started (after warm-up)
  SectionVector z;        // the best point found
  double residual = 0.0;  // ||P(z) - z||_inf at z
  int iterations = 0;
  int broyden_iterations = 0;  // of `iterations`, those on the updated initial_jacobian
  int warmup_steps = 0;        // steps walked before the solve
  long map_evaluations = 0;    // evaluations of P (with or without Jacobian), warm-up included
  std::vector<double> residual_history;  // ||P - z||_inf at each iterate, start included
  double seconds = 0.0;
  StepRecord record;  // the step from z (valid when a map evaluation succeeded there)
  // DP(z) from the variational equations, when the solver evaluated it at its last iterate z
  // (Newton with the exact Jacobian); 0 x 0 otherwise. The gait's exact multipliers at z* are
  // then its eigenvalues, with no second evaluation.
  SectionMatrix exact_jacobian;

  bool IsSolutionUsable() const { return termination == FixedPointTermination::kConverged; }
  std::string BriefReport() const;
  std::string FullReport() const;
};

// Finds a fixed point of `map`. Bad options throw std::invalid_argument; numerical failures
// are reported in the summary.
FixedPointSummary FindFixedPoint(const ReturnMap& map, const FixedPointOptions& options);

// Central-difference Jacobian DP(z); false when a perturbed step fails. Counts evaluations.
bool FiniteDifferenceJacobian(const ReturnMap& map, const SectionVector& z, double relative_step,
                              SectionMatrix* DP, long* evaluations);

// The default relative step for central differences at the map's integration tolerance.
double DefaultFiniteDifferenceStep(const ReturnMap& map);

}  // namespace gaitcont
