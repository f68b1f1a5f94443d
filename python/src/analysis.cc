// gaitcont.sensitivity, lyapunov, orbit, floor_steps: the gait analyses, as the commands
// `gaitcont sensitivity | lyapunov | orbit | floor-steps` (apps/gaitcont/*_cmd.cc). The
// fields come from the same JSON forms (io/analysis_output.h).
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bindings.h"
#include "gaitcont/analysis/floor_step_limits.h"
#include "gaitcont/analysis/gait_sensitivity.h"
#include "gaitcont/analysis/lyapunov.h"
#include "gaitcont/analysis/orbit_diagram.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/io/analysis_output.h"

namespace gaitcont::python {
namespace {

// The gait at the parameters (the guess first when given); throws std::runtime_error (a
// RuntimeError in Python) saying why when there is none.
GaitResult FindGaitOrThrow(const ReturnMap& map, const py::object& guess) {
  GaitFinderOptions fo;
  if (!guess.is_none()) fo.gait.fixed_point.initial_guess = ToSection(guess, map, "guess");
  GaitResult g = RunInterruptible<GaitResult>([&] { return FindGait(map, fo); });
  if (!g.converged) {
    throw std::runtime_error("no gait was found at these parameters: " + GaitSearchSummary(g));
  }
  return g;
}

py::dict Header(const ReturnMap& map) {
  py::dict d;
  d["model"] = std::string(map.model_name());
  d["params"] = ParamsDict(map);
  d["section"] = map.section_names();
  return d;
}

void Merge(py::dict* d, const OrderedJson& j) {
  for (auto item : ToPythonDict(j)) (*d)[item.first] = item.second;
}

#define GAITCONT_COMMON_ARGS                                                                   \
  py::arg("params") = py::none(), py::kw_only(), py::arg("model") = py::none(),                \
  py::arg("set") = py::none(), py::arg("rtol") = io.rtol, py::arg("atol") = io.atol,           \
  py::arg("integrator") = std::string(ToString(io.method)), py::arg("max_time") = io.max_time, \
  py::arg("anticipate_failures") = io.anticipate_failures,                                     \
  py::arg("stiff_switching") = io.stiff_switching

}  // namespace

void BindAnalysis(py::module_& m) {
  const IntegratorOptions io;
  m.def(
      "sensitivity",
      [](const py::object& params, const py::object& model, const py::object& set, double rtol,
         double atol, const std::string& integrator, double max_time, bool anticipate_failures,
         bool stiff_switching, const py::object& guess, const py::object& disturbances,
         const py::object& indicators, double fd_step) {
        Params p = ResolveParams(params, model, set);
        ReturnMap& map = *p.map;
        ApplyIntegrator(&map, rtol, atol, integrator, max_time, anticipate_failures,
                        stiff_switching);
        SensitivityOptions o;
        o.fd_step = fd_step;
        o.indicators.clear();
        for (const auto& i : NameList(indicators, "indicators"))
          o.indicators.push_back(IndicatorFromString(i, "indicators"));
        for (const auto& d : NameList(disturbances, "disturbances")) {
          o.disturbances.push_back(ParseDisturbance(map, d, "disturbances"));
        }
        std::string why;
        if (!o.IsValid(&why)) throw std::invalid_argument(why);
        const GaitResult g = FindGaitOrThrow(map, guess);
        const SensitivityResult s = RunInterruptible<SensitivityResult>(
            [&] { return GaitSensitivity(map, g.fixed_point.z, o); });
        py::dict d = Header(map);
        Merge(&d, OrderedJson(s));
        d["fixed_point"] = Array(s.z_star);
        d["jacobian"] = Array(s.A);
        // norms[disturbance] and the whole response e[disturbance] as (steps, indicators).
        py::dict norms, e;
        for (const DisturbanceResponse& r : s.responses) {
          norms[py::str(r.disturbance.name)] = r.norm;
          std::vector<double> flat;
          for (const auto& row : r.e) flat.insert(flat.end(), row.begin(), row.end());
          e[py::str(r.disturbance.name)] = Array2(r.e.size(), s.indicators.size(), flat);
        }
        d["norms"] = norms;
        d["e"] = e;
        return MakeResult("Sensitivity", d);
      },
      GAITCONT_COMMON_ARGS, py::arg("guess") = py::none(),
      py::arg("disturbances") = std::vector<std::string>{"floor"},
      py::arg("indicators") = std::vector<std::string>{"step_time", "step_length", "speed"},
      py::arg("fd_step") = SensitivityOptions{}.fd_step,
      R"doc(
The gait sensitivity norm (Hobbelen and Wisse 2007) of the gait at the parameters, as
`gaitcont sensitivity` (same numbers as its --json; docs/analysis.md). disturbances: 'floor'
(a floor-height change at the next heel strike) and/or 'push:NAME' (a change of section
coordinate NAME just after heel strike); indicators: step_time, step_length, speed.

Returns a gaitcont.Sensitivity: ok, message, indicators, fixed_point, jacobian (DP(z*)),
max_multiplier_abs, norms {disturbance: norm}, e {disturbance: (steps, indicators) array of
the response e_k}, responses (the JSON form), map_evaluations. RuntimeError when no gait is
found.
)doc");

  m.def(
      "lyapunov",
      [](const py::object& params, const py::object& model, const py::object& set, double rtol,
         double atol, const std::string& integrator, double max_time, bool anticipate_failures,
         bool stiff_switching, const py::object& initial, int transient, int steps) {
        Params p = ResolveParams(params, model, set);
        ReturnMap& map = *p.map;
        ApplyIntegrator(&map, rtol, atol, integrator, max_time, anticipate_failures,
                        stiff_switching);
        const SectionVector z0 =
            initial.is_none() ? map.DefaultStart() : ToSection(initial, map, "initial");
        LyapunovOptions o;
        o.transient = transient;
        o.steps = steps;
        std::string why;
        if (!o.IsValid(&why)) throw std::invalid_argument(why);
        const LyapunovResult l =
            RunInterruptible<LyapunovResult>([&] { return LyapunovExponents(map, z0, o); });
        py::dict d = Header(map);
        Merge(&d, OrderedJson(l));
        d["exponents"] = Array(l.exponents);    // -inf where the JSON has null
        if (l.ok) d["largest"] = l.largest();   // -inf when every direction is mapped to zero
        if (l.ok) d["z_end"] = Array(l.z_end);  // an array where the JSON has a list
        d["start"] = Array(z0);
        d["transient"] = transient;
        return MakeResult("Lyapunov", d);
      },
      GAITCONT_COMMON_ARGS, py::arg("initial") = py::none(),
      py::arg("transient") = LyapunovOptions{}.transient,
      py::arg("steps") = LyapunovOptions{}.steps,
      R"doc(
Lyapunov exponents of the return map along a walk from `initial` (default: the model's start),
by the QR method with the exact Jacobians, as `gaitcont lyapunov`: `transient` steps walked,
then `steps` counted. Returns a gaitcont.Lyapunov: ok, message, exponents (numpy, largest
first, per step; -inf for a direction the Jacobian maps to zero), largest, zero_directions
(how many exponents are -inf), note (which, from which step), steps, z_end,
map_evaluations.
)doc");

  m.def(
      "orbit",
      [](const py::object& params, const py::object& model, const py::object& set, double rtol,
         double atol, const std::string& integrator, double max_time, bool anticipate_failures,
         bool stiff_switching, const std::string& param, double from, double to, int points,
         int transient, int keep, const py::object& start, double period_tolerance, int threads) {
        Params p = ResolveParams(params, model, set);
        ReturnMap& map = *p.map;
        ApplyIntegrator(&map, rtol, atol, integrator, max_time, anticipate_failures,
                        stiff_switching);
        OrbitDiagramOptions o;
        o.parameter = param;
        o.from = from;
        o.to = to;
        o.points = points;
        o.transient = transient;
        o.keep = keep;
        o.period_tolerance = period_tolerance;
        o.threads = threads;
        if (!start.is_none()) o.start = ToSection(start, map, "start");
        const OrbitDiagram od =
            RunInterruptible<OrbitDiagram>([&] { return ComputeOrbitDiagram(map, o); });
        py::dict d = Header(map);
        d["parameter"] = param;
        const std::optional<double> pd = od.FirstPeriodDoubling();
        d["first_period_doubling"] = pd ? py::object(py::float_(*pd)) : py::object(py::none());
        std::vector<double> values, periods, states;
        py::list ok, messages;
        for (const OrbitColumn& c : od.columns) {
          values.push_back(c.value);
          periods.push_back(c.ok ? c.period : -1);
          ok.append(c.ok);
          messages.append(c.message);
          for (int k = 0; k < o.keep; ++k) {
            for (int i = 0; i < map.dim(); ++i) {
              states.push_back(c.ok ? c.states[static_cast<std::size_t>(k)][i] : std::nan(""));
            }
          }
        }
        d["values"] = Array(values);
        d["periods"] = Array(periods);
        d["ok"] = ok;
        d["messages"] = messages;
        py::array_t<double> s = Array(states);
        d["states"] =
            s.reshape({static_cast<py::ssize_t>(od.columns.size()),
                       static_cast<py::ssize_t>(o.keep), static_cast<py::ssize_t>(map.dim())});
        return MakeResult("OrbitDiagram", d);
      },
      GAITCONT_COMMON_ARGS, py::arg("param"), py::arg("from_"), py::arg("to"),
      py::arg("points") = OrbitDiagramOptions{}.points,
      py::arg("transient") = OrbitDiagramOptions{}.transient,
      py::arg("keep") = OrbitDiagramOptions{}.keep, py::arg("start") = py::none(),
      py::arg("period_tolerance") = OrbitDiagramOptions{}.period_tolerance, py::arg("threads") = 0,
      R"doc(
The orbit diagram over `param` from `from_` to `to` (`points` values), as `gaitcont orbit`:
each value walked `transient` steps from `start` (default: the model's start), then `keep`
section states kept. Returns a gaitcont.OrbitDiagram: values (n,), periods (n,: 0 none, -1 the
walk failed), ok, messages, states (n, keep, dim; NaN where the walk failed),
first_period_doubling (None when none is seen).
)doc");

  m.def(
      "floor_steps",
      [](const py::object& params, const py::object& model, const py::object& set, double rtol,
         double atol, const std::string& integrator, double max_time, bool anticipate_failures,
         bool stiff_switching, const py::object& guess, double max_height, double tolerance,
         int recovery_steps, double recovery_tolerance) {
        Params p = ResolveParams(params, model, set);
        ReturnMap& map = *p.map;
        ApplyIntegrator(&map, rtol, atol, integrator, max_time, anticipate_failures,
                        stiff_switching);
        FloorStepLimitOptions o;
        o.max_height = max_height;
        o.height_tolerance = tolerance;
        o.recovery_steps = recovery_steps;
        o.recovery_tolerance = recovery_tolerance;
        std::string why;
        if (!o.IsValid(&why))
          throw std::invalid_argument(NameOption(why, {{"height_tolerance", "tolerance"}}));
        if (!map.has_floor_height()) {
          throw std::invalid_argument(fmt::format(
              "model: {} declares no floor-height hook (SwingFootHeight)", map.model_name()));
        }
        const GaitResult g = FindGaitOrThrow(map, guess);
        if (!g.stable()) {
          // As the command: a disturbance of an unstable gait grows, there is no limit.
          const FloquetResult* f = g.floquet();
          throw std::runtime_error(
              f != nullptr && f->ok
                  ? fmt::format("the gait is not stable (max |multiplier| = {:.9g}): a walk "
                                "disturbed from it does not come back",
                                f->max_abs)
                  : fmt::format("the gait's multipliers are not known ({})",
                                f != nullptr ? f->message : "not computed"));
        }
        const FloorStepLimits l = RunInterruptible<FloorStepLimits>(
            [&] { return LargestFloorSteps(map, g.fixed_point.z, o); });
        py::dict d = Header(map);
        d["fixed_point"] = Array(g.fixed_point.z);
        d["ok"] = l.ok();
        d["step_down"] = ToPython(OrderedJson(l.down));
        d["step_up"] = ToPython(OrderedJson(l.up));
        d["walks"] = l.walks;
        return MakeResult("FloorSteps", d);
      },
      GAITCONT_COMMON_ARGS, py::arg("guess") = py::none(),
      py::arg("max_height") = FloorStepLimitOptions{}.max_height,
      py::arg("tolerance") = FloorStepLimitOptions{}.height_tolerance,
      py::arg("recovery_steps") = FloorStepLimitOptions{}.recovery_steps,
      py::arg("recovery_tolerance") = FloorStepLimitOptions{}.recovery_tolerance,
      R"doc(
The largest single step down and step up of the floor the gait recovers from, as `gaitcont
floor-steps`. Returns a gaitcont.FloorSteps: fixed_point, ok (a limit in both directions),
step_down / step_up ({ok, height, bracketed, failed_height, failure, recovery_steps}; height
and recovery_steps None and the reason in failure when no height tried was recovered from),
walks. RuntimeError when no gait is found (there is none to disturb) or the gait is not
stable (a disturbance of it grows).
)doc");
}

}  // namespace gaitcont::python
