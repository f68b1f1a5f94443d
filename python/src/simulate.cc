// gaitcont.simulate: walk N steps with the dense trajectory, as `gaitcont simulate`
// (apps/gaitcont/simulate.cc).
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bindings.h"
#include "gaitcont/io/report.h"
#include "gaitcont/poincare/walk.h"

namespace gaitcont::python {

namespace {

// Columns of Walk.steps, as the keys of `gaitcont simulate --json`'s step records.
std::vector<std::string> StepColumns(const ReturnMap& map) {
  std::vector<std::string> columns = {
      "period",      "step_length",         "contact_step_length",  "speed",
      "input_work",  "specific_resistance", "energy_before_impact", "energy_after_impact",
      "alpha",       "strike_rate",         "impact_energy_loss",   "invariant_drift",
      "monitor_min", "rhs_evaluations",     "failure_time"};
  for (auto& c : columns) {
    if (c == "monitor_min") c = std::string(map.monitor().name) + "_min";
  }
  return columns;
}

}  // namespace

void BindSimulate(py::module_& m) {
  const WalkOptions wo;
  const IntegratorOptions io;
  m.def(
      "simulate",
      [](const py::object& params, const py::object& model, const py::object& set, double rtol,
         double atol, const std::string& integrator, double max_time, bool anticipate_failures,
         bool stiff_switching, int steps, const py::object& initial, double sample_dt,
         bool trajectory) {
        Params p = ResolveParams(params, model, set);
        ReturnMap& map = *p.map;
        ApplyIntegrator(&map, rtol, atol, integrator, max_time, anticipate_failures,
                        stiff_switching);
        const SectionVector z0 =
            initial.is_none() ? map.DefaultStart() : ToSection(initial, map, "initial");
        WalkOptions o;
        o.steps = steps;
        o.sample_dt = sample_dt;
        std::string why;
        if (!o.IsValid(&why)) throw std::invalid_argument(why);
        // At most kMaxTrajectoryRows rows, as `gaitcont simulate --csv`, estimated before the
        // walk and counted during it.
        auto too_many = [&](double n, const std::string& detail) {
          return std::invalid_argument(fmt::format(
              "sample_dt: {} with steps {} gives {:.3g} trajectory rows{}: allowed at most "
              "{:.0e} (raise sample_dt, lower steps, or trajectory=False)",
              o.sample_dt, o.steps, n, detail, kMaxTrajectoryRows));
        };
        if (trajectory) {
          if (const auto beyond = TrajectoryBeyondLimit(map, z0, o)) {
            throw too_many(beyond->rows,
                           fmt::format(" (a step lasts about {:.3g} s)", beyond->step_duration));
          }
        }
        std::vector<double> rows;
        double count = 0;
        const TrajectorySink sink = [&](double t, const std::vector<double>& row) {
          if (++count > kMaxTrajectoryRows) throw too_many(count, " at least");
          rows.push_back(t);
          rows.insert(rows.end(), row.begin(), row.end());
        };
        const WalkResult w = RunInterruptible<WalkResult>(
            [&] { return Walk(map, z0, o, trajectory ? &sink : nullptr); });

        const double nan = std::numeric_limits<double>::quiet_NaN();
        const std::size_t n = w.steps.size();
        const auto dim = static_cast<std::size_t>(map.dim());
        std::vector<double> table, before, after;
        py::list outcomes, messages;
        for (const StepRecord& r : w.steps) {
          const bool ok = r.ok();
          const bool ran = ok || r.rhs_evaluations > 0;
          const double values[] = {ok ? r.duration : nan,
                                   ok ? r.figures.step_length : nan,
                                   ok ? r.figures.contact_step_length : nan,
                                   ok ? r.speed() : nan,
                                   ok ? r.input_work : nan,
                                   ok ? r.specific_resistance() : nan,
                                   ok ? r.figures.energy_minus : nan,
                                   ok ? r.figures.energy_plus : nan,
                                   ok ? r.figures.alpha : nan,
                                   ok ? r.strike_rate : nan,
                                   ok ? r.impact_energy_loss() : nan,
                                   ran ? r.invariant_drift : nan,
                                   ran ? r.min_monitor : nan,
                                   static_cast<double>(r.rhs_evaluations),
                                   ok ? nan : r.duration};
          table.insert(table.end(), std::begin(values), std::end(values));
          for (std::size_t i = 0; i < dim; ++i) {
            before.push_back(r.z_start[static_cast<Eigen::Index>(i)]);
            after.push_back(ok ? r.z_next[static_cast<Eigen::Index>(i)] : nan);
          }
          outcomes.append(std::string(ToString(r.outcome)));
          messages.append(r.message);
        }
        // The fields of `gaitcont simulate --json`, less the version (the module's
        // __version__); its list of step records becomes the arrays and the table below.
        py::dict d = ToPythonDict(WithMonitorNames(WalkView{map, z0, w}, map));
        Pop(d, "version");
        d["initial"] = Array(z0);
        d["outcomes"] = outcomes;
        d["messages"] = messages;
        d["z_before"] = Array2(n, dim, before);
        d["z_after"] = Array2(n, dim, after);
        d["steps"] = MakeTable("Table", StepColumns(map), table);
        if (trajectory) {
          std::vector<std::string> columns{"t"};
          for (const auto& c : map.trajectory_columns()) columns.push_back(c);
          d["trajectory"] = MakeTable("Trajectory", columns, rows);
        } else {
          d["trajectory"] = py::none();
        }
        d["report"] = WalkReportText(map, w);
        return MakeResult("Walk", d);
      },
      py::arg("params") = py::none(), py::kw_only(), py::arg("model") = py::none(),
      py::arg("set") = py::none(), py::arg("rtol") = io.rtol, py::arg("atol") = io.atol,
      py::arg("integrator") = std::string(ToString(io.method)), py::arg("max_time") = io.max_time,
      py::arg("anticipate_failures") = io.anticipate_failures,
      py::arg("stiff_switching") = io.stiff_switching, py::arg("steps") = wo.steps,
      py::arg("initial") = py::none(), py::arg("sample_dt") = wo.sample_dt,
      py::arg("trajectory") = true,
      R"doc(
Walks `steps` steps from the section state `initial` (default: the model's start), as
`gaitcont simulate` (same numbers as its --json; with trajectory=True as when it writes --csv).

params, model, set, rtol, atol, integrator, max_time: as for gaitcont.gait. sample_dt: the
trajectory's sampling interval (s). trajectory=False skips the dense trajectory.

Returns a gaitcont.Walk: completed (all steps ended in a heel strike), total_time, initial
(dim,), outcomes / messages (one str per step record: the completed steps, then the failed one
if any), z_before / z_after ((s, dim); NaN after a failed step), steps (gaitcont.Table (s, 15):
period, step_length, contact_step_length, speed, input_work, specific_resistance,
energy_before_impact, energy_after_impact, alpha, strike_rate (d/dt of the guard at the heel
strike), impact_energy_loss, invariant_drift, thetaH_dot_min, rhs_evaluations, failure_time
(the time into a failed step at which it failed); NaN where a step has no value: a failed
step has no period, a completed one no failure_time), trajectory
(gaitcont.Trajectory (n, 12) for torso_biped: t, theta1, theta2, theta3, dtheta1, dtheta2,
dtheta3, u1, u2, E, Xg, Zg, time continuous and Xg absolute across steps; or None), section,
params, report (the command line's per-step table). A failing walker is not an error.
)doc");
}

}  // namespace gaitcont::python
