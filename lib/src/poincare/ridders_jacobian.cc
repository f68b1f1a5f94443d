#include "gaitcont/poincare/ridders_jacobian.h"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>

namespace gaitcont {

namespace {

constexpr double kShrink = 1.4;                 // step ratio between levels (NR's CON)
constexpr double kShrink2 = kShrink * kShrink;  // the tableau's factor (h^2 terms)
constexpr double kSafe = 2.0;                   // stop when the error grows by this much

// One column: d P / d z_j by Ridders' tableau. False when a perturbed step failed.
bool Column(const ReturnMap& map, const SectionVector& z, int j, double h, SectionVector* col,
            double* error, long* evals) {
  std::array<std::array<SectionVector, kRiddersLevels>, kRiddersLevels> a;
  *error = std::numeric_limits<double>::infinity();
  auto central = [&](double step, SectionVector* d) {
    SectionVector zp = z, zm = z;
    zp[j] += step;
    zm[j] -= step;
    const StepRecord rp = map.Evaluate(zp);
    const StepRecord rm = map.Evaluate(zm);
    *evals += 2;
    if (!rp.ok() || !rm.ok()) return false;
    *d = (rp.z_next - rm.z_next) / (2 * step);
    return true;
  };
  if (!central(h, &a[0][0])) return false;
  *col = a[0][0];
  for (int i = 1; i < kRiddersLevels; ++i) {
    h /= kShrink;
    if (!central(h, &a[0][i])) return false;
    double fac = kShrink2;
    for (int k = 1; k <= i; ++k) {
      // Neville: extrapolate the column of estimates to h = 0.
      a[k][i] = (a[k - 1][i] * fac - a[k - 1][i - 1]) / (fac - 1.0);
      fac *= kShrink2;
      const double e = std::max((a[k][i] - a[k - 1][i]).lpNorm<Eigen::Infinity>(),
                                (a[k][i] - a[k - 1][i - 1]).lpNorm<Eigen::Infinity>());
      if (e <= *error) {
        *error = e;
        *col = a[k][i];
      }
    }
    // Higher order has made things worse: the noise has taken over.
    if ((a[i][i] - a[i - 1][i - 1]).lpNorm<Eigen::Infinity>() >= kSafe * *error) break;
  }
  return true;
}

}  // namespace

RiddersJacobian RiddersDifferenceJacobian(const ReturnMap& map, const SectionVector& z,
                                          double initial_relative_step) {
  RiddersJacobian r;
  const int n = map.dim();
  const double h0 = initial_relative_step > 0 ? initial_relative_step : 1e-1;
  r.jacobian.resize(n, n);
  r.error.resize(n);
  for (int j = 0; j < n; ++j) {
    double h = h0 * std::max(1.0, std::abs(z[j]));
    SectionVector col;
    bool done = false;
    for (int attempt = 0; attempt < 7 && !done; ++attempt, h /= 4.0) {
      done = Column(map, z, j, h, &col, &r.error[j], &r.map_evaluations);
    }
    if (!done) {
      r.message = fmt::format(
          "a perturbed step of section coordinate {} failed down to a step of {:.3g}: the gait is "
          "at the "
          "edge of viability",
          j, 4.0 * h);
      return r;
    }
    r.jacobian.col(j) = col;
  }
  r.ok = true;
  return r;
}

FloquetResult ComputeFloquetRidders(const ReturnMap& map, const SectionVector& z,
                                    double initial_relative_step) {
  const auto t0 = std::chrono::steady_clock::now();
  FloquetResult res;
  res.method = FloquetMethod::kFiniteDifference;
  RiddersJacobian rj = RiddersDifferenceJacobian(map, z, initial_relative_step);
  res.map_evaluations = rj.map_evaluations;
  if (rj.ok) {
    res.jacobian = rj.jacobian;
    res.multipliers = SortedEigenvalues(rj.jacobian);
    res.max_abs = res.multipliers.empty() ? 0.0 : res.multipliers.front().abs;
    res.ok = rj.jacobian.allFinite();
    if (!res.ok) res.message = "the Jacobian of the return map is not finite";
  } else {
    res.message = rj.message;
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace gaitcont
