#include "gaitcont/poincare/fixed_point.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "ceres_fixed_point.h"

namespace gaitcont {

std::string_view ToString(FixedPointSolverType type) {
  return type == FixedPointSolverType::kNewton ? "newton" : "ceres";
}

FixedPointSolverType FixedPointSolverTypeFromString(std::string_view name) {
  if (name == "newton") return FixedPointSolverType::kNewton;
  if (name == "ceres") return FixedPointSolverType::kCeres;
  throw std::invalid_argument(
      fmt::format("solver '{}' is not allowed: one of newton, ceres", name));
}

std::string_view ToString(JacobianMethod method) {
  return method == JacobianMethod::kExact ? "exact" : "finite_difference";
}

std::string_view ToString(FixedPointTermination t) {
  switch (t) {
    case FixedPointTermination::kConverged:
      return "converged";
    case FixedPointTermination::kMaxIterations:
      return "max_iterations";
    case FixedPointTermination::kNoProgress:
      return "no_progress";
    case FixedPointTermination::kStepFailed:
      return "step_failed";
    case FixedPointTermination::kSingularJacobian:
      return "singular_jacobian";
    case FixedPointTermination::kWarmupFailed:
      return "warmup_failed";
  }
  return "unknown";
}

bool FixedPointOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (warmup_steps < 0 || warmup_steps > 100000)
    return fail(fmt::format("warmup_steps = {} is out of range: allowed 0..100000", warmup_steps));
  if (max_iterations < 1 || max_iterations > 10000)
    return fail(
        fmt::format("max_iterations = {} is out of range: allowed 1..10000", max_iterations));
  if (!(residual_tolerance > 0 && std::isfinite(residual_tolerance)))
    return fail(
        fmt::format("residual_tolerance = {} is out of range: allowed > 0", residual_tolerance));
  if (!(warmup_tolerance >= 0 && std::isfinite(warmup_tolerance)))
    return fail(
        fmt::format("warmup_tolerance = {} is out of range: allowed >= 0", warmup_tolerance));
  if (!(fd_relative_step >= 0 && fd_relative_step < 0.1))
    return fail(fmt::format("fd_relative_step = {} is out of range: allowed 0 <= h < 0.1",
                            fd_relative_step));
  if (initial_guess && !initial_guess->allFinite()) return fail("initial_guess must be finite");
  if (warmup_start && !warmup_start->allFinite()) return fail("warmup_start must be finite");
  if (initial_jacobian && !initial_jacobian->allFinite())
    return fail("initial_jacobian must be finite");
  return true;
}

double DefaultFiniteDifferenceStep(const ReturnMap& map) {
  // Central differences err by h^2 |P'''| / 6 (truncation) plus eps / h, eps the noise of P
  // under a perturbation of its argument. Nearby starts take the same sequence of adaptive
  // steps, so eps is far below the tolerance: on the Table I gait at rtol 1e-11 the measured
  // error of DP is 2e-5 at h = 3e-4, 2e-8 at h = 1e-5 and smallest (~4e-10) near h = 1e-6,
  // where round-off takes over (docs/validation.md). We take h = 0.05 cbrt(rtol) (1.1e-5 at
  // rtol 1e-11): a decade of margin against a jump of the step sequence (of order rtol,
  // which would cost rtol / h = 1e-6) while truncation stays near 2e-8.
  return 0.05 * std::cbrt(map.integrator().rtol);
}

bool FiniteDifferenceJacobian(const ReturnMap& map, const SectionVector& z, double relative_step,
                              SectionMatrix* DP, long* evaluations) {
  const int n = map.dim();
  DP->resize(n, n);
  for (int j = 0; j < n; ++j) {
    const double h = relative_step * std::max(1.0, std::abs(z[j]));
    SectionVector zp = z, zm = z;
    zp[j] += h;
    zm[j] -= h;
    const StepRecord rp = map.Evaluate(zp);
    const StepRecord rm = map.Evaluate(zm);
    *evaluations += 2;
    if (!rp.ok() || !rm.ok()) return false;
    DP->col(j) = (rp.z_next - rm.z_next) / (2 * h);
  }
  return true;
}

namespace {

using Clock = std::chrono::steady_clock;

double Residual(const StepRecord& r) { return (r.z_next - r.z_start).lpNorm<Eigen::Infinity>(); }

// Walks from the default start; returns false (with a message) when a step fails.
bool WarmUp(const ReturnMap& map, const FixedPointOptions& o, FixedPointSummary* s,
            SectionVector* z) {
  *z = o.warmup_start ? *o.warmup_start : map.DefaultStart();
  for (int k = 0; k < o.warmup_steps; ++k) {
    const StepRecord r = map.Evaluate(*z);
    ++s->map_evaluations;
    if (!r.ok()) {
      s->termination = FixedPointTermination::kWarmupFailed;
      s->message = fmt::format("walking from the {} failed at step {}: {}",
                               o.warmup_start ? "given start" : "default start", k + 1, r.message);
      s->record = r;
      return false;
    }
    ++s->warmup_steps;
    const double d = Residual(r);
    *z = r.z_next;
    if (d < o.warmup_tolerance) break;
  }
  return true;
}

void Newton(const ReturnMap& map, const FixedPointOptions& o, FixedPointSummary* s) {
  const int n = map.dim();
  const double h = o.fd_relative_step > 0 ? o.fd_relative_step : DefaultFiniteDifferenceStep(map);
  SectionVector z = s->initial;
  SectionMatrix DP(n, n);
  // From a nearby Jacobian the Broyden iterations below need P alone; Newton with the exact
  // Jacobian evaluates DP where they leave off.
  const bool broyden = o.initial_jacobian.has_value();
  const bool exact_at_start = o.jacobian == JacobianMethod::kExact && !broyden;
  StepRecord r = exact_at_start ? map.EvaluateWithJacobian(z, &DP) : map.Evaluate(z);
  bool dp_at_z = exact_at_start;  // DP holds the exact Jacobian at z
  ++s->map_evaluations;
  s->record = r;
  s->z = z;
  if (!r.ok()) {
    s->termination = FixedPointTermination::kStepFailed;
    s->message = "the return map cannot be evaluated at the initial point: " + r.message;
    return;
  }
  double res = Residual(r);
  s->residual = res;
  s->residual_history.push_back(res);
  auto record_iteration = [&] {
    ++s->iterations;
    s->residual_history.push_back(res);
    s->z = z;
    s->record = r;
    s->residual = res;
  };
  // Broyden from a nearby Jacobian: J = DP0 - I, updated by the secant condition
  // J dz = F(z + dz) - F(z) ("good" Broyden), one map per iteration while each halves the
  // residual; the first that does not leaves z where it was for Newton below.
  if (broyden) {
    SectionMatrix J = *o.initial_jacobian - SectionMatrix::Identity(n, n);
    while (res > o.residual_tolerance && s->iterations < o.max_iterations) {
      const Eigen::FullPivLU<SectionMatrix> lu(J);
      if (!lu.isInvertible() || lu.rcond() < 1e-14) break;
      const SectionVector F = r.z_next - z;
      const SectionVector dz = lu.solve(-F);
      const SectionVector zt = z + dz;
      const StepRecord rt = map.Evaluate(zt);
      ++s->map_evaluations;
      if (!rt.ok()) break;
      const double rest = Residual(rt);
      if (!(rest <= 0.5 * res) && rest > o.residual_tolerance) break;
      const SectionVector Ft = rt.z_next - zt;
      J += ((Ft - F) - J * dz) * dz.transpose() / dz.squaredNorm();
      z = zt;
      r = rt;
      res = rest;
      ++s->broyden_iterations;
      dp_at_z = false;
      record_iteration();
    }
  }
  if (broyden && o.jacobian == JacobianMethod::kExact && res > o.residual_tolerance &&
      s->iterations < o.max_iterations) {
    // Newton goes on from where Broyden stopped, with the exact DP there.
    r = map.EvaluateWithJacobian(z, &DP);
    ++s->map_evaluations;
    if (!r.ok()) {
      s->termination = FixedPointTermination::kStepFailed;
      s->message =
          "the step with variational equations failed at the Broyden iterate: " + r.message;
      return;
    }
    res = Residual(r);
    s->record = r;
    s->residual = res;
    // The map with the variational equations steps on all its components: its P(z) differs
    // from the plain map's in the last digits, and its residual is the one Newton goes on from.
    s->residual_history.push_back(res);
    dp_at_z = true;
  }
  while (s->iterations < o.max_iterations) {
    if (res <= o.residual_tolerance) break;
    if (o.jacobian == JacobianMethod::kFiniteDifference &&
        !FiniteDifferenceJacobian(map, z, h, &DP, &s->map_evaluations)) {
      s->termination = FixedPointTermination::kStepFailed;
      s->message = fmt::format(
          "a finite-difference step (relative h = {:.2g}) failed near z; the walker is at the "
          "edge of its viable region",
          h);
      return;
    }
    const SectionMatrix A = DP - SectionMatrix::Identity(n, n);
    const Eigen::FullPivLU<SectionMatrix> lu(A);
    if (!lu.isInvertible() || lu.rcond() < 1e-14) {
      s->termination = FixedPointTermination::kSingularJacobian;
      s->message =
          fmt::format("DP - I is singular (rcond {:.2e} < 1e-14): a multiplier is 1", lu.rcond());
      return;
    }
    const SectionVector F = r.z_next - z;
    const SectionVector dz = lu.solve(-F);
    // Backtracking: accept the first lambda in 1, 1/2, ... that decreases the residual.
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-3; lambda *= 0.5) {
      const SectionVector zt = z + lambda * dz;
      SectionMatrix DPt(n, n);
      const StepRecord rt = o.jacobian == JacobianMethod::kExact
                                ? map.EvaluateWithJacobian(zt, &DPt)
                                : map.Evaluate(zt);
      ++s->map_evaluations;
      if (!rt.ok()) continue;
      const double rest = Residual(rt);
      if (rest < (1.0 - 1e-4 * lambda) * res || rest <= o.residual_tolerance) {
        z = zt;
        r = rt;
        res = rest;
        if (o.jacobian == JacobianMethod::kExact) DP = DPt;
        dp_at_z = o.jacobian == JacobianMethod::kExact;
        accepted = true;
        break;
      }
    }
    record_iteration();
    if (!accepted) {
      s->termination = FixedPointTermination::kNoProgress;
      s->message = fmt::format(
          "the line search found no decrease of ||P(z) - z|| = {:.3e} (tolerance {:.1e})", res,
          o.residual_tolerance);
      return;
    }
  }
  if (dp_at_z) s->exact_jacobian = DP;  // z is s->z
  if (res <= o.residual_tolerance) {
    s->termination = FixedPointTermination::kConverged;
    s->message = fmt::format("||P(z) - z||_inf = {:.3e} <= {:.1e}", res, o.residual_tolerance);
  } else {
    s->termination = FixedPointTermination::kMaxIterations;
    s->message = fmt::format("{} iterations reached with ||P(z) - z||_inf = {:.3e} > {:.1e}",
                             o.max_iterations, res, o.residual_tolerance);
  }
}

}  // namespace

FixedPointSummary FindFixedPoint(const ReturnMap& map, const FixedPointOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("fixed-point options: " + why);
  if (options.initial_guess && options.initial_guess->size() != map.dim()) {
    throw std::invalid_argument(fmt::format("initial guess has {} entries; model {} needs {}",
                                            options.initial_guess->size(), map.model_name(),
                                            map.dim()));
  }
  if (options.initial_jacobian && (options.initial_jacobian->rows() != map.dim() ||
                                   options.initial_jacobian->cols() != map.dim())) {
    throw std::invalid_argument(fmt::format(
        "initial Jacobian is {} x {}; model {} needs {} x {}", options.initial_jacobian->rows(),
        options.initial_jacobian->cols(), map.model_name(), map.dim(), map.dim()));
  }
  if (options.warmup_start && options.warmup_start->size() != map.dim()) {
    throw std::invalid_argument(fmt::format("warm-up start has {} entries; model {} needs {}",
                                            options.warmup_start->size(), map.model_name(),
                                            map.dim()));
  }
  const auto t0 = Clock::now();
  FixedPointSummary s;
  s.solver = options.solver;
  s.jacobian =
      options.solver == FixedPointSolverType::kCeres ? JacobianMethod::kExact : options.jacobian;
  SectionVector z;
  if (options.initial_guess) {
    z = *options.initial_guess;
  } else if (!WarmUp(map, options, &s, &z)) {
    s.z = z;
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return s;
  }
  s.initial = z;
  if (options.solver == FixedPointSolverType::kNewton) {
    Newton(map, options, &s);
  } else {
    internal::SolveWithCeres(map, options, &s);
  }
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return s;
}

std::string FixedPointSummary::BriefReport() const {
  // A residual that was never evaluated (the first map failed) is not printed as a number.
  const std::string r = std::isfinite(residual) ? fmt::format("||P(z) - z|| = {:.2e}", residual)
                                                : std::string("no residual evaluated");
  return fmt::format("{} ({}): {} after {} iterations, {}, {} map evaluations, {:.3g} ms",
                     ToString(solver), ToString(jacobian), ToString(termination), iterations, r,
                     map_evaluations, seconds * 1e3);
}

std::string FixedPointSummary::FullReport() const {
  std::string out = fmt::format(
      "Fixed-point solver summary\n"
      "  solver            {} (Jacobian: {})\n"
      "  termination       {}: {}\n"
      "  iterations        {}{}\n"
      "  warm-up steps     {}\n"
      "  map evaluations   {}\n"
      "  time              {:.3f} ms\n"
      "  residual history ",
      ToString(solver), ToString(jacobian), ToString(termination), message, iterations,
      broyden_iterations > 0
          ? fmt::format(" ({} Broyden, from a nearby Jacobian)", broyden_iterations)
          : std::string(),
      warmup_steps, map_evaluations, seconds * 1e3);
  for (double r : residual_history) out += fmt::format(" {:.2e}", r);
  out += "\n";
  return out;
}

}  // namespace gaitcont
