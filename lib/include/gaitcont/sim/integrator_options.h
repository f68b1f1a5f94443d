// Options of the stance-phase integration shared by simulation, return maps and solvers.
#pragma once

#include <string>
#include <string_view>

namespace gaitcont {

enum class IntegrationMethod {
  kDop853,  // Hairer's DOP853, 8th order with 7th-order dense output (ours, sim/dop853.h)
  kDopri5,  // Boost.Odeint's runge_kutta_dopri5 with dense output (the reference)
};
std::string_view ToString(IntegrationMethod method);
IntegrationMethod IntegrationMethodFromString(std::string_view name);  // throws invalid_argument

struct IntegratorOptions {
  // Local error tolerances of the adaptive stepper. The fixed-point and Floquet tolerances
  // downstream are tied to these (finite-difference steps scale as rtol^(1/3)).
  double rtol = 1e-11;
  double atol = 1e-12;
  // A step that has not struck the ground after this much time has failed (s, or the
  // model's time unit).
  double max_time = 10.0;
  // The heel-strike time is located to this absolute tolerance (s), then the state is
  // landed on it with one exact step of the stepper (not the interpolant).
  double event_time_tolerance = 1e-14;
  IntegrationMethod method = IntegrationMethod::kDop853;
  // End a step early, with the failure's outcome, when the trend of a failure function's
  // values over the accepted steps anticipates its zero while the integrator crawls towards
  // it (sim/failure_approach.h); false integrates on until the zero or the step-size underflow.
  bool anticipate_failures = true;
  // The sensitivities of the variational equations (the exact Jacobians) in DOP853's error
  // norm. false controls the step by the state's error alone: the sensitivities ride on the
  // steps the state needs (the plain map's), a map with its Jacobian costs about a fifth less,
  // and DP is accurate to a few times the tolerance instead of about the tolerance
  // (docs/performance.md). Odeint's dopri5 always controls all components.
  bool sensitivity_error_control = true;
  // DOP853 hands the stance to a stiff method (sim/stiffness_switching.h) where its step is
  // held at its stability bound (next to the UVPDW singularity), and takes it back after.
  // false integrates every stance with DOP853 alone.
  bool stiff_switching = true;

  // Returns false and a reason naming the field when an option is out of range.
  bool IsValid(std::string* why) const;
};

}  // namespace gaitcont
