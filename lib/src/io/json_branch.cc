// The JSON forms of branches: points, events, one branch, and `gaitcont continue --json`
// (io/json.h). The CSV and text forms stay beside the branches (continuation/branch_output.h).
#include <cmath>
#include <nlohmann/json.hpp>

#include "gaitcont/io/json.h"
#include "gaitcont/version.h"

namespace gaitcont {

void to_json(OrderedJson& j, const BranchPoint& p) {
  j = {{"value", JsonNumber(p.parameter)},
       {"z", JsonArray(p.z)},
       {"figures", p.figures},
       {"multipliers", p.multipliers},
       {"max_multiplier_abs", JsonNumber(p.max_multiplier_abs)},
       {"stable", p.stable},
       {"residual", JsonNumber(p.residual)},
       {"arclength", JsonNumber(p.arclength)},
       {"corrector_iterations", p.corrector_iterations}};
}

void to_json(OrderedJson& j, const BranchEvent& e) {
  j = {{"event", std::string(EventName(e))},
       {"value", JsonNumber(e.parameter)},
       {"bracket", JsonNumber(e.bracket)},
       {"located", e.located},
       {"after_point", e.after_point}};
  // An end where no gait was solved (a failed start) carries no gait.
  if (e.z.size() > 0 && !e.multipliers.empty()) {
    j["z"] = JsonArray(e.z);
    j["figures"] = e.figures;
    j["multipliers"] = e.multipliers;
    j["stable"] = e.stable;
  }
  if (IsBifurcation(e.type)) {
    j["critical"] = e.critical;
    j["test_value"] = JsonNumber(e.test_value);
  }
  // The ends of a branch (a fold that natural continuation cannot pass is one).
  if (!IsBifurcation(e.type) || e.termination != BranchTermination::kNotRun) {
    j["termination"] = std::string(ToString(e.termination));
    // The failing step's outcome beyond a physical end; none (null) where no step failed
    // (an interval's end, a fold, a start with no gait).
    j["outcome"] = e.outcome == StepOutcome::kHeelStrike
                       ? OrderedJson(nullptr)
                       : OrderedJson(std::string(ToString(e.outcome)));
  }
  j["message"] = e.message;
}

void to_json(OrderedJson& j, const BranchSummary& b) {
  OrderedJson settings = OrderedJson::object();
  for (const auto& [name, value] : b.settings) settings[name] = JsonNumber(value);
  j = OrderedJson::object();
  j["label"] = b.label;
  j["settings"] = std::move(settings);
  j["steps"] = b.period;
  j["origin"] = b.origin;
  j["parameter"] = b.parameter;
  j["from"] = JsonNumber(b.from);
  j["to"] = JsonNumber(b.to);
  j["start"] = JsonNumber(b.start);
  j["start_solve"] = b.start_solve;
  j["termination"] = std::string(ToString(b.termination));
  j["message"] = b.message;
  j["backward_termination"] = std::string(ToString(b.backward_termination));
  j["backward_message"] = b.backward_message;
  j["points"] = b.points;
  j["events"] = b.events;
  j["map_evaluations"] = b.map_evaluations;
  j["jacobian_evaluations"] = b.jacobian_evaluations;
  j["start_search_evaluations"] = b.start_search_evaluations;
  j["rejected_steps"] = b.rejected_steps;  // (no timings: the file is reproducible)
}

void to_json(OrderedJson& j, const BranchesView& v) {
  const ContinuationOptions& o = v.options;
  const IntegratorOptions& io = v.map.integrator();
  j = OrderedJson::object();
  j["gaitcont"] = GAITCONT_VERSION;
  j["model"] = std::string(v.map.model_name());
  j["parameters"] = JsonParams(v.map);
  j["section"] = v.map.section_names();
  j["options"] = {{"parameter", o.parameter},
                  {"from", JsonNumber(o.from)},
                  {"to", JsonNumber(o.to)},
                  {"start", JsonNumber(std::isnan(o.start) ? o.from : o.start)},
                  {"method", std::string(ToString(o.method))},
                  {"initial_step", JsonNumber(o.initial_step)},
                  {"max_step", JsonNumber(o.max_step)},
                  {"min_step", JsonNumber(o.min_step)},
                  {"residual_tolerance", JsonNumber(o.residual_tolerance)},
                  {"event_tolerance", JsonNumber(o.event_tolerance)},
                  {"rtol", JsonNumber(io.rtol)},
                  {"atol", JsonNumber(io.atol)},
                  {"max_time", JsonNumber(io.max_time)}};
  j["branches"] = v.branches;
}

std::string BranchesJson(const std::vector<BranchSummary>& branches, const ReturnMap& map,
                         const ContinuationOptions& options) {
  return JsonText(WithMonitorNames(BranchesView{map, branches, options}, map));
}

}  // namespace gaitcont
