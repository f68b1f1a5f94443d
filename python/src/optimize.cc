// gaitcont.optimize: the fastest stable gait over named parameters at fixed tan(phi), as
// `gaitcont optimize` (apps/gaitcont/optimize_cmd.cc).
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bindings.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/io/specs.h"
#include "gaitcont/optimize/gait_optimizer.h"

namespace gaitcont::python {

namespace {

// vars as "psi,R" or ["psi", "R"].
std::vector<std::string> Names(const py::object& vars) {
  if (py::isinstance<py::str>(vars)) return ParseNameList(vars.cast<std::string>(), "vars");
  std::string text;
  for (const py::handle h : vars) {
    if (!py::isinstance<py::str>(h)) throw std::invalid_argument("vars: expected parameter names");
    // (Two appends: g++ 12 misreads `(cond ? "" : ",") + string` here as an overlapping
    // memcpy, -Wrestrict.)
    if (!text.empty()) text += ',';
    text += h.cast<std::string>();
  }
  return ParseNameList(text, "vars");  // none empty, none repeated
}

// bounds as "psi=-0.3:0.3,R=0:0.5" or {"psi": (-0.3, 0.3), "R": (0, 0.5)}.
std::vector<OptimizationVariable> Bounds(const py::object& bounds) {
  if (bounds.is_none()) return {};
  if (py::isinstance<py::str>(bounds)) return ParseBounds(bounds.cast<std::string>(), "bounds");
  if (!py::isinstance<py::dict>(bounds)) {
    throw std::invalid_argument(
        "bounds: expected {NAME: (LOWER, UPPER)} or 'NAME=LOWER:UPPER,...'");
  }
  std::vector<OptimizationVariable> out;
  for (const auto& [k, v] : bounds.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) throw std::invalid_argument("bounds: names must be strings");
    const std::string name = k.cast<std::string>();
    const bool pair = !py::isinstance<py::str>(v) && py::hasattr(v, "__len__") && py::len(v) == 2;
    std::vector<double> lu;
    if (pair) {
      for (const py::handle x : v) {
        double value = 0.0;
        std::string why;
        if (!AsNumber(x, &value, &why)) break;
        lu.push_back(value);
      }
    }
    if (lu.size() != 2) {
      throw std::invalid_argument(
          fmt::format("bounds: {} must be a pair of numbers (lower, upper)", name));
    }
    out.push_back({name, lu[0], lu[1]});
  }
  return out;
}

bool HasMultipliers(const GaitResult& g) {
  const FloquetResult* f = g.floquet();
  return g.converged && f != nullptr && f->ok;
}

}  // namespace

void BindOptimize(py::module_& m) {
  const GaitOptimizationOptions go;
  const OptimizerOptions& oo = go.optimizer;
  const IntegratorOptions io;
  m.def(
      "optimize",
      [](const py::object& params, const py::object& model, const py::object& set, double rtol,
         double atol, const std::string& integrator, double max_time, bool anticipate_failures,
         bool stiff_switching, const py::object& vars, const py::object& bounds,
         const std::string& algorithm, double margin, const py::object& min_monitor,
         const std::string& objective, double target_speed, double speed_tolerance,
         int max_evaluations, int max_local_evaluations, double xtol, unsigned long seed,
         double max_seconds, bool polish, double initial_step, double polish_initial_step,
         int cache_size, bool cold_retry) {
        Params p = ResolveParams(params, model, set);
        ReturnMap& map = *p.map;
        ApplyIntegrator(&map, rtol, atol, integrator, max_time, anticipate_failures,
                        stiff_switching);
        GaitOptimizationOptions o;
        const std::vector<std::string> names =
            vars.is_none() ? std::vector<std::string>{} : Names(vars);
        CheckParameterNames(map, names, "vars");
        o.variables = ResolveVariables(map, names, Bounds(bounds), "vars", "bounds");
        CheckVariables(map, o.variables, "bounds");
        o.optimizer.algorithm = OptimizationAlgorithmFromString(algorithm);
        o.optimizer.polish = polish;
        o.margin = margin;
        if (!min_monitor.is_none()) o.min_monitor = Number(min_monitor, "min_monitor");
        o.objective = GaitObjectiveFromString(objective);
        o.target_speed = target_speed;
        o.speed_tolerance = speed_tolerance;
        if (o.objective != GaitObjective::kSpecificResistance && !std::isnan(target_speed)) {
          throw std::invalid_argument(
              "target_speed: allowed only with objective='specific_resistance'");
        }
        o.optimizer.max_global_evaluations = max_evaluations;
        o.optimizer.max_local_evaluations = max_local_evaluations;
        o.optimizer.xtol = xtol;
        o.optimizer.seed = seed;
        o.optimizer.max_seconds = max_seconds;
        o.optimizer.initial_step = initial_step;
        o.optimizer.polish_initial_step = polish_initial_step;
        o.cache_size = cache_size;
        o.cold_retry = cold_retry;
        std::string why;
        if (!o.IsValid(&why)) {
          throw std::invalid_argument(
              NameOption(why, {{"optimizer.max_global_evaluations", "max_evaluations"},
                               {"optimizer.max_local_evaluations", "max_local_evaluations"},
                               {"optimizer.xtol", "xtol"},
                               {"optimizer.max_seconds", "max_seconds"},
                               {"variables", "vars"}}));
        }
        // The optimiser does not watch the stop request itself: once it is set every gait
        // solve fails at once, but NLopt would go on through the whole evaluation budget
        // (seconds to minutes). Throwing from the progress callback (called after every
        // evaluation, inside the NLopt callback) force-stops the run; the result is
        // discarded by RunInterruptible anyway.
        o.optimizer.progress = [](const OptimizerProgress&) {
          if (InterruptRequested()) throw std::runtime_error("interrupted");
        };
        const GaitOptimizationSummary s =
            RunInterruptible<GaitOptimizationSummary>([&] { return OptimizeGait(map, o); });

        // The fields of `gaitcont optimize --json`, less the version (the module's
        // __version__) and the integrator (the keyword arguments).
        py::dict d = ToPythonDict(WithMonitorNames(GaitOptimizationView{map, s}, map));
        Pop(d, "version");
        Pop(d, "integrator");
        const bool ok = s.feasible_found && s.gait.converged;
        // Bounds as (lower, upper) pairs; arrays where the JSON has lists.
        py::dict pairs;
        for (const auto& [name, pair] : d["bounds"].cast<py::dict>()) {
          pairs[name] = py::tuple(py::reinterpret_borrow<py::object>(pair));
        }
        d["bounds"] = pairs;
        d["x"] = ok ? py::object(Array(s.optimum)) : py::object(py::none());
        const std::vector<Multiplier> none;
        const std::vector<Multiplier>& mus =
            ok && HasMultipliers(s.gait) ? s.gait.floquet()->multipliers : none;
        d["multipliers"] = ComplexArray(mus);
        d["multipliers_abs"] = AbsArray(mus);
        d["fixed_point"] = ok ? py::object(Array(s.gait.fixed_point.z)) : py::object(py::none());
        // Beyond the JSON: timings, the gaits as objects and the reports.
        const py::list phases = d["phases"].cast<py::list>();
        for (std::size_t i = 0; i < s.optimizer.phases.size(); ++i) {
          phases[i].cast<py::dict>()["seconds"] = s.optimizer.phases[i].seconds;
        }
        d["seconds"] = s.seconds;
        // The optimum's gait as a gaitcont.Gait, reported with the optimum's parameters.
        if (ok) {
          auto at = map.Clone();
          std::vector<std::pair<std::string, double>> values;
          for (std::size_t i = 0; i < s.variables.size(); ++i)
            values.emplace_back(s.variables[i].name, s.optimum[i]);
          at->SetParameters(values, {});
          d["gait"] = GaitObject(*at, s.gait, "newton", "exact", py::none());
        } else {
          d["gait"] = py::none();
        }
        d["start_gait"] = GaitObject(map, s.start_gait, "newton", "exact", py::none());
        d["brief"] = s.BriefReport();
        d["report"] = s.FullReport();
        return MakeResult("Optimization", d);
      },
      py::arg("params") = py::none(), py::kw_only(), py::arg("model") = py::none(),
      py::arg("set") = py::none(), py::arg("rtol") = io.rtol, py::arg("atol") = io.atol,
      py::arg("integrator") = std::string(ToString(io.method)), py::arg("max_time") = io.max_time,
      py::arg("anticipate_failures") = io.anticipate_failures,
      py::arg("stiff_switching") = io.stiff_switching, py::arg("vars") = py::none(),
      py::arg("bounds") = py::none(), py::arg("algorithm") = std::string(ToString(oo.algorithm)),
      py::arg("margin") = go.margin, py::arg("min_monitor") = py::none(),
      py::arg("objective") = "speed", py::arg("target_speed") = go.target_speed,
      py::arg("speed_tolerance") = go.speed_tolerance,
      py::arg("max_evaluations") = oo.max_global_evaluations,
      py::arg("max_local_evaluations") = oo.max_local_evaluations, py::arg("xtol") = oo.xtol,
      py::arg("seed") = oo.seed, py::arg("max_seconds") = oo.max_seconds,
      py::arg("polish") = oo.polish, py::arg("initial_step") = oo.initial_step,
      py::arg("polish_initial_step") = oo.polish_initial_step,
      py::arg("cache_size") = go.cache_size, py::arg("cold_retry") = go.cold_retry,
      R"doc(
Optimises the period-1 gait over named parameters (default: the model's design variables;
torso_biped: psi in [-0.3, 0.3] rad, R in [0, 0.5] m), stable with a margin and with the
model's monitor above its threshold, as `gaitcont optimize` (same numbers as its --json to the
last digit).

params, model, set, rtol, atol, integrator, max_time: as for gaitcont.gait. vars: names
("psi,R" or a list; None: the model's); bounds: {"psi": (-0.3, 0.3)} or
"psi=-0.3:0.3,R=0:0.5" (other names need bounds); algorithm: 'cobyla' | 'direct-l' | 'mlsl' |
'isres'; margin; min_monitor (the least stance minimum of the model's monitor; None: its
threshold, torso_biped 0.05 rad/s; -inf drops it); objective: 'speed' | 'stability_margin' |
'specific_resistance' (with target_speed in m/s, within speed_tolerance); max_evaluations (global phase), max_local_evaluations, xtol, seed,
max_seconds, polish (False: --no-polish), initial_step, polish_initial_step, cache_size,
cold_retry: GaitOptimizationOptions / OptimizerOptions.

Returns a gaitcont.Optimization with the keys of the command line's JSON: vars, bounds
({name: (lower, upper)}), algorithm, seed, margin, min_<monitor> (torso_biped:
min_thetaH_dot), usable, termination,
message, optimum ({name: value} or None), x (optimum as an array (nvars,)), speed,
max_multiplier_abs, stable, multipliers (complex (dim,)), multipliers_abs, <monitor>_min,
period, step_length, specific_resistance, fixed_point (dim,), start, start_clamped,
start_converged, start_feasible, start_speed, start_max_multiplier_abs, gain, evaluations,
feasible_evaluations, undefined_evaluations, gait_solves, warm_starts, warm_start_failures,
cold_starts, inadmissible_points, map_evaluations, phases (list of dicts), seconds, notes,
params; plus gait / start_gait (gaitcont.Gait of the optimum / the start), brief and report
(BriefReport / FullReport).
)doc");
}

}  // namespace gaitcont::python
