#include "gaitcont/poincare/floquet.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "gaitcont/poincare/fixed_point.h"

namespace gaitcont {

std::string_view ToString(FloquetMethod method) {
  return method == FloquetMethod::kExact ? "exact" : "fd";
}

FloquetMethod FloquetMethodFromString(std::string_view s) {
  if (s == "exact") return FloquetMethod::kExact;
  if (s == "fd") return FloquetMethod::kFiniteDifference;
  throw std::invalid_argument(
      fmt::format("floquet method '{}' is not allowed: one of fd, exact", s));
}

std::vector<Multiplier> SortedEigenvalues(const SectionMatrix& A) {
  const Eigen::MatrixXd M = A;
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, /*computeEigenvectors=*/false);
  std::vector<Multiplier> out;
  for (int i = 0; i < M.rows(); ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    // Round-off imaginary parts of real eigenvalues are reported as exactly real.
    const double im = std::abs(l.imag()) <= 1e-14 * std::max(1.0, std::abs(l)) ? 0.0 : l.imag();
    out.push_back({l.real(), im, std::abs(l)});
  }
  std::sort(out.begin(), out.end(), [](const Multiplier& a, const Multiplier& b) {
    if (a.abs != b.abs) return a.abs > b.abs;
    if (a.re != b.re) return a.re > b.re;
    return a.im > b.im;
  });
  return out;
}

FloquetResult ComputeFloquet(const ReturnMap& map, const SectionVector& z, FloquetMethod method,
                             double fd_relative_step) {
  const auto t0 = std::chrono::steady_clock::now();
  FloquetResult res;
  res.method = method;
  const int n = map.dim();
  SectionMatrix DP(n, n);
  if (method == FloquetMethod::kExact) {
    const StepRecord r = map.EvaluateWithJacobian(z, &DP);
    res.map_evaluations = 1;
    if (!r.ok()) {
      res.message = "the step with variational equations failed: " + r.message;
      return res;
    }
  } else {
    const double h = fd_relative_step > 0 ? fd_relative_step : DefaultFiniteDifferenceStep(map);
    if (!FiniteDifferenceJacobian(map, z, h, &DP, &res.map_evaluations)) {
      res.message = "a finite-difference step failed: the gait is at the edge of viability";
      return res;
    }
  }
  const long evaluations = res.map_evaluations;
  res = FloquetFromJacobian(DP, method);
  res.map_evaluations = evaluations;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

FloquetResult FloquetFromJacobian(const SectionMatrix& DP, FloquetMethod method) {
  FloquetResult res;
  res.method = method;
  res.jacobian = DP;
  res.multipliers = SortedEigenvalues(DP);
  res.max_abs = res.multipliers.empty() ? 0.0 : res.multipliers.front().abs;
  res.ok = DP.allFinite();
  if (!res.ok) res.message = "the Jacobian of the return map is not finite";
  return res;
}

}  // namespace gaitcont
