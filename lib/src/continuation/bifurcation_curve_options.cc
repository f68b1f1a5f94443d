// Names, options and the bialternate product of two-parameter curves (bifurcation_curve.h).
#include "gaitcont/continuation/bifurcation_curve.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "gaitcont/model/parameter.h"

namespace gaitcont {

std::string_view ToString(CurveKind kind) {
  switch (kind) {
    case CurveKind::kFold:
      return "fold";
    case CurveKind::kPeriodDoubling:
      return "pd";
    case CurveKind::kNeimarkSacker:
      return "ns";
  }
  return "unknown";
}

CurveKind CurveKindFromString(std::string_view text, std::string_view field) {
  if (text == "fold") return CurveKind::kFold;
  if (text == "pd" || text == "period_doubling") return CurveKind::kPeriodDoubling;
  if (text == "ns" || text == "neimark_sacker") return CurveKind::kNeimarkSacker;
  throw std::invalid_argument(
      fmt::format("{}: '{}' is not allowed: fold, pd or ns", field, std::string(text)));
}

BranchEventType EventTypeOf(CurveKind kind) {
  switch (kind) {
    case CurveKind::kFold:
      return BranchEventType::kFold;
    case CurveKind::kPeriodDoubling:
      return BranchEventType::kPeriodDoubling;
    case CurveKind::kNeimarkSacker:
      return BranchEventType::kNeimarkSacker;
  }
  return BranchEventType::kEnd;
}

std::string_view ToString(CurveTermination termination) {
  switch (termination) {
    case CurveTermination::kReachedBounds:
      return "reached_bounds";
    case CurveTermination::kPhysicalEnd:
      return "physical_end";
    case CurveTermination::kResonance:
      return "resonance";
    case CurveTermination::kCorrectorFailed:
      return "corrector_failed";
    case CurveTermination::kMaxPoints:
      return "max_points";
    case CurveTermination::kStartFailed:
      return "start_failed";
    case CurveTermination::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

bool CurveOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (parameter.empty() || parameter2.empty()) return fail("give two parameters");
  if (parameter == parameter2) return fail("the two parameters must differ");
  if (!(std::isfinite(from2) && std::isfinite(to2) && from2 < to2)) {
    return fail(fmt::format("the range of {} must be finite with from < to (got {} .. {})",
                            parameter2, FormatDouble(from2), FormatDouble(to2)));
  }
  if (!(min1 < max1)) return fail("the range of the first parameter is empty");
  if (!(min_step > 0 && initial_step >= min_step && max_step >= initial_step &&
        std::isfinite(max_step))) {
    return fail("steps must satisfy 0 < min_step <= initial_step <= max_step < inf");
  }
  if (max_points < 1 || max_points > 100000) return fail("max_points must be in 1..100000");
  if (!(residual_tolerance > 0 && residual_tolerance < 1e-3)) {
    return fail("residual_tolerance must be in (0, 1e-3)");
  }
  if (max_corrector_iterations < 1 || max_corrector_iterations > 100) {
    return fail("max_corrector_iterations must be in 1..100");
  }
  if (!(difference_step > 0 && difference_step < 1e-2)) {
    return fail("difference_step must be in (0, 1e-2)");
  }
  return true;
}

Eigen::MatrixXd BialternateSquare(const Eigen::MatrixXd& A) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = n * (n - 1) / 2;
  Eigen::MatrixXd B(m, m);
  // Rows and columns indexed by pairs (p, q), p > q, in the order (1,0), (2,0), (2,1), ...;
  // entry = det [[a_pr, a_ps], [a_qr, a_qs]] for the column pair (r, s).
  Eigen::Index row = 0;
  for (Eigen::Index p = 1; p < n; ++p) {
    for (Eigen::Index q = 0; q < p; ++q, ++row) {
      Eigen::Index col = 0;
      for (Eigen::Index r = 1; r < n; ++r) {
        for (Eigen::Index s = 0; s < r; ++s, ++col) {
          B(row, col) = A(p, r) * A(q, s) - A(p, s) * A(q, r);
        }
      }
    }
  }
  return B;
}

}  // namespace gaitcont
