// The interface a hybrid walker implements for the generic core (simulation, return map,
// fixed points, Floquet multipliers, continuation, optimisation). It is a compile-time
// interface: the stance flow is called millions of times, so no virtual call sits on it.
//
// A model M provides
//   kName, kStateDim (N), kSectionDim (S), kQuadratureDim (Q), kNumFailures (F), Params;
//   Flow<T>(x)          dx/dt of the continuous phase, templated on the scalar (double, Jet);
//   Guard(x)            the event function: a step ends where it crosses 0 upwards ...
//   GuardGradient(x)    ... its gradient (for the saltation term of the exact multipliers),
//   GuardArmed(x)       ... and only where this holds at the crossing;
//   Reset<T>(x_minus)   the impact map, relabelling included, templated on the scalar;
//   FailureValues(x)    F functions, each positive while the step may go on; the first to
//                       reach 0 ends the step with FailureOutcome(k) and FailureText(k);
//   Integrands(x)       Q quadratures accumulated over the stance (e.g. input work);
//   Invariant(x)        a quantity the stance conserves (its drift is reported);
//   Monitor(x), MonitorRate(x, dx)   a quantity whose minimum over the stance is reported;
//   ProgressCoordinate(x)            forward position of the walker (CoM x) in the stance frame;
//   Embed(z), EmbedJacobian()        section coordinates -> state (affine);
//   Project(x), ProjectJacobian()    state -> section coordinates (linear);
//   DefaultStart()      a section state from which the default gait is reached by walking;
//   Figures(x_start, x_minus, x_plus)  the step's figures (StepFigures).
#pragma once

#include <concepts>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/model/step_outcome.h"
#include "gaitcont/model/step_record.h"

namespace gaitcont {

template <class M>
concept HybridModel = requires(const M& model, const typename M::State& x,
                               const typename M::Section& z) {
  { M::kStateDim } -> std::convertible_to<int>;
  { M::kSectionDim } -> std::convertible_to<int>;
  { M::kQuadratureDim } -> std::convertible_to<int>;
  { M::kNumFailures } -> std::convertible_to<int>;
  { model.template Flow<double>(x) } -> std::convertible_to<typename M::State>;
  { model.template Reset<double>(x) } -> std::convertible_to<typename M::State>;
  { model.Guard(x) } -> std::convertible_to<double>;
  { model.GuardArmed(x) } -> std::convertible_to<bool>;
  { model.GuardGradient(x) };
  { model.FailureValues(x) };
  { model.FailureOutcome(0) } -> std::convertible_to<StepOutcome>;
  { model.FailureText(0) } -> std::convertible_to<const char*>;
  { model.Integrands(x) };
  { model.Invariant(x) } -> std::convertible_to<double>;
  { model.Monitor(x) } -> std::convertible_to<double>;
  { model.MonitorRate(x, x) } -> std::convertible_to<double>;
  { model.ProgressCoordinate(x) } -> std::convertible_to<double>;
  { model.Embed(z) } -> std::convertible_to<typename M::State>;
  { model.Project(x) } -> std::convertible_to<typename M::Section>;
  { model.EmbedJacobian() };
  { model.ProjectJacobian() };
  { model.DefaultStart() } -> std::convertible_to<typename M::Section>;
  { model.Figures(x, x, x) } -> std::convertible_to<StepFigures>;
};

}  // namespace gaitcont
