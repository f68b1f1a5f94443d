// The options of a continuation: the method's names, the default start solver, and the
// checks of the options by themselves (ContinuationOptions::IsValid) and against a map
// (CheckAgainstMap, before any branch starts).
#include "gaitcont/continuation/branch.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "continuer.h"

namespace gaitcont {

std::string_view ToString(ContinuationMethod method) {
  return method == ContinuationMethod::kPseudoArclength ? "arclength" : "natural";
}

ContinuationMethod ContinuationMethodFromString(std::string_view name) {
  if (name == "arclength") return ContinuationMethod::kPseudoArclength;
  if (name == "natural") return ContinuationMethod::kNaturalParameter;
  throw std::invalid_argument(
      fmt::format("continuation method '{}' is not allowed: one of arclength, natural", name));
}

FixedPointOptions ContinuationOptions::DefaultStartSolver() {
  FixedPointOptions o;
  o.jacobian = JacobianMethod::kExact;
  return o;
}

bool ContinuationOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (parameter.empty()) return fail("parameter must name one of the model's parameters");
  if (!std::isfinite(from)) return fail(fmt::format("from = {} must be finite", from));
  if (!std::isfinite(to)) return fail(fmt::format("to = {} must be finite", to));
  if (from == to) return fail(fmt::format("from = to = {}: the interval must not be empty", from));
  const double lo = std::min(from, to), hi = std::max(from, to);
  if (!std::isnan(start) && !(start >= lo && start <= hi)) {
    return fail(fmt::format("start = {} is out of range: allowed {} <= start <= {} (or NaN)",
                            FormatDouble(start), FormatDouble(lo), FormatDouble(hi)));
  }
  if (!finite_nonneg(initial_step))
    return fail(fmt::format("initial_step = {} is out of range: allowed >= 0", initial_step));
  if (!finite_nonneg(max_step))
    return fail(fmt::format("max_step = {} is out of range: allowed >= 0", max_step));
  if (!finite_nonneg(min_step))
    return fail(fmt::format("min_step = {} is out of range: allowed >= 0", min_step));
  const double range = hi - lo;
  const double hmax = max_step > 0 ? max_step : range / 20;
  const double h0 = initial_step > 0 ? initial_step : std::min(range / 50, hmax);
  const double hmin = min_step > 0 ? min_step : 1e-9 * range;
  if (!(hmin <= h0 && h0 <= hmax)) {
    return fail(
        fmt::format("steps must satisfy min_step <= initial_step <= max_step: got {} <= {} <= {}",
                    FormatDouble(hmin), FormatDouble(h0), FormatDouble(hmax)));
  }
  if (!finite_nonneg(parameter_scale))
    return fail(fmt::format("parameter_scale = {} is out of range: allowed >= 0 (0: automatic)",
                            parameter_scale));
  if (max_points < 1 || max_points > 10000000)
    return fail(fmt::format("max_points = {} is out of range: allowed 1..10000000", max_points));
  if (max_corrector_iterations < 1 || max_corrector_iterations > 100)
    return fail(fmt::format("max_corrector_iterations = {} is out of range: allowed 1..100",
                            max_corrector_iterations));
  if (!(residual_tolerance > 0 && std::isfinite(residual_tolerance)))
    return fail(
        fmt::format("residual_tolerance = {} is out of range: allowed > 0", residual_tolerance));
  if (!(max_turn > 0 && max_turn <= M_PI / 2))
    return fail(
        fmt::format("max_turn = {} is out of range: allowed 0 < max_turn <= pi/2", max_turn));
  if (!(event_tolerance > 0 && std::isfinite(event_tolerance)))
    return fail(fmt::format("event_tolerance = {} is out of range: allowed > 0", event_tolerance));
  if (!(end_tolerance >= 0 && std::isfinite(end_tolerance)))
    return fail(fmt::format("end_tolerance = {} is out of range: allowed >= 0 (0: event_tolerance)",
                            end_tolerance));
  if (!(fd_relative_step >= 0 && fd_relative_step < 0.1))
    return fail(fmt::format("fd_relative_step = {} is out of range: allowed 0 <= h < 0.1",
                            fd_relative_step));
  if (!(switch_offset > 0 && switch_offset < 1))
    return fail(
        fmt::format("switch_offset = {} is out of range: allowed 0 < offset < 1", switch_offset));
  std::string inner;
  if (!start_solver.IsValid(&inner)) return fail("start_solver: " + inner);
  return true;
}

namespace internal {

void CheckAgainstMap(const ReturnMap& map, const ContinuationOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("continuation options: " + why);
  const ParameterInfo* info = nullptr;
  const auto infos = map.parameter_info();
  std::string known;
  for (const auto& i : infos) {
    known += (known.empty() ? "" : ", ") + i.name;
    if (i.name == o.parameter) info = &i;
  }
  if (info == nullptr) {
    throw std::invalid_argument(
        fmt::format("continuation parameter '{}' is not a parameter of model {}: one of {}",
                    o.parameter, map.model_name(), known));
  }
  for (auto [field, v] : {std::pair<const char*, double>{"from", o.from}, {"to", o.to}}) {
    if (!info->Admits(v)) {
      throw std::invalid_argument(fmt::format("continuation {}: {} = {} is out of range: {}", field,
                                              o.parameter, FormatDouble(v), info->RangeText()));
    }
  }
  if (o.start_solver.initial_guess && o.start_solver.initial_guess->size() != map.dim()) {
    throw std::invalid_argument(
        fmt::format("continuation start_solver.initial_guess has {} entries; model {} needs {}",
                    o.start_solver.initial_guess->size(), map.model_name(), map.dim()));
  }
}

}  // namespace internal

}  // namespace gaitcont
