// The JSON form of a gait optimisation and `gaitcont optimize --json` (io/json.h).
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "gaitcont/io/json.h"
#include "gaitcont/version.h"

namespace gaitcont {

namespace {

// {name: value} of a point of the search, in the order of the variables.
OrderedJson PointJson(const std::vector<OptimizationVariable>& vars, const std::vector<double>& x) {
  OrderedJson j = OrderedJson::object();
  for (std::size_t i = 0; i < vars.size() && i < x.size(); ++i) j[vars[i].name] = JsonNumber(x[i]);
  return j;
}

bool HasMultipliers(const GaitResult& g) {
  const FloquetResult* f = g.floquet();
  return g.converged && f != nullptr && f->ok;
}

}  // namespace

void to_json(OrderedJson& j, const OptimizerPhase& p) {
  j = {{"name", p.name},
       {"nlopt_algorithm", p.nlopt_algorithm},
       {"nlopt_result", p.nlopt_result},
       {"evaluations", p.evaluations}};
}

void to_json(OrderedJson& j, const GaitOptimizationSummary& s) {
  j = OrderedJson::object();
  j["model"] = s.model;
  j["objective"] = std::string(ToString(s.objective));
  if (s.objective == GaitObjective::kSpecificResistance) {
    j["target_speed"] = JsonNumber(s.target_speed);
    j["speed_tolerance"] = JsonNumber(s.speed_tolerance);
  }
  OrderedJson vars = OrderedJson::array();
  OrderedJson bounds = OrderedJson::object();
  for (const auto& v : s.variables) {
    vars.push_back(v.name);
    bounds[v.name] = OrderedJson::array({JsonNumber(v.lower), JsonNumber(v.upper)});
  }
  j["vars"] = std::move(vars);
  j["bounds"] = std::move(bounds);
  OrderedJson units = OrderedJson::object();
  for (std::size_t i = 0; i < s.variables.size() && i < s.units.size(); ++i) {
    units[s.variables[i].name] = s.units[i];
  }
  j["units"] = std::move(units);
  j["algorithm"] = std::string(ToString(s.optimizer.algorithm));
  j["seed"] = s.seed;
  j["margin"] = JsonNumber(s.margin);
  j["min_monitor"] = JsonNumber(s.min_monitor);
  j["usable"] = s.IsSolutionUsable();
  j["termination"] = std::string(ToString(s.termination));
  j["message"] = s.message;

  // The optimum's figures, null when no feasible gait was found.
  const bool ok = s.feasible_found && s.gait.converged;
  const bool have = ok && HasMultipliers(s.gait);
  auto if_ok = [ok](double v) { return ok ? JsonNumber(v) : OrderedJson(nullptr); };
  j["optimum"] = ok ? PointJson(s.variables, s.optimum) : OrderedJson(nullptr);
  j["objective_value"] = if_ok(s.objective_value);
  j["on_bounds"] = s.OnBounds();
  j["speed"] = if_ok(s.gait.figures.speed);
  j["max_multiplier_abs"] = have ? JsonNumber(s.gait.max_multiplier_abs()) : OrderedJson(nullptr);
  j["stable"] = have ? OrderedJson(s.gait.stable()) : OrderedJson(nullptr);  // as a gait's
  j["multipliers"] = have ? OrderedJson(*s.gait.floquet()) : OrderedJson::array();
  j["monitor_min"] = if_ok(s.gait.figures.monitor_min);
  j["period"] = if_ok(s.gait.figures.period);
  j["step_length"] = if_ok(s.gait.figures.step_length);
  j["specific_resistance"] = if_ok(s.gait.figures.specific_resistance);
  j["fixed_point"] = ok ? JsonArray(s.gait.fixed_point.z) : OrderedJson(nullptr);

  j["start"] = PointJson(s.variables, s.start);
  j["start_clamped"] = s.start_clamped;
  j["start_converged"] = s.start_gait.converged;
  j["start_feasible"] = s.start_feasible;
  j["start_speed"] =
      s.start_gait.converged ? JsonNumber(s.start_gait.figures.speed) : OrderedJson(nullptr);
  j["start_max_multiplier_abs"] = HasMultipliers(s.start_gait)
                                      ? JsonNumber(s.start_gait.max_multiplier_abs())
                                      : OrderedJson(nullptr);
  j["gain"] = ok && s.start_gait.converged ? JsonNumber(s.gain()) : OrderedJson(nullptr);

  j["evaluations"] = s.optimizer.evaluations;
  j["feasible_evaluations"] = s.optimizer.feasible_evaluations;
  j["undefined_evaluations"] = s.optimizer.undefined_evaluations;
  j["points_solved"] = s.points_solved;
  j["start_reused"] = s.start_reused;
  j["gait_solves"] = s.gait_solves;
  j["warm_starts"] = s.warm_starts;
  j["warm_start_failures"] = s.warm_start_failures;
  j["cold_starts"] = s.cold_starts;
  j["inadmissible_points"] = s.inadmissible_points;
  j["map_evaluations"] = s.map_evaluations;
  j["phases"] = s.optimizer.phases;
  // No timings (they are in the text report): the same input gives the same bytes.
  j["notes"] = s.notes;
}

void to_json(OrderedJson& j, const GaitOptimizationView& v) {
  j = OrderedJson::object();
  j["version"] = GAITCONT_VERSION;
  j.update(OrderedJson(v.summary));
  // `params`: the parameter set of the optimum (the start's when there is none), the one
  // `--save-params` writes; `start_params`: the start's.
  if (v.summary.feasible_found) {
    auto best = v.map.Clone();
    std::vector<std::pair<std::string, double>> values;
    for (std::size_t i = 0; i < v.summary.variables.size(); ++i) {
      values.emplace_back(v.summary.variables[i].name, v.summary.optimum[i]);
    }
    best->SetParameters(values, {});
    j["params"] = JsonParams(*best);
  } else {
    j["params"] = JsonParams(v.map);
  }
  j["start_params"] = JsonParams(v.map);
  j["integrator"] = v.map.integrator();
}

std::string GaitOptimizationReportJson(const ReturnMap& map, const GaitOptimizationSummary& s) {
  return JsonText(WithMonitorNames(GaitOptimizationView{map, s}, map));
}

}  // namespace gaitcont
