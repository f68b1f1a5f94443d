// JSON of a gait optimisation (its own TU: nlohmann-json is costly to compile).
#include <cmath>
#include <nlohmann/json.hpp>

#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont {

namespace {

using Json = nlohmann::ordered_json;

// Finite numbers as they are; anything else as null (never NaN in the output).
Json Num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json PointJson(const std::vector<OptimizationVariable>& vars, const std::vector<double>& x) {
  Json j = Json::object();
  for (std::size_t i = 0; i < vars.size() && i < x.size(); ++i) j[vars[i].name] = Num(x[i]);
  return j;
}

Json MultipliersJson(const GaitResult& g) {
  Json a = Json::array();
  const FloquetResult* f = g.floquet();
  if (f == nullptr || !f->ok) return a;
  for (const auto& m : f->multipliers) {
    a.push_back({{"re", Num(m.re)}, {"im", Num(m.im)}, {"abs", Num(m.abs)}});
  }
  return a;
}

bool HasMultipliers(const GaitResult& g) {
  const FloquetResult* f = g.floquet();
  return g.converged && f != nullptr && f->ok;
}

}  // namespace

std::string GaitOptimizationReportJson(const ReturnMap& map, const GaitOptimizationSummary& s) {
  Json j;
  j["version"] = GAITCONT_VERSION;
  j["model"] = s.model;
  Json vars = Json::array();
  Json bounds = Json::object();
  for (const auto& v : s.variables) {
    vars.push_back(v.name);
    bounds[v.name] = Json::array({Num(v.lower), Num(v.upper)});
  }
  j["vars"] = vars;
  j["bounds"] = bounds;
  j["algorithm"] = std::string(ToString(s.optimizer.algorithm));
  j["seed"] = s.seed;
  j["margin"] = Num(s.margin);
  j["min_thetaH_dot"] = std::isfinite(s.min_thetaH_dot) ? Json(s.min_thetaH_dot) : Json(nullptr);
  j["usable"] = s.IsSolutionUsable();
  j["termination"] = std::string(ToString(s.termination));
  j["message"] = s.message;

  const bool ok = s.feasible_found && s.gait.converged;
  j["optimum"] = ok ? PointJson(s.variables, s.optimum) : Json(nullptr);
  j["speed"] = ok ? Num(s.gait.figures.speed) : Json(nullptr);
  j["max_multiplier_abs"] =
      ok && HasMultipliers(s.gait) ? Num(s.gait.max_multiplier_abs()) : Json(nullptr);
  j["stable"] = ok && s.gait.stable();
  j["multipliers"] = ok ? MultipliersJson(s.gait) : Json::array();
  j["thetaH_dot_min"] = ok ? Num(s.gait.figures.thetaH_dot_min) : Json(nullptr);
  j["period"] = ok ? Num(s.gait.figures.period) : Json(nullptr);
  j["step_length"] = ok ? Num(s.gait.figures.step_length) : Json(nullptr);
  j["specific_resistance"] = ok ? Num(s.gait.figures.specific_resistance) : Json(nullptr);
  Json z = Json::array();
  if (ok) {
    for (int i = 0; i < s.gait.fixed_point.z.size(); ++i) z.push_back(Num(s.gait.fixed_point.z[i]));
  }
  j["fixed_point"] = ok ? z : Json(nullptr);

  j["start"] = PointJson(s.variables, s.start);
  j["start_clamped"] = s.start_clamped;
  j["start_converged"] = s.start_gait.converged;
  j["start_feasible"] = s.start_feasible;
  j["start_speed"] = s.start_gait.converged ? Num(s.start_gait.figures.speed) : Json(nullptr);
  j["start_max_multiplier_abs"] =
      HasMultipliers(s.start_gait) ? Num(s.start_gait.max_multiplier_abs()) : Json(nullptr);
  j["gain"] = ok && s.start_gait.converged ? Num(s.gain()) : Json(nullptr);

  j["evaluations"] = s.optimizer.evaluations;
  j["feasible_evaluations"] = s.optimizer.feasible_evaluations;
  j["undefined_evaluations"] = s.optimizer.undefined_evaluations;
  j["gait_solves"] = s.gait_solves;
  j["warm_starts"] = s.warm_starts;
  j["warm_start_failures"] = s.warm_start_failures;
  j["cold_starts"] = s.cold_starts;
  j["inadmissible_points"] = s.inadmissible_points;
  j["map_evaluations"] = s.map_evaluations;
  Json phases = Json::array();
  for (const auto& p : s.optimizer.phases) {
    phases.push_back({{"name", p.name},
                      {"nlopt_algorithm", p.nlopt_algorithm},
                      {"nlopt_result", p.nlopt_result},
                      {"evaluations", p.evaluations}});
  }
  j["phases"] = phases;
  // No timings (they are in the text report): the same input gives the same bytes.
  j["notes"] = s.notes;

  Json params = Json::object();
  for (const auto& info : map.parameter_info())
    params[info.name] = Num(map.GetParameter(info.name));
  for (const auto& c : map.choice_info()) params[c.name] = map.GetChoice(c.name);
  j["params"] = params;
  Json integ;
  integ["method"] = std::string(ToString(map.integrator().method));
  integ["rtol"] = Num(map.integrator().rtol);
  integ["atol"] = Num(map.integrator().atol);
  j["integrator"] = integ;
  return j.dump(2) + "\n";
}

}  // namespace gaitcont
