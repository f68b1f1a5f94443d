// A return map whose parameters move along a straight line between two parameter sets, as
// one parameter of its own: the homotopy parameter lambda, 0 at `from` and 1 at `to`,
//   p(lambda) = p_from + lambda (p_to - p_from)      (every numeric parameter),
// so that continuation in lambda follows a gait from one parameter set to another (the gait
// finder's homotopy). A decorator of the base map, like IteratedReturnMap: everything but the
// parameter "homotopy" is the base's. The line is straight in the parameters themselves: the
// model's constraints between parameters (e.g. R < a + b) are linear or convex in the
// models shipped, so every point of a line between two admitted sets is admitted.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

class HomotopyReturnMap final : public ReturnMap {
 public:
  using Values = std::vector<std::pair<std::string, double>>;
  static constexpr std::string_view kParameter = "homotopy";

  // Takes ownership of `base` (not null); `from` and `to` name parameters of the base (both
  // the same names; the others stay as they are in the base). Sets the base to `from`
  // (lambda = 0). Throws std::invalid_argument for an unknown name or an inadmissible set.
  HomotopyReturnMap(std::unique_ptr<ReturnMap> base, Values from, Values to);

  double lambda() const { return lambda_; }
  // The parameters that differ between the two ends, with their values at `lambda`.
  Values ChangingAt(double lambda) const;
  // "psi = 0.08327, R = 0.2" for ChangingAt(lambda).
  std::string DescribeAt(double lambda) const;
  const ReturnMap& base() const { return *base_; }

  std::string_view model_name() const override { return base_->model_name(); }
  int dim() const override { return base_->dim(); }
  int state_dim() const override { return base_->state_dim(); }
  std::vector<std::string> section_names() const override { return base_->section_names(); }
  std::string section_description() const override { return base_->section_description(); }

  StepRecord Evaluate(const SectionVector& z, const StepExtras& extras = {}) const override {
    return base_->Evaluate(z, extras);
  }
  StepRecord EvaluateWithJacobian(const SectionVector& z, SectionMatrix* DP) const override {
    return base_->EvaluateWithJacobian(z, DP);
  }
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

  // The base's parameters and "homotopy" (0 <= lambda <= 1).
  std::vector<ParameterInfo> parameter_info() const override;
  std::vector<ChoiceInfo> choice_info() const override { return base_->choice_info(); }
  double GetParameter(std::string_view name) const override;
  void SetParameter(std::string_view name, double value) override;
  void SetParameters(const std::vector<std::pair<std::string, double>>& values,
                     const std::vector<std::pair<std::string, std::string>>& choices) override;
  std::string GetChoice(std::string_view name) const override { return base_->GetChoice(name); }
  void SetChoice(std::string_view name, std::string_view value) override {
    base_->SetChoice(name, value);
  }
  std::vector<ReferenceGait> ReferenceGaits() const override { return base_->ReferenceGaits(); }
  std::unique_ptr<ReturnMap> Clone() const override;

 private:
  Values At(double lambda) const;

  std::unique_ptr<ReturnMap> base_;
  Values from_, to_;
  double lambda_ = 0.0;
};

}  // namespace gaitcont
