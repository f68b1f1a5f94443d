// JSON of the gait analyses (io/analysis_output.h), under the number rule of io/json.h.
#include <nlohmann/json.hpp>

#include "gaitcont/io/analysis_output.h"
#include "gaitcont/version.h"

namespace gaitcont {
namespace {

OrderedJson Header(const ReturnMap& map) {
  OrderedJson j = OrderedJson::object();
  j["model"] = std::string(map.model_name());
  j["params"] = JsonParams(map);
  j["section"] = map.section_names();
  j["integrator"] = map.integrator();
  j["version"] = GAITCONT_VERSION;
  return j;
}

}  // namespace

void to_json(OrderedJson& j, const SensitivityResult& s) {
  j = OrderedJson::object();
  j["ok"] = s.ok;
  j["message"] = s.message;
  OrderedJson ind = OrderedJson::array();
  for (Indicator i : s.indicators) ind.push_back(std::string(ToString(i)));
  j["indicators"] = ind;
  j["fixed_point"] = JsonArray(s.z_star);
  j["max_multiplier_abs"] = JsonNumber(s.max_multiplier_abs);
  OrderedJson rs = OrderedJson::array();
  for (const DisturbanceResponse& r : s.responses) {
    OrderedJson o = OrderedJson::object();
    o["disturbance"] = r.disturbance.name;
    o["norm"] = s.ok ? JsonNumber(r.norm) : OrderedJson(nullptr);
    o["steps"] = r.e.size();
    // The response step by step while it matters (the rest of the sum is kept in the norm).
    OrderedJson e = OrderedJson::array();
    for (std::size_t k = 0; k < r.e.size() && k < 50; ++k) e.push_back(JsonArray(r.e[k]));
    o["e"] = e;
    rs.push_back(o);
  }
  j["responses"] = rs;
  j["map_evaluations"] = s.map_evaluations;
}

void to_json(OrderedJson& j, const LyapunovResult& l) {
  j = OrderedJson::object();
  j["ok"] = l.ok;
  j["message"] = l.message;
  // An exponent -infinity (a direction mapped to zero) is null; zero_directions and note
  // say so.
  j["exponents"] = JsonArray(l.exponents);
  j["largest"] = l.ok ? JsonNumber(l.largest()) : OrderedJson(nullptr);
  j["zero_directions"] = l.zero_directions;
  j["note"] = l.note;
  j["steps"] = l.steps;
  j["z_end"] = l.ok ? JsonArray(l.z_end) : OrderedJson(nullptr);
  j["map_evaluations"] = l.map_evaluations;
}

void to_json(OrderedJson& j, const FloorStepLimit& l) {
  j = OrderedJson::object();
  // No height recovered from: no number that could be read as a limit, the reason in failure.
  j["ok"] = l.ok;
  j["height"] = l.ok ? JsonNumber(l.height) : OrderedJson(nullptr);
  j["bracketed"] = l.bracketed;
  j["failed_height"] = l.bracketed ? JsonNumber(l.failed_height) : OrderedJson(nullptr);
  j["failure"] = l.failure;
  j["recovery_steps"] = l.ok ? OrderedJson(l.recovery_steps) : OrderedJson(nullptr);
}

void to_json(OrderedJson& j, const OrbitDiagram& d) {
  j = OrderedJson::object();
  j["parameter"] = d.parameter;
  const std::optional<double> pd = d.FirstPeriodDoubling();
  j["first_period_doubling"] = pd ? JsonNumber(*pd) : OrderedJson(nullptr);
  OrderedJson cols = OrderedJson::array();
  for (const OrbitColumn& c : d.columns) {
    OrderedJson o = OrderedJson::object();
    o["value"] = JsonNumber(c.value);
    o["ok"] = c.ok;
    o["message"] = c.message;
    o["period"] = c.ok ? OrderedJson(c.period) : OrderedJson(nullptr);
    OrderedJson st = OrderedJson::array();
    for (const SectionVector& z : c.states) st.push_back(JsonArray(z));
    o["states"] = st;
    cols.push_back(o);
  }
  j["columns"] = cols;
}

std::string SensitivityJson(const ReturnMap& map, const SensitivityResult& s) {
  OrderedJson j = Header(map);
  j["sensitivity"] = s;
  return JsonText(j);
}

std::string LyapunovJson(const ReturnMap& map, const SectionVector& z0,
                         const LyapunovOptions& options, const LyapunovResult& l) {
  OrderedJson j = Header(map);
  j["start"] = JsonArray(z0);
  j["transient"] = options.transient;
  j["lyapunov"] = l;
  return JsonText(j);
}

std::string FloorStepsJson(const ReturnMap& map, const SectionVector& z_star,
                           const FloorStepLimitOptions& options, const FloorStepLimits& l) {
  OrderedJson j = Header(map);
  j["fixed_point"] = JsonArray(z_star);
  j["max_height"] = JsonNumber(options.max_height);
  j["height_tolerance"] = JsonNumber(options.height_tolerance);
  j["recovery_steps"] = options.recovery_steps;
  j["recovery_tolerance"] = JsonNumber(options.recovery_tolerance);
  j["ok"] = l.ok();
  j["step_down"] = l.down;
  j["step_up"] = l.up;
  j["walks"] = l.walks;
  return JsonText(j);
}

std::string OrbitDiagramJson(const ReturnMap& map, const OrbitDiagram& d) {
  OrderedJson j = Header(map);
  j["orbit"] = d;
  return JsonText(j);
}

}  // namespace gaitcont
