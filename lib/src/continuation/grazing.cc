#include "gaitcont/continuation/grazing.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace gaitcont {

namespace {

// The weights at x = 0 of the Lagrange polynomial through the first n nodes x[i].
void WeightsAtZero(const double* x, int n, double* w) {
  for (int i = 0; i < n; ++i) {
    w[i] = 1.0;
    for (int j = 0; j < n; ++j) {
      if (j != i) w[i] *= x[j] / (x[j] - x[i]);
    }
  }
}

double Dot(const double* w, const double* y, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += w[i] * y[i];
  return sum;
}

}  // namespace

std::optional<GrazingEstimate> EstimateGrazing(const std::vector<double>& p,
                                               const std::vector<double>& rate) {
  constexpr int kNodes = GrazingEstimate::kNodes;
  const std::size_t n = p.size();
  if (n < kNodes || rate.size() != n) return std::nullopt;
  const std::size_t last = n - 1;
  const double r_last = std::abs(rate[last]);
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(rate[i]) || !std::isfinite(p[i])) return std::nullopt;
    r_max = std::max(r_max, std::abs(rate[i]));
  }
  if (!(r_last > 0.0) || !(r_last < kGrazingFraction * r_max)) return std::nullopt;

  // The nodes, backwards from the last gait: the first gait whose rate reaches k r_last,
  // k = 2, 3, 4, over a stretch along which |rate| grows and p moves one way.
  std::size_t node[kNodes] = {last, 0, 0, 0};
  int found = 1;
  double direction = 0.0;  // sign of dp along the branch
  for (std::size_t i = last; i-- > 0 && found < kNodes;) {
    if (rate[i] * rate[last] <= 0.0 || std::abs(rate[i]) < std::abs(rate[i + 1])) break;
    const double dp = p[i + 1] - p[i];
    if (dp != 0.0) {
      const double s = dp > 0.0 ? 1.0 : -1.0;
      if (direction != 0.0 && s != direction) break;
      direction = s;
    }
    if (std::abs(rate[i]) >= (found + 1) * r_last) node[found++] = i;
  }
  if (found < kNodes || direction == 0.0) return std::nullopt;

  double r[kNodes], q[kNodes];
  for (int k = 0; k < kNodes; ++k) {
    r[k] = std::abs(rate[node[k]]);
    q[k] = p[node[k]];
  }
  GrazingEstimate g;
  double w3[kNodes - 1];
  WeightsAtZero(r, kNodes, g.weight);
  WeightsAtZero(r, kNodes - 1, w3);
  const double cubic = Dot(g.weight, q, kNodes);
  const double quadratic = Dot(w3, q, kNodes - 1);
  const double beyond = (cubic - p[last]) * direction;
  const double error = std::abs(cubic - quadratic);
  if (!(beyond > 0.0) || !(error <= kGrazingAgreement * beyond)) return std::nullopt;

  g.parameter = cubic;
  g.error = error;
  g.last_fraction = r_last / r_max;
  for (int k = 0; k < kNodes; ++k) g.node[k] = static_cast<int>(node[k]);
  return g;
}

}  // namespace gaitcont
