// ModelReturnMap<M>: the return map of a hybrid model M (model/hybrid_model.h), the one
// implementation of the ReturnMap interface (poincare/return_map.h) for models. Everything below
// it is templated on M, so the right-hand side is called without a virtual call; include this
// header only where a model's map is made (the model registry, tests of one model).
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/poincare/return_map.h"
#include "gaitcont/sim/floor_step.h"
#include "gaitcont/sim/hybrid_step.h"

namespace gaitcont {

// Wraps a hybrid model M (model/hybrid_model.h) whose Params offer Get/Set/Validate/Info.
// M is checked requirement by requirement (CheckModel), so that a model missing a member is
// told which one and what it must be before anything else fails to compile.
template <class M>
class ModelReturnMap final : public ReturnMap {
  static_assert(CheckModel<M>(), "M is not a HybridModel (model/hybrid_model.h): see above");

 public:
  using Params = typename M::Params;
  explicit ModelReturnMap(const Params& params) : model_(params) {}

  const M& model() const { return model_; }
  std::string_view model_name() const override { return M::kName; }
  int dim() const override { return M::kSectionDim; }
  int state_dim() const override { return M::kStateDim; }
  std::vector<std::string> section_names() const override { return M::SectionNames(); }
  std::string section_description() const override { return M::SectionDescription(); }

  StepRecord Evaluate(const SectionVector& z, const StepExtras& extras) const override {
    StepRecord rec = SimulateStep(model_, model_.Embed(ToSection(z)), integrator_, extras);
    FinishRecord(z, &rec);
    return rec;
  }

  StepRecord EvaluateWithJacobian(const SectionVector& z, SectionMatrix* DP) const override {
    Eigen::Matrix<double, M::kStateDim, M::kStateDim> J;
    StepRecord rec = SimulateStepWithJacobian(model_, model_.Embed(ToSection(z)), integrator_, &J);
    FinishRecord(z, &rec);
    if (rec.ok()) {
      const Eigen::Matrix<double, M::kSectionDim, M::kSectionDim> DPs =
          model_.ProjectJacobian() * J * model_.EmbedJacobian();
      // Element by element: g++ 12 misreads Eigen's packet copy of a 1x1 matrix into the
      // runtime-sized one (S = 1) as an out-of-bounds read (-Warray-bounds).
      DP->resize(M::kSectionDim, M::kSectionDim);
      for (int i = 0; i < M::kSectionDim; ++i)
        for (int j = 0; j < M::kSectionDim; ++j) (*DP)(i, j) = DPs(i, j);
    }
    return rec;
  }

  StepRecord EvaluateFromState(const StateVector& x0, double floor_height, StateMatrix* jacobian,
                               StateVector* height_derivative) const override {
    if (x0.size() != M::kStateDim || !x0.allFinite()) {
      throw std::invalid_argument(
          fmt::format("state must be {} finite numbers for model {}", M::kStateDim, M::kName));
    }
    if (!std::isfinite(floor_height)) {
      throw std::invalid_argument("floor_height must be a finite number");
    }
    const typename M::State x(x0);
    StepRecord rec;
    if constexpr (HasFloorHeight<M>) {
      // At height 0 the model's own guard: the floor's guard has the same zero set there
      // (docs/writing-a-model.md), and the step is then bit for bit the map's.
      if (floor_height == 0.0) {
        rec = Step(model_, x, jacobian);
      } else {
        rec = Step(FloorStepModel<M>(model_, floor_height), x, jacobian);
      }
      if (rec.ok() && height_derivative != nullptr) {
        *height_derivative = FloorHeightDerivative(model_, typename M::State(rec.x_minus));
      }
    } else {
      if (floor_height != 0.0 || height_derivative != nullptr) {
        throw std::invalid_argument(fmt::format(
            "model {} does not declare the floor-height hook (SwingFootHeight): floor-height "
            "disturbances are not available for it",
            M::kName));
      }
      rec = Step(model_, x, jacobian);
    }
    FinishRecord(model_.Project(x), &rec);
    return rec;
  }
  bool has_floor_height() const override { return HasFloorHeight<M>; }

  StepRecord SampleStep(const StateVector& x0, double t_offset, double x_offset, double dt,
                        const TrajectorySink& sink) const override {
    struct Sampler {
      const M* model;
      const TrajectorySink* sink;
      double t_offset, x_offset, dt, next_t;
      double next() const { return next_t; }
      void operator()(double t, const typename M::State& x) {
        (*sink)(t + t_offset, model->TrajectoryRow(x, x_offset));
        next_t = (std::floor((t + t_offset) / dt + 0.5) + 1.0) * dt - t_offset;
      }
    };
    // First sample at the first grid time at or after t_offset.
    const double first = std::ceil(t_offset / dt - 1e-9) * dt - t_offset;
    Sampler sampler{&model_, &sink, t_offset, x_offset, dt, first};
    StepExtras extras;
    extras.track_invariant = true;
    extras.refine_monitor_min = true;
    StepRecord rec = SimulateStep(model_, typename M::State(x0), integrator_, extras, &sampler);
    FinishRecord(model_.Project(typename M::State(x0)), &rec);
    return rec;
  }

  StepRecord SampleStates(const StateVector& x0, double dt, const StateSink& sink) const override {
    struct Sampler {
      const StateSink* sink;
      double dt;
      long k = 0;
      double next() const { return static_cast<double>(k) * dt; }
      void operator()(double t, const typename M::State& x) {
        (*sink)(t, StateVector(x));
        ++k;
      }
    };
    Sampler sampler{&sink, dt};
    StepRecord rec = SimulateStep(model_, typename M::State(x0), integrator_, {}, &sampler);
    FinishRecord(model_.Project(typename M::State(x0)), &rec);
    return rec;
  }

  StateVector Embed(const SectionVector& z) const override { return model_.Embed(ToSection(z)); }
  SectionVector Project(const StateVector& x) const override {
    return model_.Project(typename M::State(x));
  }
  double ProgressCoordinate(const StateVector& x) const override {
    return model_.ProgressCoordinate(typename M::State(x));
  }
  SectionVector DefaultStart() const override { return model_.DefaultStart(); }
  std::vector<std::string> trajectory_columns() const override { return M::TrajectoryColumns(); }
  std::vector<TrajectoryPanel> trajectory_panels() const override {
    if constexpr (requires { M::TrajectoryPanels(); }) {
      return M::TrajectoryPanels();
    } else {
      return {};
    }
  }
  std::vector<Shape> Draw(const StateVector& x, double x_offset) const override {
    if constexpr (requires(const M& m, const typename M::State& s) { m.Draw(s, 0.0); }) {
      return model_.Draw(typename M::State(x), x_offset);
    } else {
      (void)x;
      (void)x_offset;
      return {};
    }
  }

  MonitorInfo monitor() const override { return MonitorOf<M>(); }
  std::vector<StepOutcome> failure_outcomes() const override {
    std::vector<StepOutcome> out;
    for (int k = 0; k < M::kNumFailures; ++k) out.push_back(model_.FailureOutcome(k));
    return out;
  }
  std::vector<DesignVariable> design_variables() const override { return DesignVariablesOf<M>(); }
  std::vector<ParameterInfo> parameter_info() const override { return Params::Info(); }
  std::vector<ChoiceInfo> choice_info() const override { return Params::Choices(); }
  double GetParameter(std::string_view name) const override { return model_.params().Get(name); }
  void SetParameter(std::string_view name, double value) override {
    Params p = model_.params();
    p.Set(name, value);
    model_ = M(p);  // validates; throws leaving *this unchanged
  }
  void SetParameters(const std::vector<std::pair<std::string, double>>& values,
                     const std::vector<std::pair<std::string, std::string>>& choices) override {
    Params p = model_.params();
    for (const auto& [name, value] : values) p.Set(name, value);
    for (const auto& [name, value] : choices) p.SetChoice(name, value);
    model_ = M(p);
  }
  std::string GetChoice(std::string_view name) const override {
    return model_.params().GetChoice(name);
  }
  void SetChoice(std::string_view name, std::string_view value) override {
    Params p = model_.params();
    p.SetChoice(name, value);
    model_ = M(p);
  }
  // From M::References() (name and Params of each, optionally a start guess) when the model
  // has them, else its default parameters.
  std::vector<ReferenceGait> ReferenceGaits() const override {
    std::vector<ReferenceGait> out;
    auto add = [&out](std::string name, const Params& p, std::optional<SectionVector> guess) {
      ReferenceGait r;
      r.name = std::move(name);
      for (const auto& info : Params::Info()) r.values.emplace_back(info.name, p.Get(info.name));
      for (const auto& c : Params::Choices()) r.choices.emplace_back(c.name, p.GetChoice(c.name));
      r.guess = std::move(guess);
      out.push_back(std::move(r));
    };
    if constexpr (requires { M::References(); }) {
      for (const auto& ref : M::References()) {
        std::optional<SectionVector> guess;
        if (ref.guess) guess = SectionVector(*ref.guess);
        add(ref.name, ref.params, std::move(guess));
      }
    } else {
      add("defaults", Params{}, std::nullopt);
    }
    return out;
  }
  std::unique_ptr<ReturnMap> Clone() const override {
    return std::make_unique<ModelReturnMap>(*this);
  }

 private:
  typename M::Section ToSection(const SectionVector& z) const {
    if (z.size() != M::kSectionDim || !z.allFinite()) {
      throw std::invalid_argument(
          fmt::format("section state must be {} finite numbers ({}) for model {}", M::kSectionDim,
                      fmt::join(M::SectionNames(), ", "), M::kName));
    }
    return typename M::Section(z);
  }
  // One step of `model` (M or M on a displaced floor) from x, with its state Jacobian when
  // `jacobian` is given.
  template <class Model>
  StepRecord Step(const Model& model, const typename M::State& x, StateMatrix* jacobian) const {
    if (jacobian == nullptr) {
      StepExtras extras;
      return SimulateStep(model, x, integrator_, extras);
    }
    // Zeroed: written only on a heel strike, which g++ cannot see (-Wmaybe-uninitialized).
    Eigen::Matrix<double, M::kStateDim, M::kStateDim> J =
        Eigen::Matrix<double, M::kStateDim, M::kStateDim>::Zero();
    StepRecord rec = SimulateStepWithJacobian(model, x, integrator_, &J);
    if (rec.ok()) {
      jacobian->resize(M::kStateDim, M::kStateDim);
      for (int i = 0; i < M::kStateDim; ++i)
        for (int j = 0; j < M::kStateDim; ++j) (*jacobian)(i, j) = J(i, j);
    }
    return rec;
  }
  void FinishRecord(const SectionVector& z, StepRecord* rec) const {
    rec->z_start = z;
    if (rec->ok()) rec->z_next = model_.Project(typename M::State(rec->x_plus));
  }

  M model_;
};

}  // namespace gaitcont
