// Text reports of gaits and walks (io/report.h); their JSON forms are in io/json.cc.
#include "gaitcont/io/report.h"
#include "gaitcont/version.h"

#include <fmt/format.h>

#include <algorithm>

namespace gaitcont {

namespace {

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

}  // namespace

std::string ParametersText(const ReturnMap& map) {
  std::string out;
  for (const auto& info : map.parameter_info()) {
    out += fmt::format("  {:<6} = {:<10} {:<7} {}\n", info.name,
                       FormatDouble(map.GetParameter(info.name)), info.unit, info.description);
  }
  for (const auto& c : map.choice_info()) {
    out += fmt::format("  {:<6} = {:<10} {:<7} {}\n", c.name, map.GetChoice(c.name), "",
                       c.description);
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
      out +=
          fmt::format("  {}: {}\n\n", ToString(g.fixed_point.termination), g.fixed_point.message);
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
  const MonitorInfo monitor = map.monitor();
  out += fmt::format("  {:<21} = {:.12f}{}\n", fmt::format("min {}", monitor.symbol), f.monitor_min,
                     monitor.unit.empty() ? std::string() : fmt::format(" {}", monitor.unit));
  out += fmt::format("  impact energy loss    = {:.12f}\n", f.impact_energy_loss);
  out += fmt::format("  invariant drift       = {:.2e}\n\n", f.invariant_drift);
  if (g.floquet_exact)
    out += "Floquet multipliers (exact: variational equations + saltation)\n" +
           MultipliersText(*g.floquet_exact);
  if (g.floquet_fd)
    out += "Floquet multipliers (central finite differences)\n" + MultipliersText(*g.floquet_fd);
  if (g.floquet_exact && g.floquet_fd && g.floquet_exact->ok && g.floquet_fd->ok) {
    out +=
        fmt::format("  max |exact - fd| of DP = {:.2e}\n",
                    (g.floquet_exact->jacobian - g.floquet_fd->jacobian).lpNorm<Eigen::Infinity>());
  }
  const FloquetResult* fl = g.floquet();
  out +=
      fmt::format("\nVerdict: {} (max |multiplier| = {:.12f})\n\n",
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

std::string WalkReportText(const ReturnMap& map, const WalkResult& w) {
  std::string out = fmt::format("gaitcont {} — walking model {}\n\nParameters\n{}\n",
                                GAITCONT_VERSION, map.model_name(), ParametersText(map));
  const auto names = map.section_names();
  // The monitor's column is named by the model's symbol (min thetadot_H for the seed walker).
  const std::string monitor = fmt::format("min {}", map.monitor().symbol);
  const int mw = std::max(11, static_cast<int>(monitor.size()));
  out += fmt::format("{:>4} {:>12} {:>10} {:>10} {:>12} {:>{}} {:>10} {:>9}  outcome\n", "step",
                     "T", "dX_g", "speed", "spec.resist", monitor, mw, "E loss", "drift");
  for (std::size_t k = 0; k < w.steps.size(); ++k) {
    const StepRecord& r = w.steps[k];
    if (r.ok()) {
      out += fmt::format(
          "{:>4} {:>12.9f} {:>10.7f} {:>10.7f} {:>12.9f} {:>{}.7f} {:>10.3e} {:>9.1e}  {}\n", k + 1,
          r.duration, r.figures.step_length, r.speed(), r.specific_resistance(), r.min_monitor, mw,
          r.impact_energy_loss(), r.invariant_drift, ToString(r.outcome));
    } else {
      // No period: the step did not end (its message gives the time of the failure).
      out += fmt::format("{:>4} {:>12} {:>10} {:>10} {:>12} {:>{}} {:>10} {:>9}  {}: {}\n", k + 1,
                         "-", "-", "-", "-", "-", mw, "-", "-", ToString(r.outcome), r.message);
    }
  }
  if (!w.steps.empty() && w.steps.back().ok()) {
    const SectionVector& z = w.steps.back().z_next;
    out += "\nFinal section state:";
    for (int i = 0; i < z.size(); ++i) out += fmt::format(" {} = {:+.12f}", names[i], z[i]);
    out += "\n";
  }
  out += w.completed
             ? fmt::format("\nAll {} steps completed ({:.6f} s).\n", w.steps.size(), w.total_time)
             : fmt::format("\nThe walker FAILED at step {}: {}\n", w.steps.size(),
                           w.steps.back().message);
  return out;
}

}  // namespace gaitcont
