// What a simulated step may do beyond what a return map needs (sim/hybrid_step.h).
#pragma once

namespace gaitcont {

// Extra work a step may do beyond what a return map needs.
struct StepExtras {
  bool track_invariant = false;  // evaluate the model's invariant at every step (its drift)
  // Locate the monitor's minimum (seed: min thetadot_H) on the dense output rather than only
  // sampling it at the integrator's steps: the stance loop keeps the two integrator steps
  // around the smallest sampled value and searches their dense output at the end (about two
  // Brent searches; the stance is integrated once).
  bool refine_monitor_min = false;
};

}  // namespace gaitcont
