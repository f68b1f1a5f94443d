#include "gaitcont/analysis/lyapunov.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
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
  std::vector<int> zero_at(static_cast<std::size_t>(n), 0);  // first step mapped to zero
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
      // Zero to working precision: Householder QR's R is exact for M + dM with ||dM e_j||_2
      // <= c n eps ||M e_j||_2 (Higham, Accuracy and Stability of Numerical Algorithms, 2nd
      // ed., Thm. 19.4), and M = DP Q carries the round-off of its own product, ~ n eps ||M||.
      // A diagonal at or below 64 eps times the largest column of M (64 >= c n with room for
      // the section dimensions of the models) cannot be told from 0: column i's image lies in
      // the span of the columns before it, and log |R(i, i)| would be log of round-off.
      const double zero_level =
          64 * std::numeric_limits<double>::epsilon() * M.colwise().norm().maxCoeff();
      for (int i = 0; i < n; ++i) {
        const double rii = std::abs(R(i, i));
        if (!std::isfinite(rii)) {
          res.message = fmt::format(
              "step {}: the Jacobian maps a direction to a non-finite vector (|R({},{})| = {})",
              k + 1, i, i, rii);
          return res;
        }
        auto& first_zero = zero_at[static_cast<std::size_t>(i)];
        if (rii <= zero_level) {
          if (first_zero == 0) first_zero = k + 1;  // exponent i is -infinity from here on
        } else {
          sums[static_cast<std::size_t>(i)] += std::log(rii);
        }
      }
    }
    z = r.z_next;
    if (options.progress && (k + 1) % 1000 == 0) options.progress(k + 1, total);
  }
  res.steps = options.steps;
  int first = 0;
  for (int i = 0; i < n; ++i) {
    const int at = zero_at[static_cast<std::size_t>(i)];
    if (at > 0) {
      res.exponents.push_back(-std::numeric_limits<double>::infinity());
      ++res.zero_directions;
      first = first == 0 ? at : std::min(first, at);
    } else {
      res.exponents.push_back(sums[static_cast<std::size_t>(i)] / options.steps);
    }
  }
  if (res.zero_directions > 0) {
    res.note = fmt::format(
        "{} of {} directions mapped to zero (|R(i,i)| <= 64 eps max_j ||(DP Q)_j||, first at "
        "step {}): {} -infinity",
        res.zero_directions, n, first,
        res.zero_directions == 1 ? "its exponent is" : "their exponents are");
  }
  // The QR method orders them already in the limit; sorted for finite walks.
  std::sort(res.exponents.begin(), res.exponents.end(), std::greater<>());
  res.z_end = z;
  res.ok = true;
  return res;
}

}  // namespace gaitcont
