// Reports and CSV of two-parameter curves (bifurcation_curve.h).
#include "gaitcont/continuation/bifurcation_curve.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "gaitcont/model/parameter.h"

namespace gaitcont {

std::string CurveSummary::BriefReport() const {
  if (points.empty()) return fmt::format("{} curve: {}", ToString(kind), message);
  double lo1 = points.front().p1, hi1 = lo1, lo2 = points.front().p2, hi2 = lo2;
  for (const CurvePoint& p : points) {
    lo1 = std::min(lo1, p.p1);
    hi1 = std::max(hi1, p.p1);
    lo2 = std::min(lo2, p.p2);
    hi2 = std::max(hi2, p.p2);
  }
  return fmt::format(
      "{} curve in ({}, {}): {} points, {} in [{:.6g}, {:.6g}], {} in [{:.6g}, "
      "{:.6g}] ({})",
      ToString(kind), parameter, parameter2, points.size(), parameter, lo1, hi1, parameter2, lo2,
      hi2, ToString(termination));
}

std::string CurveSummary::FullReport() const {
  std::string out = BriefReport() + "\n";
  out += fmt::format("  {:>4} {:>12} {:>12} {:>10} {:>22} {}\n", "PT", parameter, parameter2,
                     "speed", "critical multiplier", "label");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CurvePoint& p = points[i];
    out += fmt::format("  {:>4} {:>12.7g} {:>12.7g} {:>10.6g} {:>+10.6f}{:>+10.6f}i  {}\n", i + 1,
                       p.p1, p.p2, p.figures.speed, p.critical.re, p.critical.im, p.label);
  }
  out += fmt::format("  one end: {}\n  other end: {}\n", backward.message, forward.message);
  out += fmt::format("  {} map evaluations with Jacobian, {:.2f} s\n", map_evaluations, seconds);
  return out;
}

std::string CurveCsv(const CurveSummary& curve, const ReturnMap& map) {
  auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); };
  std::string out = fmt::format("index,kind,{},{}", curve.parameter, curve.parameter2);
  for (const auto& name : map.section_names()) out += "," + name;
  out += ",speed,period,step_length,mu_re,mu_im,mu_abs,label\n";
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    const CurvePoint& p = curve.points[i];
    out += fmt::format("{},{},{},{}", i, ToString(curve.kind), num(p.p1), num(p.p2));
    for (Eigen::Index k = 0; k < p.z.size(); ++k) out += "," + num(p.z[k]);
    out += fmt::format(",{},{},{},{},{},{},{}\n", num(p.figures.speed), num(p.figures.period),
                       num(p.figures.step_length), num(p.critical.re), num(p.critical.im),
                       num(p.critical.abs), p.label);
  }
  return out;
}

}  // namespace gaitcont
