// The JSON form of two-parameter bifurcation curves (io/json.h).
#include <nlohmann/json.hpp>

#include "gaitcont/io/json.h"
#include "gaitcont/version.h"

namespace gaitcont {

void to_json(OrderedJson& j, const CurvePoint& p) {
  j = OrderedJson::object();
  j["p1"] = JsonNumber(p.p1);
  j["p2"] = JsonNumber(p.p2);
  j["z"] = JsonArray(p.z);
  OrderedJson ms = OrderedJson::array();
  for (const Multiplier& m : p.multipliers) ms.push_back(m);
  j["multipliers"] = std::move(ms);
  j["critical"] = p.critical;
  j["speed"] = JsonNumber(p.figures.speed);
  j["period"] = JsonNumber(p.figures.period);
  j["step_length"] = JsonNumber(p.figures.step_length);
  j["arclength"] = JsonNumber(p.arclength);
  j["label"] = p.label;
}

namespace {

OrderedJson EndJson(const CurveEnd& e) {
  OrderedJson j = OrderedJson::object();
  j["termination"] = std::string(ToString(e.termination));
  if (e.termination == CurveTermination::kPhysicalEnd)
    j["outcome"] = std::string(ToString(e.outcome));
  j["message"] = e.message;
  return j;
}

}  // namespace

void to_json(OrderedJson& j, const CurveSummary& c) {
  j = OrderedJson::object();
  j["kind"] = std::string(ToString(c.kind));
  j["parameter"] = c.parameter;
  j["parameter2"] = c.parameter2;
  j["usable"] = c.IsSolutionUsable();
  j["termination"] = std::string(ToString(c.termination));
  j["message"] = c.message;
  j["backward"] = EndJson(c.backward);
  j["forward"] = EndJson(c.forward);
  OrderedJson pts = OrderedJson::array();
  for (const CurvePoint& p : c.points) pts.push_back(p);
  j["points"] = std::move(pts);
  j["map_evaluations"] = c.map_evaluations;
}

std::string CurveJson(const CurveSummary& curve, const ReturnMap& map) {
  OrderedJson j = OrderedJson::object();
  j["model"] = std::string(map.model_name());
  j["params"] = JsonParams(map);
  j["section"] = map.section_names();
  j["version"] = GAITCONT_VERSION;
  j["curve"] = curve;
  return JsonText(j);
}

}  // namespace gaitcont
