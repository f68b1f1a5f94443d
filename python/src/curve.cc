// gaitcont.curve: a fold, period-doubling or Neimark-Sacker curve in two parameters, as
// `gaitcont curve` (apps/gaitcont/curve_cmd.cc).
#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bindings.h"
#include "gaitcont/continuation/bifurcation_curve.h"
#include "gaitcont/io/json.h"

namespace gaitcont::python {

void BindCurve(py::module_& m) {
  const IntegratorOptions io;
  const CurveOptions co;
  m.def(
      "curve",
      [](const py::object& params, const py::object& model, const py::object& set, double rtol,
         double atol, const std::string& integrator, double max_time, bool anticipate_failures,
         bool stiff_switching, const std::string& event, const std::string& param,
         const py::object& from, const py::object& to, const py::object& start_at,
         const std::string& param2, double from2, double to2, double step, double max_step,
         int max_points, double residual_tolerance) {
        Params p = ResolveParams(params, model, set);
        ReturnMap& map = *p.map;
        ApplyIntegrator(&map, rtol, atol, integrator, max_time, anticipate_failures,
                        stiff_switching);
        CurveOptions o;
        o.kind = CurveKindFromString(event, "from_event");
        o.parameter = param;
        o.parameter2 = param2;
        o.from2 = from2;
        o.to2 = to2;
        o.initial_step = step;
        // The default largest step grows to a larger step; one given is kept (and checked).
        o.max_step = max_step == CurveOptions{}.max_step ? std::max(max_step, step) : max_step;
        o.max_points = max_points;
        o.residual_tolerance = residual_tolerance;
        (void)map.GetParameter(param2);
        std::string why;
        if (!o.IsValid(&why)) {
          throw std::invalid_argument(why.rfind("steps", 0) == 0 ? "step, max_step: " + why : why);
        }
        std::optional<double> at;
        double lo = std::nan(""), hi = std::nan("");
        if (!start_at.is_none()) {
          at = Number(start_at, "start_at");
        } else {
          if (from.is_none() || to.is_none()) {
            throw std::invalid_argument(
                "from_, to: give the interval of param where the event lies (or start_at)");
          }
          lo = Number(from, "from_");
          hi = Number(to, "to");
        }
        struct Out {
          std::optional<CurveStart> start;
          std::string why;
          CurveSummary curve;
        };
        const Out out = RunInterruptible<Out>([&] {
          Out r;
          r.start = LocateCurveStart(map, o.kind, param, lo, hi, at, &r.why);
          if (r.start) r.curve = ContinueBifurcationCurve(map, *r.start, o);
          return r;
        });
        py::dict d;
        d["model"] = std::string(map.model_name());
        d["params"] = ParamsDict(map);
        d["section"] = map.section_names();
        // No start: the summary of a curve that did not start (the same fields as one that
        // did, with no points), its message saying why.
        CurveSummary none;
        if (!out.start) {
          none.kind = o.kind;
          none.parameter = param;
          none.parameter2 = param2;
          none.termination = none.backward.termination = none.forward.termination =
              CurveTermination::kStartFailed;
          none.message = none.backward.message = none.forward.message = out.why;
        }
        const CurveSummary& c = out.start ? out.curve : none;
        const OrderedJson j = c;
        py::dict from_json = ToPythonDict(j);
        for (auto item : from_json) {
          const std::string key = py::str(item.first);
          if (key != "points") d[item.first] = item.second;
        }
        // The points as a table and arrays (the JSON's point list is not repeated).
        const std::vector<std::string> columns = {
            param, param2, "speed", "period", "step_length", "critical_abs", "arclength"};
        std::vector<double> table, z;
        std::vector<Multiplier> critical;
        std::vector<const std::vector<Multiplier>*> mus;
        py::list labels;
        const auto nan = std::nan("");
        for (const CurvePoint& pt : c.points) {
          const double row[] = {pt.p1,
                                pt.p2,
                                pt.figures.speed,
                                pt.figures.period,
                                pt.figures.step_length,
                                pt.critical.abs,
                                pt.arclength};
          for (double v : row) table.push_back(std::isfinite(v) ? v : nan);
          for (Eigen::Index k = 0; k < pt.z.size(); ++k) z.push_back(pt.z[k]);
          critical.push_back(pt.critical);
          mus.push_back(&pt.multipliers);
          labels.append(pt.label);
        }
        d["points"] = MakeTable("Table", columns, table);
        d["z"] = Array2(c.points.size(), static_cast<std::size_t>(map.dim()), z);
        d["critical"] = ComplexArray(critical);
        auto [mu, mu_abs] = MultiplierArrays(mus, static_cast<std::size_t>(map.dim()));
        d["multipliers"] = mu;  // the JSON's per-point multipliers, as for a branch
        d["multipliers_abs"] = mu_abs;
        d["labels"] = labels;
        d["seconds"] = c.seconds;
        d["brief"] = c.BriefReport();
        d["report"] = c.FullReport();
        return MakeResult("Curve", d);
      },
      py::arg("params") = py::none(), py::kw_only(), py::arg("model") = py::none(),
      py::arg("set") = py::none(), py::arg("rtol") = io.rtol, py::arg("atol") = io.atol,
      py::arg("integrator") = std::string(ToString(io.method)), py::arg("max_time") = io.max_time,
      py::arg("anticipate_failures") = io.anticipate_failures,
      py::arg("stiff_switching") = io.stiff_switching, py::arg("from_event"), py::arg("param"),
      py::arg("from_") = py::none(), py::arg("to") = py::none(), py::arg("start_at") = py::none(),
      py::arg("param2"), py::arg("from2"), py::arg("to2"), py::arg("step") = co.initial_step,
      py::arg("max_step") = co.max_step, py::arg("max_points") = co.max_points,
      py::arg("residual_tolerance") = co.residual_tolerance,
      R"doc(
Follows a bifurcation of the gaits in two parameters, as `gaitcont curve` (same numbers as its
--json): from_event 'fold' | 'pd' | 'ns'; the start is the first such event on the branch in
param over [from_, to] (or the gait at param = start_at), corrected onto the curve, which is
followed both ways while param2 stays in [from2, to2]. params, model, set, rtol, atol,
integrator, max_time: as for gaitcont.gait.

Returns a gaitcont.Curve: kind, parameter, parameter2, usable, termination, message, backward /
forward ({termination, message, [outcome]}), points (gaitcont.Table: param, param2, speed,
period, step_length, critical_abs, arclength), z (n, dim), critical (complex (n,): the
multiplier at +1 / -1 or the pair's upper one), multipliers / multipliers_abs (complex (n, dim),
(n, dim): each point's, largest first), labels (codimension-two labels, '' for none),
map_evaluations, seconds, brief / report.
)doc");
}

}  // namespace gaitcont::python
