#include "gaitcont/model/parameter.h"

#include <fmt/format.h>

#include <numbers>
#include <stdexcept>

namespace gaitcont {

namespace {

std::string Bound(double v) {
  // Ranges are written with the symbolic bounds users know.
  if (std::abs(v - std::numbers::pi / 2) < 1e-15) return "pi/2";
  if (std::abs(v + std::numbers::pi / 2) < 1e-15) return "-pi/2";
  return FormatDouble(v);
}

}  // namespace

std::string ParameterInfo::RangeText() const {
  const bool has_lower = std::isfinite(lower);
  const bool has_upper = std::isfinite(upper);
  const char* lo_op = lower_inclusive ? "<=" : "<";
  const char* hi_op = upper_inclusive ? "<=" : "<";
  if (has_lower && has_upper) {
    if (lower == -upper && !lower_inclusive && !upper_inclusive) {
      return fmt::format("|{}| < {}", name, Bound(upper));
    }
    return fmt::format("{} {} {} {} {}", Bound(lower), lo_op, name, hi_op, Bound(upper));
  }
  if (has_lower) {
    return fmt::format("{} {} {}", name, lower_inclusive ? ">=" : ">", Bound(lower));
  }
  if (has_upper) return fmt::format("{} {} {}", name, hi_op, Bound(upper));
  return fmt::format("{} finite", name);
}

bool ParameterInfo::Admits(double value) const {
  if (!std::isfinite(value)) return false;
  if (lower_inclusive ? value < lower : value <= lower) return false;
  if (upper_inclusive ? value > upper : value >= upper) return false;
  return true;
}

void CheckParameter(const ParameterInfo& info, double value) {
  if (!info.Admits(value)) {
    throw std::invalid_argument(fmt::format("parameter {} = {} is out of range: allowed {}{}",
                                            info.name, FormatDouble(value), info.RangeText(),
                                            ", finite"));
  }
}

std::string FormatDouble(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

}  // namespace gaitcont
