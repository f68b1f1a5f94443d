// The reports of a gait optimisation (optimize/gait_optimizer.h): the brief line, the full
// report with the objective, the bounds with their units, the optimum (marked where it lies on
// a bound) and how the counts of points, gait solves and map evaluations add up.
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "gait_optimizer_text.h"
#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont {

namespace internal {

std::string ObjectiveTitle(GaitObjective objective) {
  switch (objective) {
    case GaitObjective::kSpeed:
      return "fastest stable gait";
    case GaitObjective::kStabilityMargin:
      return "most stable gait";
    case GaitObjective::kSpecificResistance:
      return "least specific resistance at a target speed";
  }
  return "";
}

std::string PointText(const std::vector<OptimizationVariable>& vars, const std::vector<double>& x) {
  std::string s;
  for (std::size_t i = 0; i < vars.size() && i < x.size(); ++i) {
    s += fmt::format("{}{} = {:.10g}", i > 0 ? ", " : "", vars[i].name, x[i]);
  }
  return s;
}

std::string MultipliersLine(const GaitResult& g) {
  const FloquetResult* f = g.floquet();
  if (f == nullptr || !f->ok) return "(not available)";
  std::string s;
  for (const auto& m : f->multipliers) {
    s += (s.empty() ? "" : ", ") +
         (m.im == 0.0 ? fmt::format("{:+.6f}", m.re) : fmt::format("{:+.6f}{:+.6f}i", m.re, m.im));
  }
  return s;
}

}  // namespace internal

using internal::MultipliersLine;
using internal::ObjectiveTitle;
using internal::PointText;

std::vector<std::string> GaitOptimizationSummary::OnBounds() const {
  std::vector<std::string> out;
  if (!feasible_found) return out;
  for (std::size_t i = 0; i < variables.size() && i < optimum.size(); ++i) {
    const auto& v = variables[i];
    const double tol = 1e-6 * (v.upper - v.lower);
    const std::string unit = i < units.size() && !units[i].empty() ? " " + units[i] : "";
    if (optimum[i] - v.lower <= tol) {
      out.push_back(
          fmt::format("{} = {}{} is on its lower bound", v.name, FormatDouble(optimum[i]), unit));
    } else if (v.upper - optimum[i] <= tol) {
      out.push_back(
          fmt::format("{} = {}{} is on its upper bound", v.name, FormatDouble(optimum[i]), unit));
    }
  }
  return out;
}

std::string GaitOptimizationSummary::BriefReport() const {
  if (!feasible_found) {
    return fmt::format("optimize {}: {} after {} evaluations ({:.3f} s): {}",
                       ToString(optimizer.algorithm), ToString(termination), optimizer.evaluations,
                       seconds, message);
  }
  const std::string value =
      objective == GaitObjective::kSpeed
          ? fmt::format("v = {:.9f} m/s", speed)
          : fmt::format("{} = {:.9f}, v = {:.9f} m/s", ToString(objective), objective_value, speed);
  return fmt::format("optimize {}: {} at {} ({} evaluations, {:.3f} s, {})",
                     ToString(optimizer.algorithm), value, PointText(variables, optimum),
                     optimizer.evaluations, seconds, ToString(termination));
}

std::string GaitOptimizationSummary::FullReport() const {
  std::string out =
      fmt::format("gaitcont optimize — {} of model {}\n\n", ObjectiveTitle(objective), model);
  auto unit_of = [this](std::size_t i) {
    return i < units.size() && !units[i].empty() ? " " + units[i] : std::string();
  };
  const std::string monitor_unit_text = monitor_unit.empty() ? "" : " " + monitor_unit;
  out += "Variables and bounds\n";
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const auto& v = variables[i];
    out += fmt::format("  {:<6} in [{}, {}]{}\n", v.name, FormatDouble(v.lower),
                       FormatDouble(v.upper), unit_of(i));
  }
  out += fmt::format("Objective\n  {}", ObjectiveTitle(objective));
  switch (objective) {
    case GaitObjective::kSpeed:
      out += ": maximise the walking speed v\n";
      break;
    case GaitObjective::kStabilityMargin:
      out += ": maximise 1 - max |multiplier|\n";
      break;
    case GaitObjective::kSpecificResistance:
      out += fmt::format(": minimise the specific resistance at |v - {}| <= {} m/s\n",
                         FormatDouble(target_speed), FormatDouble(speed_tolerance));
      break;
  }
  out += fmt::format("Constraints\n  a period-1 gait exists, max |multiplier| <= 1 - margin = {}",
                     FormatDouble(1.0 - margin));
  if (std::isfinite(min_monitor)) {
    out += fmt::format(", min {} >= {}{}", monitor_symbol, FormatDouble(min_monitor),
                       monitor_unit_text);
  }
  out += "\n";
  for (const auto& n : notes) out += "Note: " + n + "\n";

  out += "\nStart\n";
  out += fmt::format("  {}\n", PointText(variables, start));
  if (start_gait.converged) {
    out += fmt::format("  speed {:.9f} m/s, max |multiplier| {:.6f}, min {} {:.6f}{}\n",
                       start_gait.figures.speed, start_gait.max_multiplier_abs(), monitor_symbol,
                       start_gait.figures.monitor_min, start_feasible ? "" : " (infeasible)");
  } else {
    out += "  no gait: " + start_gait.fixed_point.message + "\n";
  }

  out += "\nOptimum\n";
  if (feasible_found) {
    const std::vector<std::string> on = OnBounds();
    for (std::size_t i = 0; i < variables.size(); ++i) {
      std::string mark;
      for (const auto& b : on) {
        if (b.rfind(variables[i].name + " = ", 0) == 0) {
          mark = b.find("lower") != std::string::npos ? "  (on the lower bound)"
                                                      : "  (on the upper bound)";
        }
      }
      out +=
          fmt::format("  {:<6} = {:+.9f}{}{}\n", variables[i].name, optimum[i], unit_of(i), mark);
    }
    const GaitFigures& f = gait.figures;
    out += fmt::format("  speed v               = {:.9f} m/s\n", f.speed);
    if (start_gait.converged) {
      out += fmt::format("  gain over the start   = {:+.9f} m/s ({:+.2f} %)\n", gain(),
                         100.0 * gain() / start_gait.figures.speed);
    }
    out += fmt::format("  period T              = {:.9f} s\n", f.period);
    out += fmt::format("  step length dX_g      = {:.9f} m\n", f.step_length);
    out += fmt::format("  specific resistance   = {:.9f}\n", f.specific_resistance);
    out += fmt::format("  {:<21} = {:.9f}{}\n", "min " + monitor_symbol, f.monitor_min,
                       monitor_unit_text);
    out += fmt::format("  max |multiplier|      = {:.9f}\n", gait.max_multiplier_abs());
    out += fmt::format("  stability margin      = {:.9f} (1 - max |multiplier|)\n",
                       1.0 - gait.max_multiplier_abs());
    out += fmt::format("  multipliers           = {}\n", MultipliersLine(gait));
    std::string z;
    for (int i = 0; i < gait.fixed_point.z.size(); ++i) {
      z += fmt::format("{}{:+.12f}", i > 0 ? ", " : "", gait.fixed_point.z[i]);
    }
    out += fmt::format("  fixed point z*        = ({})\n", z);
  } else {
    out += "  none: no evaluated point had a gait meeting every constraint\n";
  }

  out += "\n" + optimizer.FullReport();
  // How the counts add up: every parameter set solved is the start, an evaluation of NLopt's
  // (the first may be the start itself) or the optimum solved again.
  const long again = points_solved - 1 - (optimizer.evaluations - start_reused);
  out += fmt::format("  points solved {} = 1 start + {} evaluations{}{}\n", points_solved,
                     optimizer.evaluations,
                     start_reused > 0 ? " - 1 (the first evaluation was the start)" : "",
                     again > 0 ? fmt::format(" + {} (the optimum solved again)", again) : "");
  out += fmt::format(
      "  of them       {} inadmissible (the model refused the parameters, nothing solved), {} "
      "with a gait solve\n",
      inadmissible_points, points_solved - inadmissible_points);
  out += fmt::format(
      "  gait solves   {} = {} warm-started from a nearby fixed point ({} of them failed) + {} "
      "by walking from the default start (when no fixed point was cached, or the warm start "
      "failed or was infeasible)\n",
      gait_solves, warm_starts, warm_start_failures, cold_starts);
  out += fmt::format("  map evaluations {} (all gait solves, their figures and multipliers)\n",
                     map_evaluations);
  out += fmt::format("\nVerdict: {}\n", message);
  return out;
}

}  // namespace gaitcont
