#include "gaitcont/model/torso_biped_params.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gaitcont {

namespace {

double TorsoBipedParams::*FieldOf(std::string_view name) {
  if (name == "m") return &TorsoBipedParams::m;
  if (name == "m_T") return &TorsoBipedParams::m_T;
  if (name == "I") return &TorsoBipedParams::I;
  if (name == "I_T") return &TorsoBipedParams::I_T;
  if (name == "a") return &TorsoBipedParams::a;
  if (name == "b") return &TorsoBipedParams::b;
  if (name == "l_T") return &TorsoBipedParams::l_T;
  if (name == "R") return &TorsoBipedParams::R;
  if (name == "psi") return &TorsoBipedParams::psi;
  if (name == "phi") return &TorsoBipedParams::phi;
  if (name == "g") return &TorsoBipedParams::g;
  if (name == "gamma") return &TorsoBipedParams::gamma;
  return nullptr;
}

std::string KnownNames() {
  std::string out;
  for (const auto& p : TorsoBipedParams::Info()) {
    out += (out.empty() ? "" : ", ") + p.name;
  }
  return out + ", control";
}

}  // namespace

std::string_view ToString(Control control) {
  switch (control) {
    case Control::kUvpdw:
      return "uvpdw";
    case Control::kUvpdwU2:
      return "uvpdw_u2";
    case Control::kPassive:
      return "passive";
  }
  return "unknown";
}

Control ControlFromString(std::string_view name) {
  if (name == "uvpdw") return Control::kUvpdw;
  if (name == "uvpdw_u2") return Control::kUvpdwU2;
  if (name == "passive") return Control::kPassive;
  throw std::invalid_argument(fmt::format(
      "parameter control = '{}' is not allowed: one of uvpdw, uvpdw_u2, passive", name));
}

const std::vector<ParameterInfo>& TorsoBipedParams::Info() {
  static const std::vector<ParameterInfo> info = {
      {.name = "m",
       .unit = "kg",
       .description = "leg mass",
       .default_value = 5.0,
       .lower = 0.0,
       .lower_inclusive = false},
      {.name = "m_T",
       .unit = "kg",
       .description = "torso mass",
       .default_value = 5.0,
       .lower = 0.0},
      {.name = "I",
       .unit = "kg m^2",
       .description = "leg inertia about the leg's own CoM",
       .default_value = 0.001,
       .lower = 0.0},
      {.name = "I_T",
       .unit = "kg m^2",
       .description = "torso inertia about its CoM",
       .default_value = 0.001,
       .lower = 0.0},
      {.name = "a",
       .unit = "m",
       .description = "foot tip to leg CoM",
       .default_value = 0.5,
       .lower = 0.0,
       .lower_inclusive = false},
      {.name = "b",
       .unit = "m",
       .description = "leg CoM to hip",
       .default_value = 0.5,
       .lower = 0.0,
       .lower_inclusive = false},
      {.name = "l_T",
       .unit = "m",
       .description = "hip to torso CoM",
       .default_value = 0.3,
       .lower = 0.0},
      {.name = "R",
       .unit = "m",
       .description = "foot radius (0 <= R < l = a + b)",
       .default_value = 0.3,
       .lower = 0.0,
       .upper_inclusive = false},
      {.name = "psi",
       .unit = "rad",
       .description = "torso offset angle of the BHM, Eq. (3)",
       .default_value = 0.0,
       .lower = -std::numbers::pi / 2,
       .upper = std::numbers::pi / 2,
       .lower_inclusive = false,
       .upper_inclusive = false},
      {.name = "phi",
       .unit = "rad",
       .description = "virtual slope of UVPDW, Eq. (41)",
       .default_value = 0.01,
       .lower = 0.0,
       .upper = std::numbers::pi / 2,
       .upper_inclusive = false},
      {.name = "g",
       .unit = "m/s^2",
       .description = "gravitational acceleration",
       .default_value = 9.81,
       .lower = 0.0,
       .lower_inclusive = false},
      {.name = "gamma",
       .unit = "rad",
       .description = "ground slope, downhill towards +x (0: level)",
       .default_value = 0.0,
       .lower = -std::numbers::pi / 2,
       .upper = std::numbers::pi / 2,
       .lower_inclusive = false,
       .upper_inclusive = false,
       .required = false},
  };
  return info;
}

const ChoiceInfo& TorsoBipedParams::ControlInfo() {
  static const ChoiceInfo info = {
      "control",
      "hip torque law: uvpdw (Eq. 42), uvpdw_u2 (Eq. 43) or passive (u = 0)",
      {"uvpdw", "uvpdw_u2", "passive"}};
  return info;
}

void TorsoBipedParams::Validate() const {
  for (const auto& p : Info()) CheckParameter(p, Get(p.name));
  if (!(R < l())) {
    throw std::invalid_argument(
        fmt::format("parameter R = {} is out of range: allowed 0 <= R < l = a + "
                    "b = {}",
                    FormatDouble(R), FormatDouble(l())));
  }
  // The reduced mass matrix M# must be positive definite (checked at the model's
  // construction, where the equations live); every admitted set above makes it so
  // because m > 0 and a, b > 0 give the two legs kinetic energy in both angles.
}

namespace {

// A number asked for by the name of the choice.
void RefuseTheChoice(std::string_view name) {
  if (name == "control") {
    throw std::invalid_argument(
        "parameter 'control' is a choice (uvpdw, uvpdw_u2 or passive), not a number: it is "
        "set by name (--set control=passive) and cannot be continued, scanned or optimised");
  }
}

}  // namespace

double TorsoBipedParams::Get(std::string_view name) const {
  auto field = FieldOf(name);
  if (field == nullptr) {
    RefuseTheChoice(name);
    throw std::invalid_argument(fmt::format(
        "unknown parameter '{}' for model torso_biped: known are {}", name, KnownNames()));
  }
  return this->*field;
}

void TorsoBipedParams::Set(std::string_view name, double value) {
  auto field = FieldOf(name);
  if (field == nullptr) {
    RefuseTheChoice(name);
    throw std::invalid_argument(fmt::format(
        "unknown parameter '{}' for model torso_biped: known are {}", name, KnownNames()));
  }
  this->*field = value;
}

std::string TorsoBipedParams::GetChoice(std::string_view name) const {
  if (name != "control") {
    throw std::invalid_argument(fmt::format(
        "unknown parameter '{}' for model torso_biped: known are {}", name, KnownNames()));
  }
  return std::string(ToString(control));
}

void TorsoBipedParams::SetChoice(std::string_view name, std::string_view value) {
  if (name != "control") {
    throw std::invalid_argument(fmt::format(
        "unknown parameter '{}' for model torso_biped: known are {}", name, KnownNames()));
  }
  control = ControlFromString(value);
}

}  // namespace gaitcont
