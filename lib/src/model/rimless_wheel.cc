#include "gaitcont/model/rimless_wheel.h"

#include <fmt/format.h>

#include <limits>
#include <numbers>
#include <stdexcept>

namespace gaitcont {

namespace {

double RimlessWheelParams::*FieldOf(std::string_view name) {
  if (name == "l") return &RimlessWheelParams::l;
  if (name == "alpha") return &RimlessWheelParams::alpha;
  if (name == "gamma") return &RimlessWheelParams::gamma;
  if (name == "g") return &RimlessWheelParams::g;
  if (name == "r") return &RimlessWheelParams::r;
  return nullptr;
}

std::string KnownNames() {
  std::string out;
  for (const auto& p : RimlessWheelParams::Info()) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

[[noreturn]] void Unknown(std::string_view name) {
  throw std::invalid_argument(fmt::format(
      "unknown parameter '{}' for model rimless_wheel: known are {}", name, KnownNames()));
}

}  // namespace

const std::vector<ParameterInfo>& RimlessWheelParams::Info() {
  // Defaults: Tedrake's phase-portrait figure (rimless_wheel.yaml, tedrake_example_gamma_008).
  static const std::vector<ParameterInfo> info = {
      {.name = "l",
       .unit = "m",
       .description = "spoke length",
       .default_value = 1.0,
       .lower = 0.0,
       .lower_inclusive = false},
      {.name = "alpha",
       .unit = "rad",
       .description = "half inter-spoke angle pi/n (0 < alpha < pi/4 when r = 0)",
       .default_value = std::numbers::pi / 8,
       .lower = 0.0,
       .upper = std::numbers::pi / 2,
       .lower_inclusive = false,
       .upper_inclusive = false},
      {.name = "gamma",
       .unit = "rad",
       .description = "slope, downhill towards +x",
       .default_value = 0.08,
       .lower = -std::numbers::pi / 2,
       .upper = std::numbers::pi / 2,
       .lower_inclusive = false,
       .upper_inclusive = false},
      {.name = "g",
       .unit = "m/s^2",
       .description = "gravitational acceleration",
       .default_value = 9.8,
       .lower = 0.0,
       .lower_inclusive = false},
      {.name = "r",
       .unit = "m",
       .description = "hub radius of gyration, I = m r^2 (0: point mass at the hub)",
       .default_value = 0.0,
       .lower = 0.0,
       .required = false},
  };
  return info;
}

void RimlessWheelParams::Validate() const {
  for (const auto& p : Info()) CheckParameter(p, Get(p.name));
  // The transfer of support must leave the wheel rolling forward, eta > 0 (Tedrake's
  // cos 2alpha > 0 for a point mass).
  if (!(r * r + l * l * std::cos(2 * alpha) > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "parameter alpha = {} is out of range: allowed 0 < alpha < pi/4 when r = 0, in general "
        "r^2 + l^2 cos(2 alpha) > 0 (here {} with l = {}, r = {})",
        FormatDouble(alpha), FormatDouble(r * r + l * l * std::cos(2 * alpha)), FormatDouble(l),
        FormatDouble(r)));
  }
}

double RimlessWheelParams::Get(std::string_view name) const {
  auto field = FieldOf(name);
  if (field == nullptr) Unknown(name);
  return this->*field;
}

void RimlessWheelParams::Set(std::string_view name, double value) {
  auto field = FieldOf(name);
  if (field == nullptr) Unknown(name);
  this->*field = value;
}

std::string RimlessWheelParams::GetChoice(std::string_view name) const { Unknown(name); }

void RimlessWheelParams::SetChoice(std::string_view name, std::string_view) { Unknown(name); }

}  // namespace gaitcont
