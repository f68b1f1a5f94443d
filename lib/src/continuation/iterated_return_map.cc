#include "gaitcont/continuation/iterated_return_map.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gaitcont {

namespace {

// Accumulates step j's record into the stride's record (see the header for the rules).
void Accumulate(const StepRecord& step, StepRecord* stride) {
  stride->duration += step.duration;
  stride->figures.step_length += step.figures.step_length;
  stride->figures.contact_step_length += step.figures.contact_step_length;
  stride->figures.alpha = step.figures.alpha;
  // Energies: the stride loses the sum of the steps' impact losses; keep E- of the last
  // impact and set E+ so that E- - E+ is that sum.
  const double loss = stride->figures.energy_minus - stride->figures.energy_plus +
                      step.figures.energy_minus - step.figures.energy_plus;
  stride->figures.energy_minus = step.figures.energy_minus;
  stride->figures.energy_plus = step.figures.energy_minus - loss;
  stride->figures.weight = step.figures.weight;
  stride->input_work += step.input_work;
  stride->invariant_drift = std::max(stride->invariant_drift, step.invariant_drift);
  stride->min_monitor = std::min(stride->min_monitor, step.min_monitor);
  if (std::abs(step.strike_rate) < std::abs(stride->strike_rate)) {
    stride->strike_rate = step.strike_rate;
  }
  stride->rhs_evaluations += step.rhs_evaluations;
  stride->integration_steps += step.integration_steps;
  stride->x_minus = step.x_minus;
  stride->x_plus = step.x_plus;
  stride->z_next = step.z_next;
}

StepRecord Failed(StepRecord step, int j, int k, const StepRecord& stride) {
  step.message = fmt::format("step {} of {}: {}", j + 1, k, step.message);
  step.z_start = stride.z_start;
  step.duration += stride.duration;
  step.rhs_evaluations += stride.rhs_evaluations;
  step.integration_steps += stride.integration_steps;
  return step;
}

StepRecord StartRecord(const SectionVector& z) {
  StepRecord r;
  r.z_start = z;
  r.z_next = z;
  r.min_monitor = std::numeric_limits<double>::infinity();
  r.strike_rate = std::numeric_limits<double>::infinity();
  r.figures.energy_minus = 0.0;
  r.figures.energy_plus = 0.0;
  return r;
}

}  // namespace

IteratedReturnMap::IteratedReturnMap(std::unique_ptr<ReturnMap> base, int iterations)
    : base_(std::move(base)), iterations_(iterations) {
  if (!base_) throw std::invalid_argument("IteratedReturnMap: base map must not be null");
  if (iterations < 1 || iterations > 64) {
    throw std::invalid_argument(fmt::format(
        "IteratedReturnMap: iterations = {} is out of range: allowed 1..64", iterations));
  }
  integrator_ = base_->integrator();
}

std::string IteratedReturnMap::section_description() const {
  return fmt::format("{} (map iterated {} times)", base_->section_description(), iterations_);
}

StepRecord IteratedReturnMap::Evaluate(const SectionVector& z, const StepExtras& extras) const {
  StepRecord stride = StartRecord(z);
  for (int j = 0; j < iterations_; ++j) {
    const StepRecord step = base_->Evaluate(stride.z_next, extras);
    if (!step.ok()) return Failed(step, j, iterations_, stride);
    if (j == 0) stride.x_start = step.x_start;
    Accumulate(step, &stride);
  }
  return stride;
}

StepRecord IteratedReturnMap::EvaluateWithJacobian(const SectionVector& z,
                                                   SectionMatrix* DP) const {
  StepRecord stride = StartRecord(z);
  const int n = base_->dim();
  SectionMatrix product = SectionMatrix::Identity(n, n), Dj(n, n);
  for (int j = 0; j < iterations_; ++j) {
    const StepRecord step = base_->EvaluateWithJacobian(stride.z_next, &Dj);
    if (!step.ok()) return Failed(step, j, iterations_, stride);
    if (j == 0) stride.x_start = step.x_start;
    Accumulate(step, &stride);
    product = (Dj * product).eval();  // chain rule: D(P^k) = DP(z_{k-1}) ... DP(z_0)
  }
  *DP = product;
  return stride;
}

std::unique_ptr<ReturnMap> IteratedReturnMap::Clone() const {
  auto copy = std::make_unique<IteratedReturnMap>(base_->Clone(), iterations_);
  copy->integrator_ = integrator_;
  return copy;
}

int MapIterations(const ReturnMap& map) {
  if (const auto* it = dynamic_cast<const IteratedReturnMap*>(&map)) {
    return it->iterations() * MapIterations(it->base());
  }
  return 1;
}

}  // namespace gaitcont
