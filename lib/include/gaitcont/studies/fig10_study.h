// The parametric study of [UVPDW] Section V-B (Fig. 10): walking speed of the seed walker
// against the torso length l_T, the torso mass m_T and the torso offset angle psi, each for
// several foot radii R, the other parameters as Table I and tan(phi) = 0.01 fixed (the
// specific resistance of UVPDW, Eq. 41).
//
// Each curve is a branch of period-1 gaits (continuation/branch.h) started at the Table I
// value of its parameter (l_T = 0.3 m, m_T = 5 kg, psi = 0) and continued both ways to the
// ends of its interval, or to where the gait ends (a fold, or a step that no longer strikes
// the ground within max_step_time). The starting gait for each R comes from a continuation
// in R from Table I's R = 0.3 (the default start of the warm-up walk fails for small R).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gaitcont/continuation/branch.h"

namespace gaitcont {

// One panel of Fig. 10.
struct StudySweep {
  std::string parameter;  // l_T, m_T or psi (any torso_biped parameter but R)
  double from = 0.0;
  double to = 0.0;
  double start = 0.0;  // where each branch starts (its Table I value)
  double step = 0.0;   // the largest step (parameter units): sets how densely it is sampled
};

struct Fig10Options {
  // Foot radii (m), one branch per sweep each. The default 0.1, 0.2, 0.3, 0.4 m brackets
  // Table I's 0.3 m and spans the range over which both the speed ordering and the growth of
  // the stable range with R are visible on all three panels (docs/continuation.md).
  std::vector<double> foot_radii = {0.1, 0.2, 0.3, 0.4};
  std::vector<StudySweep> sweeps = DefaultSweeps();
  // Multiplies every sweep's step (smaller: denser sampling, slower).
  double step_scale = 1.0;
  // A step that has not struck the ground after this long fails (s). Near the ends of the
  // branches the gait slows down without bound (min thetadot_H -> 0, the controller
  // singularity); at the default 10 s a step there can need the integrator's 200000 steps,
  // at 3 s (about three Table I periods) it fails quickly as no_heel_strike.
  double max_step_time = 3.0;
  // Follow the branch past a fold (it returns as an unstable gait) rather than stopping.
  bool continue_past_folds = false;
  int threads = 0;  // 0: all cores
  std::function<void(const ContinuationProgress&)> progress;

  // l_T in [0, 1] m (step 1/60), m_T in [0, 20] kg (step 1/3), psi in [-0.4, 0.4] rad (step
  // 0.003): the steps give every default branch at least 50 points, the gaits existing only
  // on part of the m_T and psi intervals.
  static std::vector<StudySweep> DefaultSweeps();
  // False and a reason naming the field when an option is out of range.
  bool IsValid(std::string* why) const;
};

// The largest run of consecutive stable points around a branch's start, bounded by the
// located events just beyond it (period doubling, fold, physical end, interval end).
struct StableRange {
  bool exists = false;  // the start gait is stable
  double lower = 0.0;   // the parameter range
  double upper = 0.0;
  double speed_at_lower = 0.0, speed_at_upper = 0.0;
  std::string lower_end;  // the event (or branch end) just beyond, e.g. "fold at 0.0853"
  std::string upper_end;
};
StableRange StableRangeOf(const BranchSummary& branch);

struct [[nodiscard]] Fig10Study {
  std::vector<double> foot_radii;
  std::vector<StudySweep> sweeps;
  // branches[s * foot_radii.size() + r]: sweep s, radius r.
  std::vector<BranchSummary> branches;
  // The continuations in R from 0.3 that found each radius's starting gait.
  std::vector<BranchSummary> start_branches;
  double seconds = 0.0;

  const BranchSummary& branch(std::size_t sweep, std::size_t radius) const {
    return branches[sweep * foot_radii.size() + radius];
  }
  // Every branch started (has points).
  bool IsSolutionUsable() const;
};

// Runs the study on the seed walker (torso_biped at Table I). Throws std::invalid_argument
// for bad options.
Fig10Study RunFig10Study(const Fig10Options& options);

// The CSV of one sweep (continuation/branch_output.h's columns; the branches' labels are
// "R=<value>").
std::string Fig10Csv(const Fig10Study& study, std::size_t sweep);
// A table per sweep: R, stable range and what ends it, speed at its ends and at the start.
std::string Fig10Report(const Fig10Study& study);

}  // namespace gaitcont
