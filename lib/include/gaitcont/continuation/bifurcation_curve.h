// Two-parameter continuation of a codimension-one bifurcation of the return map: the curve in
// the plane of two parameters (p1, p2) along which the gaits have a fold, a period doubling or
// a Neimark-Sacker point. For a walker designer these curves bound the region of stable walking.
//
// Defining system (Govaerts, "Numerical Methods for Bifurcations of Dynamical Equilibria",
// SIAM 2000, Ch. 3-4; Kuznetsov, "Elements of Applied Bifurcation Theory", 3rd ed., Sec. 10.3),
// minimally augmented: unknowns u = (z, p1, p2) in R^(n+2), equations
//     F(u) = P(z; p1, p2) - z = 0                          (n equations: a fixed point)
//     g(u) = 0                                              (1 equation: the bifurcation)
// where g is the bordered test function of a matrix A(u) of size m:
//     [ A   b ] [ w ]   [ 0 ]
//     [ c^T 0 ] [ g ] = [ 1 ],
// which vanishes exactly where A is singular (b, c: approximate left and right null vectors
// of A, refreshed at every accepted point, so the bordered matrix stays well conditioned), with
//     fold              A = DP - I                    (a multiplier at +1)
//     period doubling   A = DP + I                    (a multiplier at -1)
//     Neimark-Sacker    A = DP (.) DP - I             (the bialternate product: its eigenvalues
//                                                     are mu_i mu_j, i < j, so A is singular
//                                                     where a pair has mu_i mu_j = 1; a
//                                                     complex pair on the unit circle, or a
//                                                     real "neutral saddle" pair told apart)
// DP is the map's exact Jacobian (variational equations with saltation). The derivatives of
// the system with respect to the parameters, and of g, are central differences (they steer
// Newton's corrector only: the curve's points satisfy F = 0 and g = 0 to the residual
// tolerance whatever their accuracy; tests check the points against closed forms to 1e-10).
// The curve is followed by pseudo-arclength continuation in both directions from its start.
//
// Along the curve the codimension-two points are detected from the other multipliers and
// reported with a label:
//   fold curve   cusp (the curve turns back in the parameter plane), fold_flip (another
//                multiplier at -1), one_one_resonance (another at +1), fold_ns (another pair
//                on the unit circle);
//   PD curve     fold_flip (another at +1), one_two_resonance (another at -1), flip_ns;
//   NS curve     one_one_resonance / one_two_resonance (the pair meets +1 / -1 and turns
//                real: the curve ends, beyond it lies a neutral saddle curve),
//                one_three_resonance / one_four_resonance (the pair's angle 2 pi/3, pi/2),
//                fold_ns, flip_ns (another multiplier at +1, -1).
// The degenerate (generalised) flip and Neimark-Sacker points need normal-form coefficients
// and are not computed. Physical ends (the walker's step fails: controller singularity, fall,
// no heel strike) end the curve with their reason, as they end a one-parameter branch.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/continuation/bifurcation.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

enum class CurveKind { kFold, kPeriodDoubling, kNeimarkSacker };
std::string_view ToString(CurveKind kind);  // "fold", "pd", "ns"
// "fold", "pd" (or "period_doubling"), "ns" (or "neimark_sacker"); throws
// std::invalid_argument starting with `field` and naming the allowed values.
CurveKind CurveKindFromString(std::string_view text, std::string_view field = "--from-event");
// The one-parameter event a curve of this kind passes through.
BranchEventType EventTypeOf(CurveKind kind);

struct CurveOptions {
  CurveKind kind = CurveKind::kPeriodDoubling;
  std::string parameter;   // p1 (e.g. "l_T")
  std::string parameter2;  // p2 (e.g. "R")
  // The curve is followed while p2 stays in [from2, to2] (it ends on the bound it reaches)
  // and p1 in [min1, max1].
  double from2 = 0.0;
  double to2 = 0.0;
  double min1 = -std::numeric_limits<double>::infinity();
  double max1 = std::numeric_limits<double>::infinity();
  // Pseudo-arclength steps in (z, p1, p2).
  double initial_step = 0.01;
  double min_step = 1e-6;
  double max_step = 0.05;
  int max_points = 400;  // per direction
  // Converged when ||F||_inf and |g| are at most this (g is scaled like the entries of A).
  double residual_tolerance = 1e-10;
  int max_corrector_iterations = 10;
  // Relative step of the central differences in the parameters and of g.
  double difference_step = 1e-6;
  // Called after every accepted point.
  std::function<void(int points, double p1, double p2)> progress;

  bool IsValid(std::string* why) const;
};

// Where a curve starts: a point near it at p2 = the map's current value of parameter2 (the
// corrector moves z and p1 onto the curve). A located one-parameter event is such a point.
struct CurveStart {
  double p1 = 0.0;
  SectionVector z;
};

struct CurvePoint {
  double p1 = 0.0;
  double p2 = 0.0;
  SectionVector z;
  std::vector<Multiplier> multipliers;  // of DP(z), sorted by modulus, largest first
  Multiplier critical;                  // the multiplier at +1 / -1, or the pair's upper one
  GaitFigures figures;
  double arclength = 0.0;  // along the curve from its first point
  // A codimension-two point detected between this point and the previous one (this point is
  // the nearer end of the bracket); empty for none.
  std::string label;
};

enum class CurveTermination {
  kReachedBounds,    // both directions ended on a bound of p2 (or p1)
  kPhysicalEnd,      // a direction ended where the walker's step fails
  kResonance,        // an NS curve ended where its pair turned real (1:1 or 1:2 resonance)
  kCorrectorFailed,  // a direction could not continue (step below min_step)
  kMaxPoints,        // a direction took max_points points
  kStartFailed,      // the start could not be corrected onto the curve
  kInterrupted,
};
std::string_view ToString(CurveTermination termination);

// How one direction of the curve ended.
struct CurveEnd {
  CurveTermination termination = CurveTermination::kReachedBounds;
  std::string message;
  StepOutcome outcome = StepOutcome::kHeelStrike;  // for a physical end: the failing step's
};

struct [[nodiscard]] CurveSummary {
  CurveKind kind = CurveKind::kPeriodDoubling;
  std::string parameter, parameter2;
  std::vector<CurvePoint> points;  // in order of p2's direction of the start's tangent
  CurveEnd backward, forward;      // how each end of `points` came about
  CurveTermination termination = CurveTermination::kStartFailed;  // the worse of the two
  std::string message;
  long map_evaluations = 0;  // with Jacobian
  double seconds = 0.0;

  bool IsSolutionUsable() const { return termination != CurveTermination::kStartFailed; }
  std::string BriefReport() const;
  std::string FullReport() const;
};

// The start of a curve of `kind`: the first event of that kind on the branch in `parameter`
// over [from, to] at the map's parameters (the branch's first gait from the gait finder), or,
// when `start_at` is given, the gait at parameter = start_at. Empty, with `why` saying why,
// when there is no such event or gait; bad arguments throw std::invalid_argument.
std::optional<CurveStart> LocateCurveStart(const ReturnMap& map, CurveKind kind,
                                           const std::string& parameter, double from, double to,
                                           std::optional<double> start_at, std::string* why);

// Follows the curve of `options.kind` through `start`. Bad options throw
// std::invalid_argument naming the field; numerical failures are reported in the summary.
CurveSummary ContinueBifurcationCurve(const ReturnMap& map, const CurveStart& start,
                                      const CurveOptions& options);

// The bialternate product A (.) A of an n x n matrix (size n(n-1)/2): its eigenvalues are
// lambda_i lambda_j, i < j [Kuznetsov, Sec. 10.2.2].
Eigen::MatrixXd BialternateSquare(const Eigen::MatrixXd& A);

// The CSV of a curve: p1, p2, the fixed point, speed, period, step length, the critical
// multiplier (re, im, abs), the codim-2 label.
std::string CurveCsv(const CurveSummary& curve, const ReturnMap& map);

}  // namespace gaitcont
