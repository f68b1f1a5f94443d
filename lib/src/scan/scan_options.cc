#include "gaitcont/scan/scan_options.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace gaitcont {

std::string_view ToString(ScanKind kind) {
  switch (kind) {
    case ScanKind::kGait:
      return "gait";
    case ScanKind::kBasin:
      return "basin";
  }
  return "unknown";
}

ScanKind ScanKindFromString(std::string_view text, std::string_view field) {
  if (text == "gait") return ScanKind::kGait;
  if (text == "basin") return ScanKind::kBasin;
  throw std::invalid_argument(
      fmt::format("{}: '{}' is not allowed: gait or basin", field, std::string(text)));
}

std::string ProgressLine(const ScanProgress& p) {
  const double pct = p.points_total > 0 ? 100.0 * p.points_done / p.points_total : 100.0;
  const double rate = p.seconds > 0 ? p.points_this_run / p.seconds : 0.0;
  const long left = p.points_total - p.points_done;
  std::string eta = rate > 0 ? fmt::format("{:.1f} s left", left / rate) : "time left unknown";
  if (left == 0) eta = "done";
  return fmt::format("scan: {}/{} points ({:.1f}%), {}/{} lines, {:.1f} points/s, {}",
                     p.points_done, p.points_total, pct, p.lines_done, p.lines_total, rate, eta);
}

GaitOptions ScanOptions::DefaultGait() {
  GaitOptions g;
  g.fixed_point.jacobian = JacobianMethod::kExact;
  g.floquet_fd = false;
  g.floquet_exact = true;
  return g;
}

bool ScanOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (grid.axes.empty()) return fail("--grid: the grid has no axes: allowed NAME=LO:HI:N[,...]");
  if (max_steps < 1 || max_steps > 100000) {
    return fail(fmt::format("--max-steps: {} is out of range: allowed 1..100000", max_steps));
  }
  if (!(std::isfinite(tolerance) && tolerance > 0)) {
    return fail(fmt::format("--tol: {} is out of range: allowed a finite number > 0", tolerance));
  }
  if (threads < 0 || threads > 1024) {
    return fail(fmt::format("--threads: {} is out of range: allowed 0 (all cores)..1024", threads));
  }
  if (stop_after_lines < 0) {
    return fail(
        fmt::format("--stop-after-lines: {} is out of range: allowed >= 0", stop_after_lines));
  }
  if (!(gait.floquet_exact || gait.floquet_fd)) {
    return fail("gait options: the multipliers are needed (floquet_exact or floquet_fd)");
  }
  std::string w;
  if (!gait.fixed_point.IsValid(&w)) return fail("gait options: " + w);
  return true;
}

}  // namespace gaitcont
