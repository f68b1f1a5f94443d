#include "gaitcont/model/simplest_walker.h"

#include <fmt/format.h>

#include <numbers>
#include <stdexcept>

namespace gaitcont {

namespace {

[[noreturn]] void Unknown(std::string_view name) {
  throw std::invalid_argument(
      fmt::format("unknown parameter '{}' for model simplest_walker: known are gamma", name));
}

}  // namespace

const std::vector<ParameterInfo>& SimplestWalkerParams::Info() {
  // Default: the slope of Garcia's and Bhounsule's reference gaits (simplest_walker.yaml).
  static const std::vector<ParameterInfo> info = {
      {.name = "gamma",
       .unit = "rad",
       .description = "slope, downhill (nondimensional model, tau = t sqrt(g/l))",
       .default_value = 0.009,
       .lower = -std::numbers::pi / 2,
       .upper = std::numbers::pi / 2,
       .lower_inclusive = false,
       .upper_inclusive = false},
  };
  return info;
}

void SimplestWalkerParams::Validate() const {
  for (const auto& p : Info()) CheckParameter(p, Get(p.name));
}

double SimplestWalkerParams::Get(std::string_view name) const {
  if (name != "gamma") Unknown(name);
  return gamma;
}

void SimplestWalkerParams::Set(std::string_view name, double value) {
  if (name != "gamma") Unknown(name);
  gamma = value;
}

std::string SimplestWalkerParams::GetChoice(std::string_view name) const { Unknown(name); }

void SimplestWalkerParams::SetChoice(std::string_view name, std::string_view) { Unknown(name); }

}  // namespace gaitcont
