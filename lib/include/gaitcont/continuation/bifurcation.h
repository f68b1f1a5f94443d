// Where a branch of gaits changes: the events a continuation detects and locates, and the
// test functions on the multipliers that detect them.
//
// For a fixed point z* of P(.; p) with multipliers mu_i (eigenvalues of DP(z*)):
//   fold              a real multiplier passes through +1; the branch turns in p. Detected by
//                     the sign of the parameter component of the branch tangent, which is
//                     proportional to det(DP - I) along a branch (fold.test below).
//   period doubling   a real multiplier passes through -1: det(DP + I) = prod (1 + mu_i)
//                     changes sign (a complex pair contributes |1 + mu|^2 > 0).
//   Neimark-Sacker    a complex pair crosses the unit circle: the bialternate-product test
//                     prod_{i<j} (mu_i mu_j - 1) changes sign (the pair contributes
//                     |mu|^2 - 1); a sign change caused by two real multipliers with
//                     mu_i mu_j = 1 (a neutral saddle) is not a Neimark-Sacker point and is
//                     discarded after location.
// A branch can also end for a physical reason: the walker's step fails with a physical
// outcome (model/step_outcome.h: a fall, a controller singularity, no heel strike, or a
// model's own kind) along the branch, located by bisection.
#pragma once

#include <string_view>
#include <vector>

#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

enum class BranchEventType {
  kFold,            // the branch turns in the parameter; a multiplier passes +1
  kPeriodDoubling,  // a real multiplier passes -1
  kNeimarkSacker,   // a complex pair crosses the unit circle
  kPhysicalEnd,     // the branch ends: the step fails with a physical outcome, which names
                    // the event ("singularity", "fall", "no_heel_strike", a model's own)
  kEnd,             // the branch ends for another reason (interval bound, step too small...)
};
// "fold", "period_doubling", "neimark_sacker", "physical_end", "end". An event's name in
// reports is EventName (continuation/branch.h): for a physical end, its outcome's name.
std::string_view ToString(BranchEventType type);
// The bifurcations by name ("fold", "period_doubling", "neimark_sacker"), e.g. for a
// continuation's stop list; throws std::invalid_argument naming the allowed values.
BranchEventType BifurcationTypeFromString(std::string_view name);

// True for fold, period doubling and Neimark-Sacker (located by a test function).
bool IsBifurcation(BranchEventType type);
// The event type that ends a branch whose step fails with `outcome`: kPhysicalEnd for a
// physical outcome, kEnd for the numerical ones (non-finite state, integrator failure,
// interrupted) and for a heel strike.
BranchEventType EventTypeOfFailure(StepOutcome outcome);
// True when `outcome` is a physical end of a branch (its kind says so).
bool IsPhysicalFailure(StepOutcome outcome);

// The test functions, on DP and its multipliers.
double PeriodDoublingTest(const SectionMatrix& DP);                    // det(DP + I)
double FoldMultiplierTest(const SectionMatrix& DP);                    // det(DP - I)
double NeimarkSackerTest(const std::vector<Multiplier>& multipliers);  // prod_{i<j}(mu_i mu_j - 1)

// The multiplier a located event is about: nearest +1 (fold), nearest -1 (period doubling),
// the complex one with positive imaginary part whose modulus is nearest 1 (Neimark-Sacker;
// falls back to the modulus nearest 1 when none is complex).
Multiplier CriticalMultiplier(BranchEventType type, const std::vector<Multiplier>& multipliers);

// A unit real eigenvector of DP for its real eigenvalue nearest `target` (e.g. -1 at a period
// doubling), with its largest-magnitude entry positive. False when DP has no real eigenvalue.
bool RealEigenvector(const SectionMatrix& DP, double target, SectionVector* v, double* eigenvalue);

}  // namespace gaitcont
