// gaitcont.continue_ and gaitcont.branch: branches of gaits in one parameter, as
// `gaitcont continue` (apps/gaitcont/continue_cmd.cc).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bindings.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/branch_output.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/version.h"

namespace gaitcont::python {

namespace {

std::vector<std::string> PointColumns(const ReturnMap& map) {
  std::vector<std::string> columns = {"value",
                                      "speed",
                                      "period",
                                      "step_length",
                                      "specific_resistance",
                                      "alpha",
                                      "monitor_min",
                                      "impact_energy_loss",
                                      "input_work",
                                      "max_multiplier_abs",
                                      "stable",
                                      "residual",
                                      "arclength",
                                      "corrector_iterations"};
  for (auto& c : columns) {
    if (c == "monitor_min") c = std::string(map.monitor().name) + "_min";
  }
  return columns;
}

// A gaitcont.BranchEvent: the event's JSON (`je`, to_json(BranchEvent)) with its figures
// flattened, and the arrays of `e`.
py::object EventObject(const OrderedJson& je, const BranchEvent& e, const ReturnMap& map) {
  py::dict d = ToPythonDict(je);
  // The figures as attributes of the event (the keys of their JSON form); None for each when
  // the event carries no gait.
  const py::object figures = Pop(d, "figures");
  const OrderedJson figure_keys = WithMonitorNames(GaitFigures{}, map);
  for (const auto& item : figure_keys.items()) {
    const py::str key(item.key());
    d[key] = figures.is_none() ? py::object(py::none()) : py::object(figures[key]);
  }
  const bool has_gait = d.contains("z");
  d["z"] = has_gait ? py::object(Array(e.z)) : py::object(py::none());
  d["multipliers"] = has_gait ? py::object(ComplexArray(e.multipliers)) : py::object(py::none());
  d["multipliers_abs"] = has_gait ? py::object(AbsArray(e.multipliers)) : py::object(py::none());
  if (!has_gait) d["stable"] = py::none();
  // A bifurcation's critical multiplier as a complex number and its modulus.
  const py::object critical = Pop(d, "critical");
  d["critical"] = critical.is_none()
                      ? py::object(py::none())
                      : py::object(py::cast(std::complex<double>(e.critical.re, e.critical.im)));
  d["critical_abs"] = critical.is_none() ? py::object(py::none()) : py::object(critical["abs"]);
  // What the JSON writes for one kind of event only is None for the other.
  for (const char* key : {"test_value", "termination", "outcome"}) {
    if (!d.contains(key)) d[key] = py::none();
  }
  return MakeResult("BranchEvent", d);
}

// A gaitcont.Branch: the branch's JSON (`jb`, to_json(BranchSummary)) with the points as a
// table and arrays and the events as objects, from `b`.
py::object BranchObject(const OrderedJson& jb, const BranchSummary& b, const ReturnMap& map) {
  const std::size_t dim = static_cast<std::size_t>(map.dim());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> table, z;
  std::vector<const std::vector<Multiplier>*> mus;
  for (const BranchPoint& p : b.points) {
    const GaitFigures& f = p.figures;
    const double row[] = {p.parameter,
                          f.speed,
                          f.period,
                          f.step_length,
                          f.specific_resistance,
                          f.alpha,
                          f.monitor_min,
                          f.impact_energy_loss,
                          f.input_work,
                          p.max_multiplier_abs,
                          p.stable ? 1.0 : 0.0,
                          p.residual,
                          p.arclength,
                          static_cast<double>(p.corrector_iterations)};
    table.insert(table.end(), std::begin(row), std::end(row));
    for (std::size_t i = 0; i < dim; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      z.push_back(k < p.z.size() ? p.z[k] : nan);
    }
    mus.push_back(&p.multipliers);
  }
  const std::size_t n = b.points.size();
  auto [mu_array, abs_array] = MultiplierArrays(mus, dim);

  py::dict d = ToPythonDict(jb);
  // `from` is a Python keyword; the start solve's two fields as attributes of their own.
  d["from_"] = Pop(d, "from");
  const py::dict start_solve = Pop(d, "start_solve").cast<py::dict>();
  d["start_converged"] = py::object(start_solve["converged"]);
  d["start_message"] = py::object(start_solve["message"]);
  // The points' list becomes a table and arrays; the events become objects.
  d["points"] = MakeTable("Table", PointColumns(map), table);
  d["z"] = Array2(n, dim, z);
  d["multipliers"] = mu_array;
  d["multipliers_abs"] = abs_array;
  py::list events;
  const OrderedJson& je = jb.at("events");
  for (std::size_t i = 0; i < b.events.size(); ++i) {
    events.append(EventObject(je.at(i), b.events[i], map));
  }
  d["events"] = events;
  // Beyond the JSON.
  d["method"] = std::string(ToString(b.method));
  d["section"] = map.section_names();
  d["seconds"] = b.seconds;
  d["usable"] = b.IsSolutionUsable();
  d["brief"] = b.BriefReport();
  d["report"] = b.FullReport();
  return MakeResult("Branch", d);
}

std::vector<BranchEventType> StopAt(const py::object& stop_at) {
  std::vector<std::string> items;
  if (stop_at.is_none()) return {};
  if (py::isinstance<py::str>(stop_at)) {
    std::string item;
    const std::string text = stop_at.cast<std::string>();
    for (std::size_t i = 0; i <= text.size(); ++i) {
      if (i == text.size() || text[i] == ',') {
        items.push_back(item);
        item.clear();
      } else {
        item += text[i];
      }
    }
  } else {
    for (const py::handle h : stop_at) {
      if (!py::isinstance<py::str>(h)) {
        throw std::invalid_argument(
            "stop_at: expected event names (fold, period_doubling, neimark_sacker)");
      }
      items.push_back(h.cast<std::string>());
    }
  }
  std::vector<BranchEventType> out;
  for (const auto& item : items) {
    try {
      out.push_back(BifurcationTypeFromString(item));
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(fmt::format(
          "stop_at: '{}' is not allowed: one of fold, period_doubling, neimark_sacker", item));
    }
  }
  return out;
}

// for_ as {"R": [0.1, 0.2]} or "R=0.1,0.2" (the command line's --for).
void Family(const py::object& family, std::string* name, std::vector<double>* values) {
  if (py::isinstance<py::str>(family)) {
    const std::string text = family.cast<std::string>();
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
      throw std::invalid_argument(
          fmt::format("for_: '{}' is not allowed: expected NAME=V1,V2,... (e.g. R=0.1,0.2)", text));
    }
    *name = text.substr(0, eq);
    *values = ParseNumberList(text.substr(eq + 1), "for_");
    return;
  }
  if (!py::isinstance<py::dict>(family) || py::len(family) != 1) {
    throw std::invalid_argument(
        "for_: expected {NAME: [V1, V2, ...]} with one name, or 'NAME=V1,V2'");
  }
  for (const auto& [k, v] : family.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) throw std::invalid_argument("for_: the name must be a string");
    *name = k.cast<std::string>();
    // One number is a list of one ({"R": 0.2}); anything else must be a sequence of numbers.
    double one = 0.0;
    std::string ignored;
    if (AsNumber(v, &one, &ignored)) {
      values->push_back(one);
      continue;
    }
    if (py::isinstance<py::str>(v) || !py::isinstance<py::iterable>(v)) {
      throw std::invalid_argument(
          fmt::format("for_: the values of {} must be a number or a sequence of numbers, not {}",
                      *name, std::string(py::str(py::type::of(v).attr("__name__")))));
    }
    for (const py::handle x : v) {
      double value = 0.0;
      std::string why;
      if (!AsNumber(x, &value, &why)) {
        throw std::invalid_argument(
            fmt::format("for_: values of {} must be numbers, not {}", *name, why));
      }
      values->push_back(value);
    }
  }
  if (values->empty())
    throw std::invalid_argument(fmt::format("for_: no values given for {}", *name));
}

struct ContinueArgs {
  py::object params, model, set;
  double rtol, atol;
  std::string integrator;
  double max_time;
  bool anticipate_failures;
  bool stiff_switching;
  std::string param;
  double from, to;
  py::object start, family;
  double step, min_step, max_step;
  std::string method;
  py::object guess, stop_at;
  bool period2, refine_figures;
  int max_points, threads;
  double parameter_scale;
  int max_corrector_iterations;
  double residual_tolerance, max_turn;
  bool detect_bifurcations;
  double event_tolerance, end_tolerance, fd_relative_step, switch_offset;
};

py::object RunContinuation(const ContinueArgs& a, bool single) {
  Params p = ResolveParams(a.params, a.model, a.set);
  ReturnMap& map = *p.map;
  ApplyIntegrator(&map, a.rtol, a.atol, a.integrator, a.max_time, a.anticipate_failures,
                  a.stiff_switching);
  ContinuationOptions o;
  o.parameter = a.param;
  o.from = a.from;
  o.to = a.to;
  if (!a.start.is_none()) {
    o.start = Number(a.start, "start");
  }
  o.method = ContinuationMethodFromString(a.method);
  // As the command line: `step` is the initial and largest step, max_step overrides the largest.
  o.initial_step = a.step;
  if (!(std::isfinite(a.max_step) && a.max_step >= 0)) {
    throw std::invalid_argument(fmt::format(
        "max_step: {} is out of range: allowed 0 (the default: step) or a finite number > 0",
        a.max_step));
  }
  o.max_step = a.max_step > 0 ? a.max_step : a.step;
  if (a.max_step > 0 && a.step > a.max_step) o.initial_step = a.max_step;
  o.min_step = a.min_step;
  o.max_points = a.max_points;
  o.refine_figures = a.refine_figures;
  o.parameter_scale = a.parameter_scale;
  o.max_corrector_iterations = a.max_corrector_iterations;
  o.residual_tolerance = a.residual_tolerance;
  o.max_turn = a.max_turn;
  o.detect_bifurcations = a.detect_bifurcations;
  o.event_tolerance = a.event_tolerance;
  o.end_tolerance = a.end_tolerance;
  o.fd_relative_step = a.fd_relative_step;
  o.switch_offset = a.switch_offset;
  std::optional<SectionVector> guess;
  if (!a.guess.is_none()) guess = ToSection(a.guess, map, "guess");
  // As the command line: the branch starts at the parameter set's own value when it lies in
  // [from, to], else at the nearer end.
  if (a.start.is_none() && std::isfinite(o.from) && std::isfinite(o.to)) {
    o.start = DefaultBranchStart(map, o.parameter, o.from, o.to);
  }
  o.stop_at = StopAt(a.stop_at);
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument(why);
  std::vector<BranchJob> jobs;
  if (!a.family.is_none()) {
    std::string name;
    std::vector<double> values;
    Family(a.family, &name, &values);
    jobs = FamilyJobs(o, name, values, a.period2);
  } else {
    BranchJob job;
    job.label = a.param;
    job.options = o;
    job.switch_period_doubling = a.period2;
    jobs.push_back(std::move(job));
  }
  // The first gait of every branch by the gait finder, followed from the base gait.
  UseGaitFinder(map, o, guess, &jobs);
  const auto branches = RunInterruptible<std::vector<BranchSummary>>(
      [&] { return RunBranches(map, jobs, a.threads); });
  // `gaitcont continue --json`: the branches one by one, and the run's model, parameters and
  // section (less the version and the options echoed, but for the continued parameter).
  OrderedJson j = WithMonitorNames(BranchesView{map, branches, o}, map);
  const OrderedJson jbranches = std::move(j.at("branches"));
  j.erase("branches");
  if (single) return BranchObject(jbranches.at(0), branches.front(), map);
  py::list list;
  for (std::size_t i = 0; i < branches.size(); ++i) {
    list.append(BranchObject(jbranches.at(i), branches[i], map));
  }
  py::dict d = ToPythonDict(j);
  Pop(d, "gaitcont");
  d["params"] = Pop(d, "parameters");
  d["parameter"] = py::object(Pop(d, "options")["parameter"]);
  d["branches"] = list;
  d["usable"] = std::all_of(branches.begin(), branches.end(),
                            [](const BranchSummary& b) { return b.IsSolutionUsable(); });
  d["report"] = fmt::format("gaitcont {} — continuation of model {} in {}\n\n", GAITCONT_VERSION,
                            map.model_name(), a.param) +
                BranchesText(branches);
  return MakeResult("Continuation", d);
}

}  // namespace

void BindBranch(py::module_& m) {
  const ContinuationOptions co;
  const IntegratorOptions io;
  const char* doc = R"doc(
Continues the gait in one parameter: a branch of fixed points with figures, multipliers and
located events (fold, period_doubling, neimark_sacker, singularity, fall, no_heel_strike,
grazing, end), as `gaitcont continue` (same numbers as its --json to the last digit).

param: the continued parameter; from_, to: its interval; start: where the first gait is
solved (default: the parameter set's own value clamped into the interval; inside the interval
the branch goes both ways). params, model, set,
rtol, atol, integrator, max_time: as for gaitcont.gait. for_: one branch per value of another
parameter, {"R": [0.2, 0.3]} or "R=0.2,0.3" (continue_ only). step (initial and largest step,
parameter units), min_step, max_step (0: defaults), method ('arclength' | 'natural'), guess
(first gait's initial guess), stop_at (event names, list or comma-separated), period2 (also
the period-2 branch of every period doubling; continue_ only), refine_figures, max_points,
threads (0: all cores; results do not depend on it), and ContinuationOptions' parameter_scale,
max_corrector_iterations, residual_tolerance, max_turn, detect_bifurcations, event_tolerance,
end_tolerance, fd_relative_step, switch_offset.
)doc";
  auto def = [&](const char* name, bool single, const std::string& text) {
    m.def(
        name,
        [single](const py::object& params, const py::object& model, const py::object& set,
                 double rtol, double atol, const std::string& integrator, double max_time,
                 bool anticipate_failures, bool stiff_switching, const std::string& param,
                 double from, double to, const py::object& start, const py::object& family,
                 double step, double min_step, double max_step, const std::string& method,
                 const py::object& guess, const py::object& stop_at, bool period2,
                 bool refine_figures, int max_points, int threads, double parameter_scale,
                 int max_corrector_iterations, double residual_tolerance, double max_turn,
                 bool detect_bifurcations, double event_tolerance, double end_tolerance,
                 double fd_relative_step, double switch_offset) {
          if (single && !family.is_none()) {
            throw std::invalid_argument("for_: gaitcont.branch computes one branch; use continue_");
          }
          if (single && period2) {
            throw std::invalid_argument(
                "period2: gaitcont.branch computes one branch; use continue_");
          }
          const ContinueArgs a{params,
                               model,
                               set,
                               rtol,
                               atol,
                               integrator,
                               max_time,
                               anticipate_failures,
                               stiff_switching,
                               param,
                               from,
                               to,
                               start,
                               family,
                               step,
                               min_step,
                               max_step,
                               method,
                               guess,
                               stop_at,
                               period2,
                               refine_figures,
                               max_points,
                               threads,
                               parameter_scale,
                               max_corrector_iterations,
                               residual_tolerance,
                               max_turn,
                               detect_bifurcations,
                               event_tolerance,
                               end_tolerance,
                               fd_relative_step,
                               switch_offset};
          return RunContinuation(a, single);
        },
        py::arg("params") = py::none(), py::kw_only(), py::arg("model") = py::none(),
        py::arg("set") = py::none(), py::arg("rtol") = io.rtol, py::arg("atol") = io.atol,
        py::arg("integrator") = std::string(ToString(io.method)), py::arg("max_time") = io.max_time,
        py::arg("anticipate_failures") = io.anticipate_failures,
        py::arg("stiff_switching") = io.stiff_switching, py::arg("param"), py::arg("from_"),
        py::arg("to"), py::arg("start") = py::none(), py::arg("for_") = py::none(),
        py::arg("step") = 0.0, py::arg("min_step") = 0.0, py::arg("max_step") = 0.0,
        py::arg("method") = std::string(ToString(co.method)), py::arg("guess") = py::none(),
        py::arg("stop_at") = py::none(), py::arg("period2") = false,
        py::arg("refine_figures") = co.refine_figures, py::arg("max_points") = co.max_points,
        py::arg("threads") = 0, py::arg("parameter_scale") = co.parameter_scale,
        py::arg("max_corrector_iterations") = co.max_corrector_iterations,
        py::arg("residual_tolerance") = co.residual_tolerance, py::arg("max_turn") = co.max_turn,
        py::arg("detect_bifurcations") = co.detect_bifurcations,
        py::arg("event_tolerance") = co.event_tolerance,
        py::arg("end_tolerance") = co.end_tolerance,
        py::arg("fd_relative_step") = co.fd_relative_step,
        py::arg("switch_offset") = co.switch_offset, text.c_str());
  };
  def("continue_", false, std::string(doc) + R"doc(
Returns a gaitcont.Continuation: branches (list of gaitcont.Branch, in job order, each job's
period-2 branches after it; also iterable and indexable), usable (every branch started),
model, params, section, parameter, report (the command line's text).
)doc");
  def("branch", true, std::string(doc) + R"doc(
Returns one gaitcont.Branch: label, parameter, from_, to, start, steps (1; 2 for a period-2
branch), settings, origin, method, section; points (gaitcont.Table (n, 14): value, speed,
period, step_length, specific_resistance, alpha, monitor_min, impact_energy_loss, input_work,
max_multiplier_abs, stable (1.0/0.0), residual, arclength, corrector_iterations), z (n, dim),
multipliers (complex (n, dim), largest modulus first), multipliers_abs (n, dim); events (list
of gaitcont.BranchEvent: event, value, bracket, located, after_point, z, speed, period,
step_length, specific_resistance, alpha, monitor_min, multipliers, multipliers_abs, stable,
critical, critical_abs, test_value (bifurcations), termination, outcome (ends), message);
termination, message, backward_termination, backward_message, start_converged,
start_message, map_evaluations, jacobian_evaluations, start_search_evaluations (the gait
finder's, with or without DP, in the search for the start), rejected_steps, seconds, usable,
brief / report (BriefReport / FullReport).
)doc");
}

}  // namespace gaitcont::python
