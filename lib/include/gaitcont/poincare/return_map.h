// The Poincare return map P of a hybrid walker, type-erased over the model.
//
// Below this interface everything is templated on the model (poincare/model_return_map.h: no
// virtual call per right-hand-side evaluation); above it the fixed-point solvers, Floquet
// multipliers, continuation and optimisation see only P, its Jacobian and named parameters.
// One virtual call per map evaluation costs nothing against the ~10^3 flops of a step. This
// header does not pull in the integrators (odeint, Boost.Math, Ceres' Jet): only the files
// that instantiate a model's map include model_return_map.h.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitcont/model/design_variable.h"
#include "gaitcont/model/drawing.h"
#include "gaitcont/model/monitor_info.h"
#include "gaitcont/model/parameter.h"
#include "gaitcont/model/step_record.h"
#include "gaitcont/poincare/reference_gait.h"
#include "gaitcont/sim/integrator_options.h"
#include "gaitcont/sim/step_extras.h"

namespace gaitcont {

// A state-to-state Jacobian (d x_plus / d x0), heap-free like StateVector.
using StateMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStateDim, kMaxStateDim>;

// Receives trajectory samples: time and the model's trajectory row.
using TrajectorySink = std::function<void(double t, const std::vector<double>& row)>;
// Receives trajectory samples as states.
using StateSink = std::function<void(double t, const StateVector& x)>;

class ReturnMap {
 public:
  virtual ~ReturnMap() = default;

  virtual std::string_view model_name() const = 0;
  virtual int dim() const = 0;  // section dimension
  virtual int state_dim() const = 0;
  virtual std::vector<std::string> section_names() const = 0;
  virtual std::string section_description() const = 0;

  // P(z): one step from section coordinates z. The record's outcome tells whether the step
  // completed; on success record.z_next = P(z).
  virtual StepRecord Evaluate(const SectionVector& z, const StepExtras& extras = {}) const = 0;
  // P(z) and its exact Jacobian DP(z) (variational equations, saltation, reset Jacobian).
  virtual StepRecord EvaluateWithJacobian(const SectionVector& z, SectionMatrix* DP) const = 0;
  // One step from a full state, its trajectory sampled every `dt` from `t_offset` on (the
  // sample times are t_offset + k dt in the sink's time), `x_offset` added to the forward
  // position columns.
  virtual StepRecord SampleStep(const StateVector& x0, double t_offset, double x_offset, double dt,
                                const TrajectorySink& sink) const = 0;

  // One step from x0 with its states sampled every dt (local time, from 0).
  virtual StepRecord SampleStates(const StateVector& x0, double dt, const StateSink& sink) const {
    (void)x0;
    (void)dt;
    (void)sink;
    throw std::logic_error("this return map does not sample states");
  }

  // One step from a full state x0 (which need not lie on the section, e.g. after a disturbed
  // step), its heel strike on a floor `floor_height` higher than the stance foot's (0: the
  // model's own guard; nonzero only when has_floor_height(), sim/floor_step.h). With
  // `jacobian`, d x_plus / d x0 (variational equations, saltation, reset); with
  // `height_derivative`, d x_plus / d floor_height (requires has_floor_height()). The record's
  // z_start is Project(x0). Throws std::invalid_argument for a bad x0 or an unsupported height.
  virtual StepRecord EvaluateFromState(const StateVector& x0, double floor_height,
                                       StateMatrix* jacobian,
                                       StateVector* height_derivative) const {
    (void)x0;
    (void)floor_height;
    (void)jacobian;
    (void)height_derivative;
    throw std::logic_error("this return map does not step from full states");
  }
  // Whether the model declares the floor-height hook (SwingFootHeight, sim/floor_step.h).
  virtual bool has_floor_height() const { return false; }

  virtual StateVector Embed(const SectionVector& z) const = 0;
  virtual SectionVector Project(const StateVector& x) const = 0;
  virtual double ProgressCoordinate(const StateVector& x) const = 0;
  virtual SectionVector DefaultStart() const = 0;
  virtual std::vector<std::string> trajectory_columns() const = 0;
  // How the trajectory columns group into the panels of a time-history figure (empty: the
  // model says nothing, and the figure draws every column in one panel).
  virtual std::vector<TrajectoryPanel> trajectory_panels() const { return {}; }
  // The model's stick figure at state x (empty when the model draws nothing).
  virtual std::vector<Shape> Draw(const StateVector& x, double x_offset) const {
    (void)x;
    (void)x_offset;
    return {};
  }

  // Named parameters. SetParameter validates the whole set and throws std::invalid_argument
  // (naming the field and its range) leaving the map unchanged.
  virtual std::vector<ParameterInfo> parameter_info() const = 0;
  virtual std::vector<ChoiceInfo> choice_info() const = 0;
  virtual double GetParameter(std::string_view name) const = 0;
  virtual void SetParameter(std::string_view name, double value) = 0;
  // Sets several at once and validates once (so that e.g. R < a + b is checked on the
  // final set); throws std::invalid_argument leaving the map unchanged.
  virtual void SetParameters(const std::vector<std::pair<std::string, double>>& values,
                             const std::vector<std::pair<std::string, std::string>>& choices) = 0;
  virtual std::string GetChoice(std::string_view name) const = 0;
  virtual void SetChoice(std::string_view name, std::string_view value) = 0;

  // The model's monitor (its name, unit and threshold), whose stance minimum every gait
  // reports (StepRecord::min_monitor, GaitFigures::monitor_min).
  virtual MonitorInfo monitor() const { return {}; }
  // The outcomes the model's failure functions end a step with, in their order.
  virtual std::vector<StepOutcome> failure_outcomes() const { return {}; }
  // The parameters the optimiser varies when none are named (empty: the model proposes none).
  virtual std::vector<DesignVariable> design_variables() const { return {}; }

  // The model's reference gaits: parameter sets whose gait is found from the reference's
  // start, from which the gait finder follows the fixed point to other parameters. Every
  // model map has at least one; a map without any (a test's toy map) is not followed.
  virtual std::vector<ReferenceGait> ReferenceGaits() const { return {}; }

  virtual std::unique_ptr<ReturnMap> Clone() const = 0;

  const IntegratorOptions& integrator() const { return integrator_; }
  void set_integrator(const IntegratorOptions& options);  // throws invalid_argument

 protected:
  IntegratorOptions integrator_;
};

}  // namespace gaitcont
