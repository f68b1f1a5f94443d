// gaitcont.gait: the periodic gait (fixed point, figures, Floquet multipliers), as
// `gaitcont gait` (apps/gaitcont/gait.cc).
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bindings.h"
#include "gaitcont/continuation/gait_finder.h"
#include "gaitcont/io/report.h"
#include "gaitcont/poincare/walk.h"

namespace gaitcont::python {

namespace {

// The arrays of one Floquet computation (None when it was not made or failed).
void AddFloquet(py::dict& d, const char* suffix, const std::optional<FloquetResult>& f) {
  const bool ok = f.has_value() && f->ok;
  d[py::str(fmt::format("multipliers_{}", suffix))] =
      ok ? py::object(ComplexArray(f->multipliers)) : py::object(py::none());
  d[py::str(fmt::format("multipliers_abs_{}", suffix))] =
      ok ? py::object(AbsArray(f->multipliers)) : py::object(py::none());
  d[py::str(fmt::format("jacobian_{}", suffix))] =
      ok ? py::object(Array(f->jacobian)) : py::object(py::none());
}

}  // namespace

py::object GaitObject(const ReturnMap& map, const GaitResult& g, const std::string& solver,
                      const std::string& floquet, py::object trajectory) {
  const GaitRunInfo info{solver, floquet};
  // The fields of `gaitcont gait --json`, less the version (the module's __version__).
  py::dict d = ToPythonDict(WithMonitorNames(GaitView{map, g, info}, map));
  Pop(d, "version");
  const bool ok = g.converged;
  // The JSON writes these only for a gait; here they are always there, None without one.
  for (const char* key : {"input_work", "invariant_drift"}) {
    if (!d.contains(key)) d[key] = py::none();
  }
  // Arrays where the JSON has lists.
  d["fixed_point"] = ok ? py::object(Array(g.fixed_point.z)) : py::object(py::none());
  d["residual_history"] = Array(ok ? g.fixed_point.residual_history : std::vector<double>{});
  const FloquetResult* fl = g.floquet();
  const bool have = ok && fl != nullptr && fl->ok;
  const std::vector<Multiplier> none;
  d["multipliers"] = ComplexArray(have ? fl->multipliers : none);
  d["multipliers_abs"] = AbsArray(have ? fl->multipliers : none);
  AddFloquet(d, "exact", g.floquet_exact);
  AddFloquet(d, "fd", g.floquet_fd);
  // Beyond the JSON: what ended a homotopy attempt's branch, the solve time, the trajectory
  // and the reports.
  const py::list attempts = d["attempts"].cast<py::list>();
  for (std::size_t i = 0; i < g.attempts.size(); ++i) {
    attempts[i].cast<py::dict>()["end"] = g.attempts[i].end;
  }
  d["solve_seconds"] = g.fixed_point.seconds;
  d["trajectory"] = std::move(trajectory);
  d["report"] = GaitReportText(map, g, info);
  d["solver_report"] = g.fixed_point.FullReport();
  return MakeResult("Gait", d);
}

void BindGait(py::module_& m) {
  const GaitOptions go;
  const FixedPointOptions& defaults = go.fixed_point;
  const IntegratorOptions io;
  m.def(
      "gait",
      [](const py::object& params, const py::object& model, const py::object& set, double rtol,
         double atol, const std::string& integrator, double max_time, bool anticipate_failures,
         bool stiff_switching, const py::object& guess, const std::string& solver,
         const std::string& floquet, int warmup_steps, double warmup_tolerance, int max_iterations,
         double residual_tolerance, const std::string& jacobian, double fd_relative_step,
         bool trajectory, double sample_dt, int period, const py::object& strategies) {
        if (floquet != "fd" && floquet != "exact" && floquet != "both") {
          throw std::invalid_argument(
              fmt::format("floquet: '{}' is not allowed: one of fd, exact, both", floquet));
        }
        if (jacobian != "fd" && jacobian != "exact") {
          throw std::invalid_argument(
              fmt::format("jacobian: '{}' is not allowed: one of fd, exact", jacobian));
        }
        Params p = ResolveParams(params, model, set);
        ReturnMap& map = *p.map;
        ApplyIntegrator(&map, rtol, atol, integrator, max_time, anticipate_failures,
                        stiff_switching);
        GaitFinderOptions fo;
        GaitOptions& o = fo.gait;
        if (period < 1 || period > 8) {
          throw std::invalid_argument(
              fmt::format("period: {} is out of range: allowed 1..8", period));
        }
        fo.period = period;
        o.fixed_point.solver = FixedPointSolverTypeFromString(solver);
        if (!guess.is_none()) o.fixed_point.initial_guess = ToSection(guess, map, "guess");
        o.fixed_point.warmup_steps = warmup_steps;
        o.fixed_point.warmup_tolerance = warmup_tolerance;
        o.fixed_point.max_iterations = max_iterations;
        o.fixed_point.residual_tolerance = residual_tolerance;
        o.fixed_point.jacobian =
            jacobian == "exact" ? JacobianMethod::kExact : JacobianMethod::kFiniteDifference;
        o.fixed_point.fd_relative_step = fd_relative_step;
        std::string why;
        if (!o.fixed_point.IsValid(&why)) throw std::invalid_argument(why);
        o.floquet_fd = floquet != "exact";
        o.floquet_exact = floquet != "fd";
        WalkOptions wo;
        wo.steps = 1;
        wo.sample_dt = sample_dt;
        if (!wo.IsValid(&why)) throw std::invalid_argument(why);
        const auto columns = [&] {
          std::vector<std::string> c{"t"};
          for (const auto& name : map.trajectory_columns()) c.push_back(name);
          return c;
        }();
        std::vector<double> rows;
        // A list of names, or the command line's comma-separated string.
        if (!strategies.is_none())
          SetGaitStrategies(NameList(strategies, "strategies"), "strategies", "guess=", &fo);
        const GaitResult g = RunInterruptible<GaitResult>([&] {
          GaitResult r = FindGait(map, fo);
          if (trajectory && r.converged) {
            wo.steps = r.period;
            const TrajectorySink sink = [&rows](double t, const std::vector<double>& row) {
              rows.push_back(t);
              rows.insert(rows.end(), row.begin(), row.end());
            };
            (void)Walk(map, r.fixed_point.z, wo, &sink);
          }
          return r;
        });
        py::object traj = py::none();
        if (trajectory && g.converged) traj = MakeTable("Trajectory", columns, rows);
        return GaitObject(map, g, solver, floquet, traj);
      },
      py::arg("params") = py::none(), py::kw_only(), py::arg("model") = py::none(),
      py::arg("set") = py::none(), py::arg("rtol") = io.rtol, py::arg("atol") = io.atol,
      py::arg("integrator") = std::string(ToString(io.method)), py::arg("max_time") = io.max_time,
      py::arg("anticipate_failures") = io.anticipate_failures,
      py::arg("stiff_switching") = io.stiff_switching, py::arg("guess") = py::none(),
      py::arg("solver") = std::string(ToString(defaults.solver)), py::arg("floquet") = "both",
      py::arg("warmup_steps") = defaults.warmup_steps,
      py::arg("warmup_tolerance") = defaults.warmup_tolerance,
      py::arg("max_iterations") = defaults.max_iterations,
      py::arg("residual_tolerance") = defaults.residual_tolerance, py::arg("jacobian") = "fd",
      py::arg("fd_relative_step") = defaults.fd_relative_step, py::arg("trajectory") = true,
      py::arg("sample_dt") = 0.005, py::arg("period") = 1, py::arg("strategies") = py::none(),
      R"doc(
The periodic gait: fixed point z* just after heel strike, figures, Floquet multipliers.

As `gaitcont gait` (same defaults, same numbers as its --json to the last digit).
params: None (Table I), a gaitcont.Params, a dict or a YAML file path; model: a model name;
set: {name: value} overrides (as --set). rtol, atol, integrator ('dop853' | 'dopri5'),
max_time: the stance integration; anticipate_failures=False integrates a failing step on to
the failure itself (as --no-anticipation); stiff_switching=False integrates every stance with
DOP853 alone (as --no-stiff-switching). guess: initial fixed point (sequence of the section's
dimension; default: the gait finder's strategies, homotopy from the model's reference gait,
then walking warmup_steps steps from its start, then a multi-start). solver: 'newton' |
'ceres'; floquet: 'fd' | 'exact' | 'both'; jacobian ('fd' | 'exact'), warmup_steps,
warmup_tolerance, max_iterations, residual_tolerance, fd_relative_step: FixedPointOptions.
trajectory: also sample one step of the gait every sample_dt s (a period-k gait: k steps).
period: k for period-k gaits (fixed points of the k-th iterate). strategies: the gait
finder's strategies to use (a subset of 'guess', 'homotopy', 'warmup', 'multistart'; default
all, tried in that order).

Returns a gaitcont.Gait: converged, fixed_point (dim,) or None, section (names), residual
(None unless converged), iterations, found_by (the strategy, or None), attempts (list of dicts:
strategy, detail, found, message, end, map_evaluations), period_steps,
period, step_length, speed, specific_resistance, alpha, thetaH_dot_min, impact_energy_loss,
input_work, invariant_drift (None unless converged), multipliers (complex (dim,), largest
modulus first; exact when computed, else fd), multipliers_abs (dim,), max_multiplier_abs,
stable, multipliers_exact / multipliers_fd (complex (dim,) or None), multipliers_abs_exact /
_fd, jacobian_exact / jacobian_fd ((dim, dim) DP(z*) or None), termination, message,
map_evaluations, residual_history (iterations+1,), trajectory (gaitcont.Trajectory (n, 12):
t, theta1, theta2, theta3, dtheta1, dtheta2, dtheta3, u1, u2, E, Xg, Zg for torso_biped; or
None), params (dict), report (the command line's text), solver_report (the solver's
FullReport). Bad input raises ValueError naming the field.
)doc");
}

}  // namespace gaitcont::python
