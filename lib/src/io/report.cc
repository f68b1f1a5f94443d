#include "gaitcont/io/report.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace gaitcont {

namespace {

using Json = nlohmann::ordered_json;

// Finite numbers as they are; anything else as null (never NaN in the output).
Json Num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json ParamsJson(const ReturnMap& map) {
  Json p = Json::object();
  for (const auto& info : map.parameter_info()) p[info.name] = Num(map.GetParameter(info.name));
  for (const auto& c : map.choice_info()) p[c.name] = map.GetChoice(c.name);
  return p;
}

Json VectorJson(const SectionVector& z) {
  Json a = Json::array();
  for (int i = 0; i < z.size(); ++i) a.push_back(Num(z[i]));
  return a;
}

Json MultipliersJson(const FloquetResult& f) {
  Json a = Json::array();
  for (const auto& m : f.multipliers) a.push_back({{"re", Num(m.re)}, {"im", Num(m.im)}, {"abs", Num(m.abs)}});
  return a;
}

std::string MultipliersText(const FloquetResult& f) {
  if (!f.ok) return "  (not available: " + f.message + ")\n";
  std::string out;
  for (const auto& m : f.multipliers) {
    out += fmt::format("  {:+.12f} {:+.12f}i   |mu| = {:.12f}\n", m.re, m.im, m.abs);
  }
  return out;
}

// The gait finder's strategies, one line each.
std::string SearchText(const GaitResult& g) {
  if (g.attempts.empty()) return "";
  std::string out = "Gait search (strategies in order)\n";
  for (const auto& a : g.attempts) {
    out += fmt::format("  {:<10} {:<5} {}{}{}\n", ToString(a.strategy), a.found ? "FOUND" : "no",
                       a.detail, a.detail.empty() ? "" : ": ", a.message);
  }
  return out + "\n";
}

Json AttemptsJson(const GaitResult& g) {
  Json a = Json::array();
  for (const auto& t : g.attempts) {
    a.push_back({{"strategy", std::string(ToString(t.strategy))},
                 {"detail", t.detail},
                 {"found", t.found},
                 {"message", t.message},
                 {"map_evaluations", t.map_evaluations}});
  }
  return a;
}

}  // namespace

std::string ParametersText(const ReturnMap& map) {
  std::string out;
  for (const auto& info : map.parameter_info()) {
    out += fmt::format("  {:<6} = {:<10} {:<7} {}\n", info.name,
                       FormatDouble(map.GetParameter(info.name)), info.unit, info.description);
  }
  for (const auto& c : map.choice_info()) {
    out += fmt::format("  {:<6} = {:<10} {:<7} {}\n", c.name, map.GetChoice(c.name), "", c.description);
  }
  return out;
}

std::string GaitReportText(const ReturnMap& map, const GaitResult& g, const GaitRunInfo& info) {
  std::string out = fmt::format("gaitcont {} — periodic gait of model {}\n\nParameters\n{}\n",
                                GAITCONT_VERSION, map.model_name(), ParametersText(map));
  const auto names = map.section_names();
  if (!g.converged) {
    out += g.period > 1 ? fmt::format("NO PERIOD-{} GAIT FOUND\n", g.period) : "NO GAIT FOUND\n";
    out += SearchText(g);
    if (g.attempts.empty()) {
      out += fmt::format("  {}: {}\n\n", ToString(g.fixed_point.termination), g.fixed_point.message);
      out += g.fixed_point.FullReport();
    }
    return out;
  }
  out += fmt::format("Fixed point (section: {})\n", map.section_description());
  for (int i = 0; i < g.fixed_point.z.size(); ++i) {
    out += fmt::format("  {:<10} = {:+.15f}\n", names[i], g.fixed_point.z[i]);
  }
  out += fmt::format("  residual ||P(z) - z||_inf = {:.2e}\n\n", g.fixed_point.residual);
  const GaitFigures& f = g.figures;
  out += "Gait figures\n";
  out += fmt::format("  period T              = {:.12f}\n", f.period);
  out += fmt::format("  step length dX_g      = {:.12f}\n", f.step_length);
  out += fmt::format("  speed v               = {:.12f}\n", f.speed);
  out += fmt::format("  specific resistance   = {:.12f}\n", f.specific_resistance);
  out += fmt::format("  alpha (half leg angle)= {:.12f}\n", f.alpha);
  out += fmt::format("  min thetadot_H        = {:.12f}\n", f.thetaH_dot_min);
  out += fmt::format("  impact energy loss    = {:.12f}\n", f.impact_energy_loss);
  out += fmt::format("  invariant drift       = {:.2e}\n\n", f.invariant_drift);
  if (g.floquet_exact) out += "Floquet multipliers (exact: variational equations + saltation)\n" + MultipliersText(*g.floquet_exact);
  if (g.floquet_fd) out += "Floquet multipliers (central finite differences)\n" + MultipliersText(*g.floquet_fd);
  if (g.floquet_exact && g.floquet_fd && g.floquet_exact->ok && g.floquet_fd->ok) {
    out += fmt::format("  max |exact - fd| of DP = {:.2e}\n",
                       (g.floquet_exact->jacobian - g.floquet_fd->jacobian).lpNorm<Eigen::Infinity>());
  }
  const FloquetResult* fl = g.floquet();
  out += fmt::format("\nVerdict: {} (max |multiplier| = {:.12f})\n\n",
                     fl == nullptr ? "stability not computed"
                                   : (g.stable() ? "STABLE periodic gait" : "UNSTABLE periodic gait"),
                     g.max_multiplier_abs());
  out += SearchText(g);
  if (!g.other_gaits.empty()) {
    out += fmt::format("Other gaits at these parameters ({})\n", g.other_gaits.size());
    for (const auto& o : g.other_gaits) {
      std::string z;
      for (int i = 0; i < o.fixed_point.z.size(); ++i) {
        z += fmt::format("{}{:+.9f}", i ? ", " : "", o.fixed_point.z[i]);
      }
      out += fmt::format("  z* = ({}): speed {:.9f}, period {:.9f}, max |mu| = {:.9f} ({})\n", z,
                         o.figures.speed, o.figures.period, o.max_multiplier_abs(),
                         o.stable() ? "stable" : "unstable");
    }
    out += "\n";
  }
  out += g.fixed_point.FullReport();
  (void)info;
  return out;
}

std::string GaitReportJson(const ReturnMap& map, const GaitResult& g, const GaitRunInfo& info) {
  Json j;
  j["model"] = std::string(map.model_name());
  j["params"] = ParamsJson(map);
  j["converged"] = g.converged;
  const bool ok = g.converged;
  // A failure carries no point, residual or figures that could be read as a gait.
  j["fixed_point"] = ok ? VectorJson(g.fixed_point.z) : Json(nullptr);
  j["residual"] = ok ? Num(g.fixed_point.residual) : Json(nullptr);
  j["iterations"] = g.fixed_point.iterations;
  const GaitFigures& f = g.figures;
  j["period"] = ok ? Num(f.period) : Json(nullptr);
  j["step_length"] = ok ? Num(f.step_length) : Json(nullptr);
  j["speed"] = ok ? Num(f.speed) : Json(nullptr);
  j["specific_resistance"] = ok ? Num(f.specific_resistance) : Json(nullptr);
  j["alpha"] = ok ? Num(f.alpha) : Json(nullptr);
  j["thetaH_dot_min"] = ok ? Num(f.thetaH_dot_min) : Json(nullptr);
  j["impact_energy_loss"] = ok ? Num(f.impact_energy_loss) : Json(nullptr);
  const FloquetResult* fl = g.floquet();
  j["multipliers"] = (ok && fl != nullptr && fl->ok) ? MultipliersJson(*fl) : Json::array();
  j["max_multiplier_abs"] = (ok && fl != nullptr && fl->ok) ? Num(fl->max_abs) : Json(nullptr);
  // No gait, or no multipliers: stability is unknown, not "unstable".
  j["stable"] = (ok && fl != nullptr && fl->ok) ? Json(g.stable()) : Json(nullptr);
  j["solver"] = info.solver;
  j["floquet"] = info.floquet;
  // Beyond the documented keys:
  j["version"] = GAITCONT_VERSION;
  j["section"] = map.section_names();
  j["termination"] = std::string(ToString(g.fixed_point.termination));
  j["message"] = g.fixed_point.message;
  j["map_evaluations"] = g.fixed_point.map_evaluations;
  // No timings: the same input gives the same bytes (the text report has the time).
  j["residual_history"] = Json::array();
  if (ok) {
    for (double r : g.fixed_point.residual_history) j["residual_history"].push_back(Num(r));
  }
  j["period_steps"] = g.period;
  j["found_by"] = g.found_by() != nullptr ? Json(std::string(ToString(g.found_by()->strategy)))
                                          : Json(nullptr);
  j["attempts"] = AttemptsJson(g);
  if (!g.other_gaits.empty()) {
    Json others = Json::array();
    for (const auto& o : g.other_gaits) {
      const FloquetResult* of = o.floquet();
      others.push_back({{"fixed_point", VectorJson(o.fixed_point.z)},
                        {"residual", Num(o.fixed_point.residual)},
                        {"period", Num(o.figures.period)},
                        {"speed", Num(o.figures.speed)},
                        {"step_length", Num(o.figures.step_length)},
                        {"multipliers", (of != nullptr && of->ok) ? MultipliersJson(*of) : Json::array()},
                        {"max_multiplier_abs", (of != nullptr && of->ok) ? Num(of->max_abs) : Json(nullptr)},
                        {"stable", o.stable()}});
    }
    j["other_gaits"] = others;
  }
  if (g.floquet_exact && g.floquet_exact->ok) j["multipliers_exact"] = MultipliersJson(*g.floquet_exact);
  if (g.floquet_fd && g.floquet_fd->ok) j["multipliers_fd"] = MultipliersJson(*g.floquet_fd);
  if (ok) {
    j["input_work"] = Num(f.input_work);
    j["invariant_drift"] = Num(f.invariant_drift);
  }
  j["integrator"] = {{"method", std::string(ToString(map.integrator().method))},
                     {"rtol", map.integrator().rtol},
                     {"atol", map.integrator().atol}};
  return j.dump(2) + "\n";
}

std::string WalkReportText(const ReturnMap& map, const WalkResult& w) {
  std::string out = fmt::format("gaitcont {} — walking model {}\n\nParameters\n{}\n", GAITCONT_VERSION,
                                map.model_name(), ParametersText(map));
  const auto names = map.section_names();
  out += fmt::format("{:>4} {:>12} {:>10} {:>10} {:>12} {:>11} {:>10} {:>9}  outcome\n", "step",
                     "T", "dX_g", "speed", "spec.resist", "min thHdot", "E loss", "drift");
  for (std::size_t k = 0; k < w.steps.size(); ++k) {
    const StepRecord& r = w.steps[k];
    if (r.ok()) {
      out += fmt::format("{:>4} {:>12.9f} {:>10.7f} {:>10.7f} {:>12.9f} {:>11.7f} {:>10.3e} {:>9.1e}  {}\n",
                         k + 1, r.duration, r.figures.step_length, r.speed(), r.specific_resistance(),
                         r.min_monitor, r.impact_energy_loss(), r.invariant_drift,
                         ToString(r.outcome));
    } else {
      out += fmt::format("{:>4} {:>12.9f} {:>10} {:>10} {:>12} {:>11} {:>10} {:>9}  {}: {}\n", k + 1,
                         r.duration, "-", "-", "-", "-", "-", "-", ToString(r.outcome), r.message);
    }
  }
  if (!w.steps.empty() && w.steps.back().ok()) {
    const SectionVector& z = w.steps.back().z_next;
    out += "\nFinal section state:";
    for (int i = 0; i < z.size(); ++i) out += fmt::format(" {} = {:+.12f}", names[i], z[i]);
    out += "\n";
  }
  out += w.completed ? fmt::format("\nAll {} steps completed ({:.6f} s).\n", w.steps.size(), w.total_time)
                     : fmt::format("\nThe walker FAILED at step {}: {}\n", w.steps.size(), w.steps.back().message);
  return out;
}

std::string WalkReportJson(const ReturnMap& map, const SectionVector& z0, const WalkResult& w) {
  Json j;
  j["model"] = std::string(map.model_name());
  j["version"] = GAITCONT_VERSION;
  j["params"] = ParamsJson(map);
  j["section"] = map.section_names();
  j["initial"] = VectorJson(z0);
  j["completed"] = w.completed;
  j["total_time"] = Num(w.total_time);
  Json steps = Json::array();
  for (const auto& r : w.steps) {
    Json s;
    s["outcome"] = std::string(ToString(r.outcome));
    if (!r.ok()) s["message"] = r.message;
    s["z_before"] = VectorJson(r.z_start);
    s["z_after"] = r.ok() ? VectorJson(r.z_next) : Json(nullptr);
    s["period"] = Num(r.duration);
    if (r.ok()) {
      s["step_length"] = Num(r.figures.step_length);
      s["contact_step_length"] = Num(r.figures.contact_step_length);
      s["speed"] = Num(r.speed());
      s["input_work"] = Num(r.input_work);
      s["specific_resistance"] = Num(r.specific_resistance());
      s["energy_before_impact"] = Num(r.figures.energy_minus);
      s["energy_after_impact"] = Num(r.figures.energy_plus);
      s["alpha"] = Num(r.figures.alpha);
    }
    s["invariant_drift"] = Num(r.invariant_drift);
    s["thetaH_dot_min"] = Num(r.min_monitor);
    s["rhs_evaluations"] = r.rhs_evaluations;
    steps.push_back(s);
  }
  j["steps"] = steps;
  return j.dump(2) + "\n";
}

}  // namespace gaitcont
