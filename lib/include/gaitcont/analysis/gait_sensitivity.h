// The gait sensitivity norm of Hobbelen and Wisse, "A disturbance rejection measure for limit
// cycle walkers: the gait sensitivity norm", IEEE T-RO 23(6), 2007: the H2 norm of the
// linearised step-to-step response of gait indicators to a disturbance.
//
// The linearised system of the paper's Eqs. (3)-(4), about the gait's fixed point z*:
//   z_{k+1} = A z_k + B d_k,   e_k = C z_k + D d_k,
// A = DP(z*) the exact Jacobian of the return map (variational equations with saltation), B
// the disturbance Jacobian, C and D the indicators' derivatives. The response to a unit
// disturbance at step 0 (z_0 = 0, d_0 = 1, d_k = 0 after) is e_0 = D, e_k = C A^{k-1} B, and
// the norm (the paper's Eq. 5, the H2 norm of the system) is
//   || de / dd ||_2 = sqrt(sum_k ||e_k||^2).
// For a push (a change of a section coordinate just after heel strike) B = A e_i and
// D = C e_i. For a floor-height change the disturbed heel strike leaves the walker off the
// section (its post-impact configuration is not the model's guard), so the first response is
// taken in the full state: b = d x_plus / d h exactly (sim/floor_step.h), e_1 the indicators'
// derivative along b, and z_2 = Project(J b) with J the exact state Jacobian of the step; from
// step 2 on the response is A^{k-2} z_2 on the section.
//
// A and B are exact; C and D (and e_1 after a floor change) are central differences of the
// indicators over single steps, with an error of order fd_step^2 (truncation) plus
// rtol / fd_step (integration): about 1e-9 relative at the defaults.
#pragma once

#include <string>
#include <vector>

#include "gaitcont/analysis/disturbance.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

struct SensitivityOptions {
  std::vector<Indicator> indicators = {Indicator::kStepTime, Indicator::kStepLength,
                                       Indicator::kSpeed};
  std::vector<Disturbance> disturbances;  // at least one (ParseDisturbance)
  // Relative step of the indicators' central differences (1e-8 .. 1e-2): coordinate i of z
  // moves by fd_step max(1, |z_i|), the floor by fd_step times the gait's step length.
  double fd_step = 1e-5;
  int max_steps = 100000;  // most terms of the sum (10 .. 10^7)
  bool IsValid(std::string* why) const;
};

// The response e_k (k = 0, 1, ...) to one unit disturbance and its norm.
struct DisturbanceResponse {
  Disturbance disturbance;
  std::vector<std::vector<double>> e;  // e[k][i]: indicator i on step k
  double norm = 0.0;                   // sqrt(sum_k ||e_k||^2)
};

struct SensitivityResult {
  bool ok = false;
  std::string message;  // why not ok (unstable gait, a failed step, no decay)
  std::vector<Indicator> indicators;
  SectionVector z_star;
  SectionMatrix A;  // DP(z*)
  double max_multiplier_abs = 0.0;
  std::vector<DisturbanceResponse> responses;  // one per disturbance, in the options' order
  long map_evaluations = 0;
};

// The gait sensitivity norm at the fixed point z_star (a solved gait: P(z*) = z*). Throws
// std::invalid_argument for bad options; a numerical failure (unstable gait, failed step) is
// reported in the result.
SensitivityResult GaitSensitivity(const ReturnMap& map, const SectionVector& z_star,
                                  const SensitivityOptions& options);

}  // namespace gaitcont
