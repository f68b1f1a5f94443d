// How one step of a hybrid walker ends.
#pragma once

#include <string_view>

namespace gaitcont {

enum class StepOutcome {
  kHeelStrike,             // the guard was crossed in the armed direction: a completed step
  kControllerSingularity,  // the control law became singular (seed: thetadot_H <= 0)
  kFall,                   // the walker fell (seed: hip at foot-circle height, |theta1| >= pi/2)
  kNoHeelStrike,           // no heel strike before the time limit
  kNonFinite,              // the state became NaN or infinite
  kIntegratorFailure,      // the step size underflowed or the integrator gave up
  kInterrupted,            // stopped on request (common/interrupt.h: Ctrl-C, KeyboardInterrupt)
};

std::string_view ToString(StepOutcome outcome);

// True for every outcome except kHeelStrike.
inline bool IsFailure(StepOutcome outcome) { return outcome != StepOutcome::kHeelStrike; }

}  // namespace gaitcont
