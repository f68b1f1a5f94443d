// The interface a hybrid walker implements for the generic core (simulation, return map,
// fixed points, Floquet multipliers, continuation, optimisation). It is a compile-time
// interface: the stance flow is called millions of times, so no virtual call sits on it.
// docs/writing-a-model.md explains each member with a worked example.
//
// A model M provides
//   kName, Params           its registry name; its parameters (Get/Set/Validate/Info/Choices,
//                           GetChoice/SetChoice), with explicit M(const Params&) and params();
//   kStateDim (N), kSectionDim (S), kQuadratureDim (Q), kNumFailures (F), State, Section;
//   Flow<T>(x)          dx/dt of the continuous phase, templated on the scalar (double, Jet);
//   Guard(x)            the event function: a phase ends where it crosses 0 upwards ...
//   GuardGradient(x)    ... its gradient (for the saltation term of the exact multipliers),
//   GuardArmed(x)       ... and only where this holds at the crossing;
//   Reset<T>(x_minus)   the impact map, relabelling included, templated on the scalar;
//   FailureValues(x)    F functions, each positive while the step may go on; the first to
//                       reach 0 ends the step with FailureOutcome(k) (a StepOutcome: one of
//                       the core's kinds or the model's own, model/step_outcome.h) and the
//                       message FailureText(k);
//   Integrands(x)       Q quadratures accumulated over the stance (e.g. input work);
//   Invariant(x)        a quantity the stance conserves (its drift is reported);
//   Monitor(x)          a quantity whose minimum over the stance is reported (named by
//                       kMonitor, below);
//   ProgressCoordinate(x)            forward position of the walker (CoM x) in the stance frame;
//   Embed(z), EmbedJacobian()        section coordinates -> state (affine);
//   Project(x), ProjectJacobian()    state -> section coordinates (linear);
//   SectionNames(), SectionDescription()  the section coordinates, for users;
//   TrajectoryColumns(), TrajectoryRow(x, x_offset)  the sampled trajectory's columns;
//   DefaultStart()      a section state from which the default gait is reached by walking;
//   Figures(x_start, x_minus, x_plus)  the step's figures (StepFigures).
// Optional members (used when present):
//   kMonitor            static constexpr MonitorInfo: the monitor's name, symbol, unit and
//                       the threshold a usable gait keeps (model/monitor_info.h); without
//                       it the monitor is "monitor", with no threshold;
//   DesignVariables()   static std::vector<DesignVariable>: the parameters (and bounds)
//                       the optimiser varies when the user names none;
//   FlowWithIntegrands(x, &q)  the flow and the integrands from one evaluation;
//   TrajectoryPanels()         how figures group the trajectory columns;
//   Draw(x, x_offset)          the walker's shapes for animations;
//   References()               reference gaits {name, params, optional guess} the gait finder
//                              starts from (poincare/reference_gait.h);
//   kNumPhases (K), FirstPhase(), PhaseName(p)   a step of several phases, below;
//   SwingFootHeight(x), SwingFootHeightGradient(x)  the floor-height hook of the
//                              disturbance analyses (sim/floor_step.h).
//
// Multi-phase steps. With kNumPhases = K > 1 a step is the sequence of phases
// FirstPhase(), ..., K - 1 (FirstPhase() defaults to 0, e.g. a parameter may lock a knee and
// skip the free-knee phase), each with its own flow, guard and reset: Flow<T>(x, p),
// Guard(x, p), GuardGradient(x, p), GuardArmed(x, p) and Reset<T>(x, p) then take the phase
// index p; phase p's guard ends it, Reset(x, p) maps its end onto phase p + 1's start, and
// the last phase's reset is the step's impact map. FailureValues, Integrands, Invariant,
// Monitor and FlowWithIntegrands may take p too. The state has one size in every phase: a
// phase with fewer degrees of freedom keeps the others slaved (its flow keeps the constraint
// invariant, its entry reset lands on it), so records, samples and Jacobians are N-sized.
#pragma once

#include <array>
#include <concepts>
#include <string>
#include <vector>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/model/design_variable.h"
#include "gaitcont/model/monitor_info.h"
#include "gaitcont/model/step_outcome.h"
#include "gaitcont/model/step_record.h"

namespace gaitcont {

// The number of phases of a step of M: M::kNumPhases, 1 when M does not say.
template <class M>
constexpr int NumPhases() {
  if constexpr (requires { M::kNumPhases; }) {
    return M::kNumPhases;
  } else {
    return 1;
  }
}

// The phase a step of `model` starts in: model.FirstPhase(), 0 when M has no such hook.
template <class M>
int FirstPhase(const M& model) {
  if constexpr (requires { model.FirstPhase(); }) {
    return model.FirstPhase();
  } else {
    return 0;
  }
}

// A phase's name for messages: M::PhaseName(p) when M has it, else its number.
template <class M>
std::string PhaseName(const M&, int phase) {
  if constexpr (requires { M::PhaseName(phase); }) {
    return std::string(M::PhaseName(phase));
  } else {
    return std::to_string(phase);
  }
}

// M::kMonitor, or the unnamed monitor when M does not say.
template <class M>
constexpr MonitorInfo MonitorOf() {
  if constexpr (requires { M::kMonitor; }) {
    return M::kMonitor;
  } else {
    return MonitorInfo{};
  }
}

// M::DesignVariables(), or none when M does not say.
template <class M>
std::vector<DesignVariable> DesignVariablesOf() {
  if constexpr (requires { M::DesignVariables(); }) {
    return M::DesignVariables();
  } else {
    return {};
  }
}

namespace model_requirements {

// One concept per requirement, so that a model missing one is told which (CheckModel below).
template <class M>
concept HasDimensions = requires {
  { M::kStateDim } -> std::convertible_to<int>;
  { M::kSectionDim } -> std::convertible_to<int>;
  { M::kQuadratureDim } -> std::convertible_to<int>;
  { M::kNumFailures } -> std::convertible_to<int>;
};
// The records hold states and sections in storage of kMaxStateDim and kMaxSectionDim
// (model/step_record.h).
template <class M>
concept HasDimensionsInRange =
    HasDimensions<M> && M::kSectionDim >= 1 &&
    M::kSectionDim <= kMaxSectionDim&& M::kSectionDim <= M::kStateDim&& M::kStateDim <=
        kMaxStateDim&& M::kQuadratureDim >= 0 &&
    M::kNumFailures >= 0;
template <class M>
concept HasTypes = requires {
  typename M::State;
  typename M::Section;
  typename M::Params;
}
&&std::same_as<typename M::State, Eigen::Matrix<double, M::kStateDim, 1>>&&
    std::same_as<typename M::Section, Eigen::Matrix<double, M::kSectionDim, 1>>;
template <class M>
concept HasName = requires {
  { M::kName } -> std::convertible_to<const char*>;
};
template <class M>
concept HasParams = requires(const M& m, const typename M::Params& p) {
  M(p);
  { m.params() } -> std::convertible_to<const typename M::Params&>;
  {M::Params::Info()};
  {M::Params::Choices()};
  { p.Get("") } -> std::convertible_to<double>;
  { p.GetChoice("") } -> std::convertible_to<std::string>;
}
&&requires(typename M::Params& p) {
  p.Set("", 0.0);
  p.SetChoice("", "");
};
template <class M>
concept HasNames = requires(const M& m, const typename M::State& x) {
  { M::SectionNames() } -> std::convertible_to<std::vector<std::string>>;
  { M::SectionDescription() } -> std::convertible_to<std::string>;
  { M::TrajectoryColumns() } -> std::convertible_to<std::vector<std::string>>;
  { m.TrajectoryRow(x, 0.0) } -> std::convertible_to<std::vector<double>>;
};
// Flow, guard and reset: on the state alone for one phase, with the phase index for several.
template <class M>
concept HasFlowAndReset = (NumPhases<M>() == 1 &&
                           requires(const M& m, const typename M::State& x) {
                             {
                               m.template Flow<double>(x)
                               } -> std::convertible_to<typename M::State>;
                             {
                               m.template Reset<double>(x)
                               } -> std::convertible_to<typename M::State>;
                           }) ||
                          (NumPhases<M>() > 1 && requires(const M& m, const typename M::State& x) {
                            {
                              m.template Flow<double>(x, 0)
                              } -> std::convertible_to<typename M::State>;
                            {
                              m.template Reset<double>(x, 0)
                              } -> std::convertible_to<typename M::State>;
                          });
template <class M>
concept HasGuard = (NumPhases<M>() == 1 &&
                    requires(const M& m, const typename M::State& x) {
                      { m.Guard(x) } -> std::convertible_to<double>;
                      { m.GuardArmed(x) } -> std::convertible_to<bool>;
                      {
                        m.GuardGradient(x)
                        } -> std::convertible_to<Eigen::Matrix<double, 1, M::kStateDim>>;
                    }) ||
                   (NumPhases<M>() > 1 && requires(const M& m, const typename M::State& x) {
                     { m.Guard(x, 0) } -> std::convertible_to<double>;
                     { m.GuardArmed(x, 0) } -> std::convertible_to<bool>;
                     {
                       m.GuardGradient(x, 0)
                       } -> std::convertible_to<Eigen::Matrix<double, 1, M::kStateDim>>;
                   });
template <class M>
concept HasFailures = requires(const M& m, const typename M::State& x) {
  { m.FailureOutcome(0) } -> std::convertible_to<StepOutcome>;
  { m.FailureText(0) } -> std::convertible_to<const char*>;
}
&&(
    requires(const M& m, const typename M::State& x) {
      { m.FailureValues(x) } -> std::convertible_to<std::array<double, M::kNumFailures>>;
    } ||
    requires(const M& m, const typename M::State& x) {
      { m.FailureValues(x, 0) } -> std::convertible_to<std::array<double, M::kNumFailures>>;
    });
template <class M>
concept HasStanceQuantities =
    (
        requires(const M& m, const typename M::State& x) {
          { m.Integrands(x) } -> std::convertible_to<Eigen::Matrix<double, M::kQuadratureDim, 1>>;
        } ||
        requires(const M& m, const typename M::State& x) {
          {
            m.Integrands(x, 0)
            } -> std::convertible_to<Eigen::Matrix<double, M::kQuadratureDim, 1>>;
        }) &&
    (
        requires(const M& m, const typename M::State& x) {
          { m.Invariant(x) } -> std::convertible_to<double>;
          { m.Monitor(x) } -> std::convertible_to<double>;
        } ||
        requires(const M& m, const typename M::State& x) {
          { m.Invariant(x, 0) } -> std::convertible_to<double>;
          { m.Monitor(x, 0) } -> std::convertible_to<double>;
        });
template <class M>
concept HasSection = requires(const M& m, const typename M::State& x,
                              const typename M::Section& z) {
  { m.Embed(z) } -> std::convertible_to<typename M::State>;
  { m.Project(x) } -> std::convertible_to<typename M::Section>;
  { m.EmbedJacobian() } -> std::convertible_to<Eigen::Matrix<double, M::kStateDim, M::kSectionDim>>;
  {
    m.ProjectJacobian()
    } -> std::convertible_to<Eigen::Matrix<double, M::kSectionDim, M::kStateDim>>;
  { m.DefaultStart() } -> std::convertible_to<typename M::Section>;
};
template <class M>
concept HasStepFigures = requires(const M& m, const typename M::State& x) {
  { m.ProgressCoordinate(x) } -> std::convertible_to<double>;
  { m.Figures(x, x, x) } -> std::convertible_to<StepFigures>;
};
template <class M>
concept HasPhases = NumPhases<M>()
>= 1;
// The optional members, when present, have the right types.
template <class M>
concept HasMonitorInfo = !requires {
  M::kMonitor;
}
|| requires {
  { M::kMonitor } -> std::convertible_to<MonitorInfo>;
};
template <class M>
concept HasDesignVariables = !requires {
  M::DesignVariables();
}
|| requires {
  { M::DesignVariables() } -> std::convertible_to<std::vector<DesignVariable>>;
};

}  // namespace model_requirements

template <class M>
concept HybridModel =
    model_requirements::HasDimensionsInRange<M> && model_requirements::HasTypes<M> &&
    model_requirements::HasName<M> && model_requirements::HasParams<M> &&
    model_requirements::HasNames<M> && model_requirements::HasPhases<M> &&
    model_requirements::HasFlowAndReset<M> && model_requirements::HasGuard<M> &&
    model_requirements::HasFailures<M> && model_requirements::HasStanceQuantities<M> &&
    model_requirements::HasSection<M> && model_requirements::HasStepFigures<M> &&
    model_requirements::HasMonitorInfo<M> && model_requirements::HasDesignVariables<M>;

// Checks M against HybridModel one requirement at a time, each failure naming what is missing
// and what it must be; `static_assert(CheckModel<M>())` where a model is used (the return map
// does). Returns whether M is a HybridModel.
template <class M>
consteval bool CheckModel() {
  namespace r = model_requirements;
  static_assert(r::HasDimensions<M>,
                "a model needs static constexpr int kStateDim, kSectionDim, kQuadratureDim and "
                "kNumFailures");
  if constexpr (r::HasDimensions<M>) {
    static_assert(r::HasDimensionsInRange<M>,
                  "a model's dimensions must satisfy 1 <= kSectionDim <= kStateDim, "
                  "kSectionDim <= kMaxSectionDim (6), kStateDim <= kMaxStateDim (8), "
                  "kQuadratureDim >= 0 and kNumFailures >= 0");
    static_assert(r::HasTypes<M>,
                  "a model needs the types State = Eigen::Matrix<double, kStateDim, 1>, Section "
                  "= Eigen::Matrix<double, kSectionDim, 1> and Params");
  }
  static_assert(r::HasName<M>, "a model needs static constexpr const char* kName");
  if constexpr (r::HasDimensions<M> && r::HasTypes<M>) {
    static_assert(r::HasParams<M>,
                  "a model needs explicit M(const Params&), const Params& params() const, and "
                  "Params with Get/Set(name[, value]), GetChoice/SetChoice, static Info() and "
                  "static Choices()");
    static_assert(r::HasNames<M>,
                  "a model needs static SectionNames(), SectionDescription(), "
                  "TrajectoryColumns() and std::vector<double> TrajectoryRow(x, x_offset) const");
    static_assert(r::HasPhases<M>, "M::kNumPhases, when given, must be at least 1");
    static_assert(r::HasFlowAndReset<M>,
                  "a model needs template <class T> Flow<T>(x) and Reset<T>(x) returning the "
                  "state type (with kNumPhases > 1: Flow<T>(x, phase) and Reset<T>(x, phase))");
    static_assert(r::HasGuard<M>,
                  "a model needs double Guard(x), bool GuardArmed(x) and a 1 x kStateDim "
                  "GuardGradient(x) (with kNumPhases > 1: each taking (x, phase))");
    static_assert(r::HasFailures<M>,
                  "a model needs std::array<double, kNumFailures> FailureValues(x), "
                  "StepOutcome FailureOutcome(k) and const char* FailureText(k)");
    static_assert(r::HasStanceQuantities<M>,
                  "a model needs Integrands(x) (a kQuadratureDim vector), double Invariant(x) "
                  "and double Monitor(x)");
    static_assert(r::HasSection<M>,
                  "a model needs Embed(z), Project(x), EmbedJacobian() (kStateDim x "
                  "kSectionDim), ProjectJacobian() (kSectionDim x kStateDim) and "
                  "Section DefaultStart()");
    static_assert(r::HasStepFigures<M>,
                  "a model needs double ProgressCoordinate(x) and StepFigures Figures(x_start, "
                  "x_minus, x_plus)");
    static_assert(r::HasMonitorInfo<M>,
                  "M::kMonitor, when given, must be a static constexpr gaitcont::MonitorInfo");
    static_assert(r::HasDesignVariables<M>,
                  "M::DesignVariables(), when given, must be static and return "
                  "std::vector<gaitcont::DesignVariable>");
  }
  return HybridModel<M>;
}

}  // namespace gaitcont
