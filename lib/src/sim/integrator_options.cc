#include "gaitcont/sim/integrator_options.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace gaitcont {

std::string_view ToString(IntegrationMethod method) {
  switch (method) {
    case IntegrationMethod::kDop853:
      return "dop853";
    case IntegrationMethod::kDopri5:
      return "dopri5";
  }
  return "unknown";
}

IntegrationMethod IntegrationMethodFromString(std::string_view name) {
  if (name == "dop853") return IntegrationMethod::kDop853;
  if (name == "dopri5") return IntegrationMethod::kDopri5;
  throw std::invalid_argument(
      fmt::format("integration method '{}' is not allowed: one of dop853, dopri5", name));
}

bool IntegratorOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string msg) {
    if (why != nullptr) *why = std::move(msg);
    return false;
  };
  if (!(std::isfinite(rtol) && rtol >= 1e-15 && rtol <= 1e-2))
    return fail(fmt::format("rtol = {} is out of range: allowed 1e-15 <= rtol <= 1e-2", rtol));
  if (!(std::isfinite(atol) && atol >= 1e-16 && atol <= 1e-2))
    return fail(fmt::format("atol = {} is out of range: allowed 1e-16 <= atol <= 1e-2", atol));
  if (!(std::isfinite(max_time) && max_time > 0))
    return fail(fmt::format("max_time = {} is out of range: allowed max_time > 0", max_time));
  if (!(std::isfinite(event_time_tolerance) && event_time_tolerance > 0))
    return fail(fmt::format("event_time_tolerance = {} is out of range: allowed > 0",
                            event_time_tolerance));
  return true;
}

}  // namespace gaitcont
