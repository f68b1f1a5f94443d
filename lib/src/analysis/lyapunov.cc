#include "gaitcont/analysis/lyapunov.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <Eigen/QR>

namespace gaitcont {

bool LyapunovOptions::IsValid(std::string* why) const {
  if (transient < 0 || transient > 1000000) {
    if (why) *why = fmt::format("transient = {} is out of range: allowed 0 .. 1000000", transient);
    return false;
  }
  if (steps < 1 || steps > 10000000) {
    if (why) *why = fmt::format("steps = {} is out of range: allowed 1 .. 10000000", steps);
    return false;
  }
  return true;
}

LyapunovResult LyapunovExponents(const ReturnMap& map, const SectionVector& z0,
                                 const LyapunovOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("lyapunov: " + why);
  if (z0.size() != map.dim() || !z0.allFinite()) {
    throw std::invalid_argument(fmt::format("start: {} finite numbers are needed", map.dim()));
  }
  const int n = map.dim();
  LyapunovResult res;
  SectionMatrix Q = SectionMatrix::Identity(n, n), DP(n, n), M(n, n);
  std::vector<double> sums(static_cast<std::size_t>(n), 0.0);
  SectionVector z = z0;
  const int total = options.transient + options.steps;
  for (int k = 0; k < total; ++k) {
    const StepRecord r = map.EvaluateWithJacobian(z, &DP);
    ++res.map_evaluations;
    if (!r.ok()) {
      res.message = fmt::format("step {} failed ({}): {}", k + 1, ToString(r.outcome), r.message);
      return res;
    }
    M = DP * Q;
    // Householder QR of a fixed-capacity matrix; the signs of R's diagonal do not matter.
    const Eigen::HouseholderQR<SectionMatrix> qr(M);
    Q = qr.householderQ() * SectionMatrix::Identity(n, n);
    const SectionMatrix R = qr.matrixQR().triangularView<Eigen::Upper>();
    if (k >= options.transient) {
      for (int i = 0; i < n; ++i) {
        const double rii = std::abs(R(i, i));
        if (!(rii > 0.0) || !std::isfinite(rii)) {
          res.message = fmt::format(
              "step {}: the Jacobian maps a direction to zero or to a non-finite vector "
              "(|R({},{})| = {})",
              k + 1, i, i, rii);
          return res;
        }
        sums[static_cast<std::size_t>(i)] += std::log(rii);
      }
    }
    z = r.z_next;
    if (options.progress && (k + 1) % 1000 == 0) options.progress(k + 1, total);
  }
  res.steps = options.steps;
  for (double s : sums) res.exponents.push_back(s / options.steps);
  // The QR method orders them already in the limit; sorted for finite walks.
  std::sort(res.exponents.begin(), res.exponents.end(), std::greater<>());
  res.z_end = z;
  res.ok = true;
  return res;
}

}  // namespace gaitcont
