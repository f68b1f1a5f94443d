// What one step of a hybrid walker produced: the named outcome and the step's figures.
#pragma once

#include <string>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/model/step_outcome.h"

namespace gaitcont {

inline constexpr int kMaxStateDim = 8;
inline constexpr int kMaxSectionDim = 6;
// Runtime-sized, heap-free vectors: the models' dimensions differ, the storage does not.
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStateDim, 1>;
using SectionVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSectionDim, 1>;
using SectionMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSectionDim, kMaxSectionDim>;

// Quantities a model computes at the end of a completed step (its own units).
struct StepFigures {
  double step_length = 0.0;          // Delta X_g: CoM progress over the stance (Eq. 24)
  double contact_step_length = 0.0;  // distance between successive contact points
  double alpha = 0.0;                // half inter-leg angle at heel strike
  double energy_minus = 0.0;         // mechanical energy just before impact (Eq. 20)
  double energy_plus = 0.0;          // ... and just after
  double weight = 1.0;               // M g, for the specific resistance p / (M g v)
};

struct StepRecord {
  StepOutcome outcome = StepOutcome::kHeelStrike;
  std::string message;    // what failed and the measured value; empty on a heel strike
  double duration = 0.0;  // step period T, or the time of the failure
  SectionVector z_start;  // section coordinates at the start (filled by the return map)
  SectionVector z_next;   // ... and after the heel strike: P(z_start)
  StateVector x_start;    // state at the start of the step
  StateVector x_minus;    // state at the heel strike (or at the failure)
  StateVector x_plus;     // state after impact and relabelling (heel strike only)
  StepFigures figures;
  double input_work = 0.0;       // integral of Eq. (23)'s integrand over the stance
  double invariant_drift = 0.0;  // max |I(x(t)) - I(x(0))| / max(1, |I(x(0))|) at the steps
  double min_monitor = 0.0;      // min over the stance of the model's monitor (seed: thetadot_H)
  // d/dt of the guard at the heel strike, grad g(x_minus) . f(x_minus) (0 on a failure): how
  // transversally the swing foot meets the ground. It falls to 0 where a branch of gaits ends
  // by grazing (continuation/grazing.h).
  double strike_rate = 0.0;
  long rhs_evaluations = 0;
  long integration_steps = 0;

  bool ok() const { return outcome == StepOutcome::kHeelStrike; }
  double speed() const { return figures.step_length / duration; }  // Eq. (24)
  double input_power() const { return input_work / duration; }     // p of Eq. (23)
  // p / (M g v) = W / (M g Delta X_g).
  double specific_resistance() const { return input_work / (figures.weight * figures.step_length); }
  double impact_energy_loss() const { return figures.energy_minus - figures.energy_plus; }
};

}  // namespace gaitcont
