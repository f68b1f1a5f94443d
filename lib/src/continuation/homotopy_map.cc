#include "gaitcont/continuation/homotopy_map.h"

#include <fmt/format.h>

#include <stdexcept>

namespace gaitcont {

HomotopyReturnMap::HomotopyReturnMap(std::unique_ptr<ReturnMap> base, Values from, Values to)
    : base_(std::move(base)), from_(std::move(from)), to_(std::move(to)) {
  if (!base_) throw std::invalid_argument("HomotopyReturnMap: base map must not be null");
  if (from_.size() != to_.size()) {
    throw std::invalid_argument("HomotopyReturnMap: both ends must name the same parameters");
  }
  for (std::size_t i = 0; i < from_.size(); ++i) {
    if (from_[i].first != to_[i].first) {
      throw std::invalid_argument(
          fmt::format("HomotopyReturnMap: parameter {} of one end is '{}', of the other '{}'", i,
                      from_[i].first, to_[i].first));
    }
    (void)base_->GetParameter(from_[i].first);  // throws for an unknown name
  }
  integrator_ = base_->integrator();
  // Both ends must be admitted (then so is the line between them).
  auto probe = base_->Clone();
  probe->SetParameters(to_, {});
  base_->SetParameters(from_, {});
}

HomotopyReturnMap::Values HomotopyReturnMap::At(double lambda) const {
  Values v = from_;
  for (std::size_t i = 0; i < v.size(); ++i) {
    // Exactly the end values at lambda = 0 and 1 (no rounding of p_from + 1 (p_to - p_from)).
    const double a = from_[i].second, b = to_[i].second;
    v[i].second = lambda == 1.0 ? b : a + lambda * (b - a);
  }
  return v;
}

HomotopyReturnMap::Values HomotopyReturnMap::ChangingAt(double lambda) const {
  Values all = At(lambda), out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (from_[i].second != to_[i].second) out.push_back(all[i]);
  }
  return out;
}

std::string HomotopyReturnMap::DescribeAt(double lambda) const {
  std::string out;
  for (const auto& [name, value] : ChangingAt(lambda)) {
    out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", name, fmt::format("{:.7g}", value));
  }
  return out.empty() ? "the reference parameters" : out;
}

std::vector<ParameterInfo> HomotopyReturnMap::parameter_info() const {
  std::vector<ParameterInfo> info = base_->parameter_info();
  info.push_back({std::string(kParameter), "-",
                  "homotopy parameter: 0 at the start set, 1 at the target set", 0.0, 0.0, 1.0,
                  true, true, false});
  return info;
}

double HomotopyReturnMap::GetParameter(std::string_view name) const {
  return name == kParameter ? lambda_ : base_->GetParameter(name);
}

void HomotopyReturnMap::SetParameter(std::string_view name, double value) {
  if (name != kParameter) {
    base_->SetParameter(name, value);
    return;
  }
  if (!(value >= 0.0 && value <= 1.0)) {
    throw std::invalid_argument(
        fmt::format("parameter homotopy = {} is out of range: allowed 0 <= homotopy <= 1", value));
  }
  base_->SetParameters(At(value), {});
  lambda_ = value;
}

void HomotopyReturnMap::SetParameters(
    const std::vector<std::pair<std::string, double>>& values,
    const std::vector<std::pair<std::string, std::string>>& choices) {
  std::vector<std::pair<std::string, double>> rest;
  double lambda = lambda_;
  bool has_lambda = false;
  for (const auto& [name, value] : values) {
    if (name == kParameter) {
      if (!(value >= 0.0 && value <= 1.0)) {
        throw std::invalid_argument(fmt::format(
            "parameter homotopy = {} is out of range: allowed 0 <= homotopy <= 1", value));
      }
      lambda = value;
      has_lambda = true;
    } else {
      rest.emplace_back(name, value);
    }
  }
  if (has_lambda) {
    Values line = At(lambda);
    rest.insert(rest.begin(), line.begin(), line.end());
  }
  base_->SetParameters(rest, choices);
  lambda_ = lambda;
}

std::unique_ptr<ReturnMap> HomotopyReturnMap::Clone() const {
  auto copy = std::make_unique<HomotopyReturnMap>(base_->Clone(), from_, to_);
  copy->SetParameter(kParameter, lambda_);
  copy->integrator_ = integrator_;
  return copy;
}

}  // namespace gaitcont
