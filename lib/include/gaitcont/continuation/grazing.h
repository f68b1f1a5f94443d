// Where a branch of gaits ends by grazing: its heel strike turns tangential.
//
// Along such a branch the strike rate r = d/dt g(x(t)) at the heel strike (StepRecord::
// strike_rate) falls to 0 at a parameter p_g, and just beyond p_g the swing foot misses the
// ground (the walker then falls, or runs to the time limit). Near p_g the return map's
// derivative grows like 1/r (the strike time's dependence on z: a multiplier of 57 at
// r = 0.0075 on the seed walker), so no corrector converges close to p_g and the step's
// failure is met where the continuation's predictor or its finite differences first cross
// the edge: a place that moves with the integrator's tolerance.
//
// The strike rate itself stays smooth through p_g: with the guard's value near its minimum
// g(t) ~ a (t - t_m)^2 + c, the strike r = 2 sqrt(-a c) is a smooth function of w = sqrt(-c),
// and (z, p, w) solve a smooth system through w = 0. So p and z are smooth functions of r
// along the branch, and p_g is their value at r = 0: inverse polynomial interpolation through
// the gaits that, going back from the last one (rate r_L), first reach rates 2 r_L, 3 r_L and
// 4 r_L: the extrapolation is by one node spacing. The error estimate is the difference between the
// cubic (four gaits) and the quadratic (three) at r = 0. On the seed walker beyond its psi fold the
// estimates from the branches computed at rtol 1e-11 and 1e-13 (their last gaits at
// psi = 0.01779 and 0.01745) agree to 6e-7, within their errors (2.6e-6 and 4.2e-7; tests).
#pragma once

#include <optional>
#include <type_traits>
#include <vector>

#include "gaitcont/model/step_record.h"

namespace gaitcont {

// A branch ends by grazing only once its strike rate is below this fraction of the fastest
// strike in the sequence given (a continuation's: its leg, from the start).
inline constexpr double kGrazingFraction = 0.05;
// ... and when the cubic and quadratic estimates agree to this fraction of the distance
// extrapolated.
inline constexpr double kGrazingAgreement = 0.1;

struct GrazingEstimate {
  static constexpr int kNodes = 4;
  double parameter = 0.0;      // where the strike rate extrapolates to 0
  double error = 0.0;          // |cubic - quadratic| estimate of parameter
  double last_fraction = 0.0;  // the last gait's |strike rate| / the fastest strike's
  // The cubic's nodes (indices into the sequence, the last gait first) and its weights at
  // rate 0.
  int node[kNodes] = {0, 0, 0, 0};
  double weight[kNodes] = {0, 0, 0, 0};

  // A quantity smooth along the branch (z, a gait figure) extrapolated to the grazing, from
  // its values at(i) at the sequence's gaits i.
  template <class At>
  auto Extrapolate(At&& at) const {
    using T = std::decay_t<decltype(at(node[0]))>;
    T sum = weight[0] * at(node[0]);
    for (int k = 1; k < kNodes; ++k) sum += weight[k] * at(node[k]);
    return sum;
  }
};

// The grazing of a branch whose gaits, in order along it up to the last one computed, have
// parameters p and strike rates `rate` (of one size). nullopt unless the last gait's |rate| is
// below kGrazingFraction of the largest, the stretch of four gaits used is monotone in p and
// in |rate| (one sign), the grazing lies beyond the last gait in the branch's direction, and
// the two estimates agree to kGrazingAgreement of the extrapolation.
std::optional<GrazingEstimate> EstimateGrazing(const std::vector<double>& p,
                                               const std::vector<double>& rate);

}  // namespace gaitcont
