// Lyapunov exponents of the return map along a simulated walk, by the QR method (Benettin,
// Galgani, Giorgilli and Strelcyn 1980; Eckmann and Ruelle, Rev. Mod. Phys. 57, 1985, Sec.
// IV.C) with the exact Jacobians DP(z_k) (variational equations with saltation):
//   DP(z_k) Q_k = Q_{k+1} R_{k+1},   lambda_i = (1/n) sum_{k=1..n} log |R_k(i, i)|,
// per step of the walker (natural logarithm). The first `transient` steps move the walk onto
// its attractor and turn Q towards the most expanding directions; they are not counted. On a
// stable period-1 gait the exponents are log |mu_i| of its Floquet multipliers, the largest
// log |mu_max| (a test checks this); lambda_1 > 0 on a walk marks chaos.
//
// A direction the Jacobian maps to zero (a multiplier 0, as the simplest walker's, whose
// post-impact state forgets one coordinate) has the exponent -infinity: a counted step with
// |R(i, i)| at round-off level, <= 64 eps max_j ||(DP Q)_j||_2 (see lyapunov.cc), makes
// exponent i -infinity rather than the average of log round-off (~ -36 per step), and the
// other exponents are still reported.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

struct LyapunovOptions {
  int transient = 100;  // steps walked and QR-iterated before counting (0 .. 10^6)
  int steps = 1000;     // steps counted (1 .. 10^7)
  // Called every 1000 steps (steps done, transient included; total).
  std::function<void(int done, int total)> progress;
  bool IsValid(std::string* why) const;
};

struct LyapunovResult {
  bool ok = false;
  std::string message;            // why not (a failed step: its outcome and step number)
  std::vector<double> exponents;  // largest first, one per section coordinate (-inf: above)
  int zero_directions = 0;        // exponents that are -infinity (directions mapped to zero)
  std::string note;               // when zero_directions > 0: which and from which step
  int steps = 0;                  // steps counted
  SectionVector z_end;            // the walk's last section state
  long map_evaluations = 0;
  double largest() const { return exponents.empty() ? 0.0 : exponents.front(); }
};

// From section state z0. Honours stop requests (reported as not ok, "interrupted").
LyapunovResult LyapunovExponents(const ReturnMap& map, const SectionVector& z0,
                                 const LyapunovOptions& options);

}  // namespace gaitcont
