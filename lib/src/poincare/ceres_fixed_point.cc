#include "ceres_fixed_point.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

namespace gaitcont::internal {

namespace {

double Residual(const StepRecord& r) { return (r.z_next - r.z_start).lpNorm<Eigen::Infinity>(); }

// Residuals r(z) = P(z) - z with Jacobian DP(z) - I. A failed step answers "cannot evaluate
// here" (false), so Ceres shrinks its trust region instead of seeing a NaN.
class ReturnMapResidual final : public ceres::CostFunction {
 public:
  ReturnMapResidual(const ReturnMap& map, long* evaluations)
      : map_(map), evaluations_(evaluations) {
    set_num_residuals(map.dim());
    mutable_parameter_block_sizes()->push_back(map.dim());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int n = map_.dim();
    const SectionVector z = Eigen::Map<const Eigen::VectorXd>(parameters[0], n);
    ++*evaluations_;
    // Ceres asks for the residuals alone at every trial point (the cost decides the step) and
    // for the Jacobian only where it linearises: the variational equations (about three times
    // the cost of P) are integrated only then.
    if (jacobians == nullptr || jacobians[0] == nullptr) {
      const StepRecord r = map_.Evaluate(z);
      if (!r.ok()) return false;
      Eigen::Map<Eigen::VectorXd>(residuals, n) = r.z_next - z;
      return true;
    }
    SectionMatrix DP(n, n);
    const StepRecord r = map_.EvaluateWithJacobian(z, &DP);
    if (!r.ok()) return false;
    Eigen::Map<Eigen::VectorXd>(residuals, n) = r.z_next - z;
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
        jacobians[0], n, n);
    J = DP - SectionMatrix::Identity(n, n);
    return true;
  }

 private:
  const ReturnMap& map_;
  long* evaluations_;
};

}  // namespace

void SolveWithCeres(const ReturnMap& map, const FixedPointOptions& options, FixedPointSummary* s) {
  const int n = map.dim();
  Eigen::VectorXd z = s->initial;
  const StepRecord r0 = map.Evaluate(s->initial);
  ++s->map_evaluations;
  s->z = s->initial;
  s->record = r0;
  if (!r0.ok()) {
    s->termination = FixedPointTermination::kStepFailed;
    s->message = "the return map cannot be evaluated at the initial point: " + r0.message;
    return;
  }
  s->residual_history.push_back(Residual(r0));

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(new ReturnMapResidual(map, &s->map_evaluations), nullptr, z.data());

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = 1;
  // Stop on the residual itself: cost = 1/2 ||r||^2 <= 1/2 (tol^2) / n at the inf-norm bound.
  so.function_tolerance = 1e-16;
  so.parameter_tolerance = 1e-16;
  so.gradient_tolerance = 0.5 * options.residual_tolerance * options.residual_tolerance;
  struct Stop : ceres::IterationCallback {
    std::vector<double>* history;
    double tol;
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
      if (it.iteration > 0 && it.step_is_successful) {
        // ||r||_inf <= ||r||_2 = sqrt(2 cost): a sufficient test for the inf-norm tolerance.
        history->push_back(std::sqrt(2.0 * it.cost));
      }
      return std::sqrt(2.0 * it.cost) <= tol ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                             : ceres::SOLVER_CONTINUE;
    }
  } stop;
  stop.history = &s->residual_history;
  stop.tol = options.residual_tolerance;
  so.callbacks.push_back(&stop);

  ceres::Solver::Summary cs;
  ceres::Solve(so, &problem, &cs);
  s->iterations = static_cast<int>(cs.iterations.size()) - 1;

  const SectionVector zs = z;
  const StepRecord r = map.Evaluate(zs);
  ++s->map_evaluations;
  s->z = zs;
  s->record = r;
  if (!r.ok()) {
    s->termination = FixedPointTermination::kStepFailed;
    s->message = "the return map cannot be evaluated at Ceres' final point: " + r.message;
    return;
  }
  s->residual = Residual(r);
  if (s->residual <= options.residual_tolerance) {
    s->termination = FixedPointTermination::kConverged;
    s->message = fmt::format("||P(z) - z||_inf = {:.3e} <= {:.1e} (Ceres: {})", s->residual,
                             options.residual_tolerance, cs.message);
  } else if (cs.termination_type == ceres::NO_CONVERGENCE) {
    s->termination = FixedPointTermination::kMaxIterations;
    s->message = fmt::format("Ceres stopped after {} iterations with ||P(z) - z||_inf = {:.3e}",
                             s->iterations, s->residual);
  } else {
    s->termination = FixedPointTermination::kNoProgress;
    s->message = fmt::format("Ceres: {}; ||P(z) - z||_inf = {:.3e} > {:.1e}", cs.message,
                             s->residual, options.residual_tolerance);
  }
  (void)n;
}

}  // namespace gaitcont::internal
