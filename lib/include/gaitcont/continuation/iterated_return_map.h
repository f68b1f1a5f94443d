// P^k: a return map applied k times, as a ReturnMap of its own (a decorator).
//
// Fixed points of P^k are the period-k gaits of P; continuation and the fixed-point solvers
// treat them like any other map. The Jacobian is the chain rule's product
//   D(P^k)(z) = DP(z_{k-1}) ... DP(z_1) DP(z_0),   z_{j+1} = P(z_j),
// each factor exact (variational equations + saltation, ReturnMap::EvaluateWithJacobian).
//
// The record of P^k describes the whole k-step stride: duration, step length, input work and
// energy loss are sums over the k steps (so the speed and specific resistance are the
// stride's averages), the monitor minimum is the minimum over the steps, the invariant drift
// the maximum, the strike rate the most tangential strike's (smallest in magnitude); alpha and the
// end-of-step states are those of the last step. A failing step j returns its own record with the
// message prefixed "step j of k: ".
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

class IteratedReturnMap final : public ReturnMap {
 public:
  // Takes ownership of `base` (not null) and iterates it `iterations` times (1..64); throws
  // std::invalid_argument otherwise. The integrator options are the base's at construction:
  // ReturnMap::set_integrator is not virtual, so set them on the base first.
  IteratedReturnMap(std::unique_ptr<ReturnMap> base, int iterations);

  int iterations() const { return iterations_; }
  const ReturnMap& base() const { return *base_; }

  std::string_view model_name() const override { return base_->model_name(); }
  int dim() const override { return base_->dim(); }
  int state_dim() const override { return base_->state_dim(); }
  std::vector<std::string> section_names() const override { return base_->section_names(); }
  std::string section_description() const override;

  StepRecord Evaluate(const SectionVector& z, const StepExtras& extras = {}) const override;
  StepRecord EvaluateWithJacobian(const SectionVector& z, SectionMatrix* DP) const override;
  // One step of the base map (sampling a k-step stride is Walk's business).
  StepRecord SampleStep(const StateVector& x0, double t_offset, double x_offset, double dt,
                        const TrajectorySink& sink) const override {
    return base_->SampleStep(x0, t_offset, x_offset, dt, sink);
  }

  StateVector Embed(const SectionVector& z) const override { return base_->Embed(z); }
  SectionVector Project(const StateVector& x) const override { return base_->Project(x); }
  double ProgressCoordinate(const StateVector& x) const override {
    return base_->ProgressCoordinate(x);
  }
  SectionVector DefaultStart() const override { return base_->DefaultStart(); }
  std::vector<std::string> trajectory_columns() const override {
    return base_->trajectory_columns();
  }

  std::vector<ParameterInfo> parameter_info() const override { return base_->parameter_info(); }
  std::vector<ChoiceInfo> choice_info() const override { return base_->choice_info(); }
  double GetParameter(std::string_view name) const override { return base_->GetParameter(name); }
  void SetParameter(std::string_view name, double value) override {
    base_->SetParameter(name, value);
  }
  void SetParameters(const std::vector<std::pair<std::string, double>>& values,
                     const std::vector<std::pair<std::string, std::string>>& choices) override {
    base_->SetParameters(values, choices);
  }
  std::string GetChoice(std::string_view name) const override { return base_->GetChoice(name); }
  void SetChoice(std::string_view name, std::string_view value) override {
    base_->SetChoice(name, value);
  }

  std::vector<ReferenceGait> ReferenceGaits() const override { return base_->ReferenceGaits(); }
  std::unique_ptr<ReturnMap> Clone() const override;

 private:
  std::unique_ptr<ReturnMap> base_;
  int iterations_;
};

// How many times `map` iterates its model's step map: k for an IteratedReturnMap (nested
// ones multiply), 1 for any other map.
int MapIterations(const ReturnMap& map);

}  // namespace gaitcont
