// DP(z) by Ridders' polynomial extrapolation of central differences (C. J. F. Ridders, Adv.
// Eng. Software 4(2), 1982; Numerical Recipes 3rd ed., Sec. 5.7).
//
// Plain central differences (poincare/fixed_point.h) balance truncation, h^2 |P'''| / 6,
// against the map's noise over 2h and stop near 1e-10 to 1e-8 whatever h. Ridders starts from
// a large step and shrinks it by 1.4 per level, extrapolating the sequence to h -> 0 by
// Neville's tableau (the h^2, h^4, ... terms cancel), and keeps the entry whose estimated
// error is least: the noise is divided by a large h, the truncation is extrapolated away.
// On the rimless wheel it reaches 2e-13 of the closed-form multiplier, where plain central
// differences stop at 1e-10 (tests/classic/rimless_wheel_test.cc). It costs 2 n per level
// (at most kRiddersLevels levels) against 2 n map evaluations.
#pragma once

#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

inline constexpr int kRiddersLevels = 10;

struct [[nodiscard]] RiddersJacobian {
  bool ok = false;
  std::string message;
  SectionMatrix jacobian;
  SectionVector error;  // per column: the tableau's error estimate (max norm)
  long map_evaluations = 0;
};

// `initial_relative_step` (0: 0.1) scales each column's first step by max(1, |z_j|): large,
// since the error left is the map's noise over the last steps (on the rimless wheel 1.7e-12
// from 3e-3, 1.9e-13 from 0.1, measured in tests/classic/rimless_wheel_test.cc). A level
// whose perturbed step fails (the gait at the edge of viability) restarts the column at a
// step 4x smaller, up to 6 times.
RiddersJacobian RiddersDifferenceJacobian(const ReturnMap& map, const SectionVector& z,
                                          double initial_relative_step = 0.0);

// Floquet multipliers from RiddersDifferenceJacobian (method kFiniteDifference).
FloquetResult ComputeFloquetRidders(const ReturnMap& map, const SectionVector& z,
                                    double initial_relative_step = 0.0);

}  // namespace gaitcont
