// Floquet multipliers of a periodic gait: the eigenvalues of DP(z*), by central finite
// differences or exactly (variational equations, saltation at the guard, reset Jacobian).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

enum class FloquetMethod { kFiniteDifference, kExact };
std::string_view ToString(FloquetMethod method);            // "fd", "exact"
FloquetMethod FloquetMethodFromString(std::string_view s);  // throws invalid_argument

struct Multiplier {
  double re = 0.0;
  double im = 0.0;
  double abs = 0.0;
};

struct [[nodiscard]] FloquetResult {
  FloquetMethod method = FloquetMethod::kExact;
  bool ok = false;
  std::string message;     // why not ok
  SectionMatrix jacobian;  // DP(z*)
  // Sorted by modulus, largest first; a complex pair has the positive imaginary part first.
  std::vector<Multiplier> multipliers;
  double max_abs = 0.0;
  long map_evaluations = 0;
  double seconds = 0.0;

  bool stable() const { return ok && max_abs < 1.0; }  // every |multiplier| < 1
};

// `fd_relative_step` 0 picks DefaultFiniteDifferenceStep (poincare/fixed_point.h).
FloquetResult ComputeFloquet(const ReturnMap& map, const SectionVector& z, FloquetMethod method,
                             double fd_relative_step = 0.0);

// The multipliers of a DP(z*) already evaluated by `method` (map_evaluations 0).
FloquetResult FloquetFromJacobian(const SectionMatrix& DP, FloquetMethod method);

// Eigenvalues of a real square matrix in the order described above.
std::vector<Multiplier> SortedEigenvalues(const SectionMatrix& A);

}  // namespace gaitcont
