// The JSON forms of the building blocks (numbers, parameters, multipliers, figures), of gaits
// and of walks (io/json.h). Branches: json_branch.cc; optimisations: json_optimization.cc.
#include "gaitcont/io/json.h"
#include "gaitcont/version.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace gaitcont {

OrderedJson JsonNumber(double v) {
  return std::isfinite(v) ? OrderedJson(v) : OrderedJson(nullptr);
}

OrderedJson JsonArray(const SectionVector& v) {
  OrderedJson a = OrderedJson::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(JsonNumber(v[i]));
  return a;
}

OrderedJson JsonArray(const std::vector<double>& v) {
  OrderedJson a = OrderedJson::array();
  for (double x : v) a.push_back(JsonNumber(x));
  return a;
}

OrderedJson JsonParams(const ReturnMap& map) {
  OrderedJson p = OrderedJson::object();
  for (const auto& info : map.parameter_info()) {
    p[info.name] = JsonNumber(map.GetParameter(info.name));
  }
  for (const auto& c : map.choice_info()) p[c.name] = map.GetChoice(c.name);
  return p;
}

std::string JsonText(const OrderedJson& j) { return j.dump(2) + "\n"; }

OrderedJson JsonMonitor(const ReturnMap& map) {
  const MonitorInfo m = map.monitor();
  return {{"name", std::string(m.name)},
          {"symbol", std::string(m.symbol)},
          {"unit", std::string(m.unit)},
          {"threshold", JsonNumber(m.threshold)},
          {"description", std::string(m.description)}};
}

OrderedJson WithMonitorNames(const OrderedJson& j, const ReturnMap& map) {
  const std::string name(map.monitor().name);
  if (j.is_array()) {
    OrderedJson out = OrderedJson::array();
    for (const auto& item : j) out.push_back(WithMonitorNames(item, map));
    return out;
  }
  if (!j.is_object()) return j;
  OrderedJson out = OrderedJson::object();
  for (const auto& [key, value] : j.items()) {
    std::string k = key;
    if (k == "monitor_min") k = name + "_min";
    if (k == "min_monitor") k = "min_" + name;
    out[k] = WithMonitorNames(value, map);
  }
  return out;
}

void to_json(OrderedJson& j, const Multiplier& m) {
  j = {{"re", JsonNumber(m.re)}, {"im", JsonNumber(m.im)}, {"abs", JsonNumber(m.abs)}};
}

void to_json(OrderedJson& j, const FloquetResult& f) {
  j = OrderedJson::array();
  for (const auto& m : f.multipliers) j.push_back(m);
}

void to_json(OrderedJson& j, const GaitFigures& f) {
  j = {{"period", JsonNumber(f.period)}, {"step_length", JsonNumber(f.step_length)},
       {"speed", JsonNumber(f.speed)},   {"specific_resistance", JsonNumber(f.specific_resistance)},
       {"alpha", JsonNumber(f.alpha)},   {"monitor_min", JsonNumber(f.monitor_min)}};
}

void to_json(OrderedJson& j, const FixedPointSummary& s) {
  j = {{"converged", s.IsSolutionUsable()}, {"message", s.message}};
}

void to_json(OrderedJson& j, const GaitAttempt& a) {
  j = {{"strategy", std::string(ToString(a.strategy))},
       {"detail", a.detail},
       {"found", a.found},
       {"message", a.message},
       {"map_evaluations", a.map_evaluations}};
}

namespace {

// The multipliers reported for a gait (exact when computed, else fd), or null: no gait, or
// none computed.
const FloquetResult* ReportedFloquet(const GaitResult& g) {
  const FloquetResult* f = g.floquet();
  return g.converged && f != nullptr && f->ok ? f : nullptr;
}

}  // namespace

void to_json(OrderedJson& j, const GaitResult& g) {
  const bool ok = g.converged;
  const FloquetResult* f = ReportedFloquet(g);
  auto if_ok = [ok](double v) { return ok ? JsonNumber(v) : OrderedJson(nullptr); };
  j = {{"fixed_point", ok ? JsonArray(g.fixed_point.z) : OrderedJson(nullptr)},
       {"residual", if_ok(g.fixed_point.residual)},
       {"period", if_ok(g.figures.period)},
       {"speed", if_ok(g.figures.speed)},
       {"step_length", if_ok(g.figures.step_length)},
       {"multipliers", f != nullptr ? OrderedJson(*f) : OrderedJson::array()},
       {"max_multiplier_abs", f != nullptr ? JsonNumber(f->max_abs) : OrderedJson(nullptr)},
       {"stable", ok ? OrderedJson(g.stable()) : OrderedJson(nullptr)}};
}

void to_json(OrderedJson& j, const IntegratorOptions& o) {
  j = {{"method", std::string(ToString(o.method))},
       {"rtol", JsonNumber(o.rtol)},
       {"atol", JsonNumber(o.atol)}};
}

void to_json(OrderedJson& j, const GaitView& v) {
  const ReturnMap& map = v.map;
  const GaitResult& g = v.gait;
  const bool ok = g.converged;
  // A failure carries no point, residual or figures that could be read as a gait.
  auto if_ok = [ok](double x) { return ok ? JsonNumber(x) : OrderedJson(nullptr); };
  const FloquetResult* f = ReportedFloquet(g);
  const GaitFigures& fig = g.figures;
  j = OrderedJson::object();
  j["model"] = std::string(map.model_name());
  j["params"] = JsonParams(map);
  j["converged"] = ok;
  j["fixed_point"] = ok ? JsonArray(g.fixed_point.z) : OrderedJson(nullptr);
  j["residual"] = if_ok(g.fixed_point.residual);
  j["iterations"] = g.fixed_point.iterations;
  j["period"] = if_ok(fig.period);
  j["step_length"] = if_ok(fig.step_length);
  j["speed"] = if_ok(fig.speed);
  j["specific_resistance"] = if_ok(fig.specific_resistance);
  j["alpha"] = if_ok(fig.alpha);
  j["monitor_min"] = if_ok(fig.monitor_min);
  j["impact_energy_loss"] = if_ok(fig.impact_energy_loss);
  j["multipliers"] = f != nullptr ? OrderedJson(*f) : OrderedJson::array();
  j["max_multiplier_abs"] = f != nullptr ? JsonNumber(f->max_abs) : OrderedJson(nullptr);
  // No gait, or no multipliers: stability is unknown, not "unstable".
  j["stable"] = f != nullptr ? OrderedJson(g.stable()) : OrderedJson(nullptr);
  j["monitor"] = JsonMonitor(map);
  j["solver"] = v.info.solver;
  j["floquet"] = v.info.floquet;
  // Beyond the documented keys:
  j["version"] = GAITCONT_VERSION;
  j["section"] = map.section_names();
  j["termination"] = std::string(ToString(g.fixed_point.termination));
  j["message"] = g.fixed_point.message;
  j["map_evaluations"] = g.fixed_point.map_evaluations;
  // No timings: the same input gives the same bytes (the text report has the time).
  j["residual_history"] = ok ? JsonArray(g.fixed_point.residual_history) : OrderedJson::array();
  j["period_steps"] = g.period;
  const GaitAttempt* found_by = g.found_by();
  j["found_by"] = found_by != nullptr ? OrderedJson(std::string(ToString(found_by->strategy)))
                                      : OrderedJson(nullptr);
  j["attempts"] = g.attempts;
  if (!g.other_gaits.empty()) j["other_gaits"] = g.other_gaits;
  if (g.floquet_exact && g.floquet_exact->ok) j["multipliers_exact"] = *g.floquet_exact;
  if (g.floquet_fd && g.floquet_fd->ok) j["multipliers_fd"] = *g.floquet_fd;
  if (ok) {
    j["input_work"] = JsonNumber(fig.input_work);
    j["invariant_drift"] = JsonNumber(fig.invariant_drift);
  }
  j["integrator"] = map.integrator();
}

void to_json(OrderedJson& j, const StepRecord& r) {
  const bool ok = r.ok();
  j = OrderedJson::object();
  j["outcome"] = std::string(ToString(r.outcome));
  if (!ok) j["message"] = r.message;
  j["z_before"] = JsonArray(r.z_start);
  j["z_after"] = ok ? JsonArray(r.z_next) : OrderedJson(nullptr);
  // A failed step has no period: the time into the step at which it failed instead.
  j["period"] = ok ? JsonNumber(r.duration) : OrderedJson(nullptr);
  if (!ok) j["failure_time"] = JsonNumber(r.duration);
  if (ok) {
    j["step_length"] = JsonNumber(r.figures.step_length);
    j["contact_step_length"] = JsonNumber(r.figures.contact_step_length);
    j["speed"] = JsonNumber(r.speed());
    j["input_work"] = JsonNumber(r.input_work);
    j["specific_resistance"] = JsonNumber(r.specific_resistance());
    j["energy_before_impact"] = JsonNumber(r.figures.energy_minus);
    j["energy_after_impact"] = JsonNumber(r.figures.energy_plus);
    j["alpha"] = JsonNumber(r.figures.alpha);
    j["strike_rate"] = JsonNumber(r.strike_rate);
  }
  // The drift and the monitor's minimum over the stance up to its end or failure; none for a
  // step that failed before its stance was integrated (an invalid start).
  const bool ran = ok || r.rhs_evaluations > 0;
  j["invariant_drift"] = ran ? JsonNumber(r.invariant_drift) : OrderedJson(nullptr);
  j["monitor_min"] = ran ? JsonNumber(r.min_monitor) : OrderedJson(nullptr);
  j["rhs_evaluations"] = r.rhs_evaluations;
}

void to_json(OrderedJson& j, const WalkResult& w) {
  j = {{"completed", w.completed}, {"total_time", JsonNumber(w.total_time)}, {"steps", w.steps}};
}

void to_json(OrderedJson& j, const WalkView& v) {
  j = OrderedJson::object();
  j["model"] = std::string(v.map.model_name());
  j["version"] = GAITCONT_VERSION;
  j["params"] = JsonParams(v.map);
  j["section"] = v.map.section_names();
  j["initial"] = JsonArray(v.initial);
  j.update(OrderedJson(v.walk));
}

std::string GaitReportJson(const ReturnMap& map, const GaitResult& gait, const GaitRunInfo& info) {
  return JsonText(WithMonitorNames(GaitView{map, gait, info}, map));
}

std::string WalkReportJson(const ReturnMap& map, const SectionVector& z0, const WalkResult& walk) {
  return JsonText(WithMonitorNames(WalkView{map, z0, walk}, map));
}

}  // namespace gaitcont
