#include "gaitcont/analysis/disturbance.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdexcept>

namespace gaitcont {

Disturbance ParseDisturbance(const ReturnMap& map, std::string_view text, std::string_view field) {
  const std::vector<std::string> names = map.section_names();
  Disturbance d;
  d.name = std::string(text);
  if (text == "floor") {
    if (!map.has_floor_height()) {
      throw std::invalid_argument(fmt::format(
          "{}: 'floor' is not available for model {} (it declares no floor-height hook, "
          "SwingFootHeight); allowed: push:NAME with NAME one of {}",
          field, map.model_name(), fmt::join(names, ", ")));
    }
    d.kind = Disturbance::Kind::kFloor;
    return d;
  }
  if (text.starts_with("push:")) {
    const std::string_view name = text.substr(5);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) {
        d.kind = Disturbance::Kind::kPush;
        d.coordinate = static_cast<int>(i);
        return d;
      }
    }
  }
  throw std::invalid_argument(
      fmt::format("{}: '{}' is not allowed: floor{} or push:NAME with NAME one of {}", field, text,
                  map.has_floor_height() ? "" : " (not for this model)", fmt::join(names, ", ")));
}

std::string_view ToString(Indicator indicator) {
  switch (indicator) {
    case Indicator::kStepTime:
      return "step_time";
    case Indicator::kStepLength:
      return "step_length";
    case Indicator::kSpeed:
      return "speed";
  }
  return "?";
}

Indicator IndicatorFromString(std::string_view text, std::string_view field) {
  for (Indicator i : {Indicator::kStepTime, Indicator::kStepLength, Indicator::kSpeed}) {
    if (ToString(i) == text) return i;
  }
  throw std::invalid_argument(
      fmt::format("{}: '{}' is not allowed: one of step_time, step_length, speed", field, text));
}

double IndicatorValue(Indicator indicator, const StepRecord& step) {
  switch (indicator) {
    case Indicator::kStepTime:
      return step.duration;
    case Indicator::kStepLength:
      return step.figures.step_length;
    case Indicator::kSpeed:
      return step.speed();
  }
  return 0.0;
}

std::vector<StepRecord> DisturbedWalk(const ReturnMap& map, const SectionVector& z_star,
                                      const Disturbance& d, double amplitude, int steps) {
  if (steps < 1 || steps > 1000000) {
    throw std::invalid_argument(
        fmt::format("steps = {} is out of range: allowed 1 <= steps <= 1000000", steps));
  }
  std::vector<StepRecord> out;
  out.reserve(static_cast<std::size_t>(steps));
  StepRecord r;
  if (d.kind == Disturbance::Kind::kFloor) {
    r = map.EvaluateFromState(map.Embed(z_star), amplitude, nullptr, nullptr);
    out.push_back(r);
    if (!r.ok() || steps == 1) return out;
    r = map.EvaluateFromState(r.x_plus, 0.0, nullptr, nullptr);
  } else {
    SectionVector z = z_star;
    z[d.coordinate] += amplitude;
    r = map.Evaluate(z);
  }
  out.push_back(r);
  while (r.ok() && static_cast<int>(out.size()) < steps) {
    r = map.Evaluate(r.z_next);
    out.push_back(r);
  }
  return out;
}

}  // namespace gaitcont
