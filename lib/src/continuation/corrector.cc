// The predictor and the corrector of a continuation: the predictor direction and constraint
// of each method (pseudo-arclength: along the tangent; natural parameter: q fixed), the
// point at a distance along the branch or on a bound of the interval, and Newton on the
// bordered system F(y) = 0, c . (y - y_pred) = 0, which stays regular at a fold.
#include "continuer.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <utility>

namespace gaitcont::internal {

namespace {

// Residuals below this multiple of the tolerance switch the corrector's next evaluation to
// one with DP (see Continuer::CorrectFrom).
constexpr double kJacobianSwitch = 1e4;

}  // namespace

// Newton on F(y) = 0, c . (y - y_pred) = 0, with the p-column Fq fixed at `Fq` (a chord
// in that column: dP/dp changes slowly along a branch and costs two map evaluations).
// On success *out is the corrected point with its fresh Fq and tangent (oriented by
// `orient`) and analysed.
//
// With `full`, Fq is recomputed at every iterate (full Newton): needed next to a branch
// point, where the bordered matrix is nearly singular and the chord's error in that column
// is not small against it.
bool Continuer::Correct(const BVec& y_pred, const BVec& c, const SectionVector& Fq0,
                        const BVec& orient, Point* out, Failure* f, bool full) {
  return CorrectFrom(y_pred, y_pred, c, Fq0, orient, out, f, full);
}

// The same from `y_start`, with the constraint's hyperplane through `y_pred`.
bool Continuer::CorrectFrom(const BVec& y_start, const BVec& y_pred, const BVec& c,
                            const SectionVector& Fq0, const BVec& orient, Point* out, Failure* f,
                            bool full) {
  BVec y = y_start;
  Point pt;
  if (!Evaluate(y, &pt, f)) return false;
  SectionVector Fq = Fq0;
  SectionMatrix DP = pt.DP;  // of the last evaluation with DP (a chord in between)
  const bool fixed_q = c.head(n_).isZero(0.0) && c[n_] == 1.0;
  double last_norm = std::numeric_limits<double>::infinity();
  for (int k = 0;; ++k) {
    if (pt.residual <= o_.residual_tolerance) {
      // The multipliers and the tangent need DP at the point itself.
      if (!pt.has_dp && !Evaluate(y, &pt, f)) return false;
      pt.iterations = k;
      break;
    }
    if (k >= o_.max_corrector_iterations) {
      f->kind = Failure::kCorrector;
      f->time = 0.0;
      f->message = fmt::format(
          "the corrector did not converge in {} iterations (||P(z) - z|| = {:.2e} > {:.1e})", k,
          pt.residual, o_.residual_tolerance);
      return false;
    }
    if (full) {
      if (!ComputeFq(&pt, f)) return false;
      Fq = pt.Fq;
    }
    BMat A(n_ + 1, n_ + 1);
    A.topLeftCorner(n_, n_) = DP - SectionMatrix::Identity(n_, n_);
    A.topRightCorner(n_, 1) = Fq;
    A.row(n_) = c.transpose();
    BVec rhs(n_ + 1);
    rhs.head(n_) = -pt.F;
    rhs[n_] = -c.dot(y - y_pred);
    const Eigen::FullPivLU<BMat> lu(A);
    if (!lu.isInvertible()) {
      f->kind = Failure::kCorrector;
      f->time = 0.0;
      f->message = "the bordered Jacobian is singular";
      return false;
    }
    BVec dy = lu.solve(rhs);
    // A fixed parameter stays exactly fixed (round-off could carry it out of its range).
    if (fixed_q) dy[n_] = y_pred[n_] - y[n_];
    const double norm = dy.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(norm) || norm > 2.0 * last_norm) {
      f->kind = Failure::kCorrector;
      f->time = 0.0;
      f->message =
          fmt::format("the corrector diverges (update {:.2e} after {:.2e})", norm, last_norm);
      return false;
    }
    last_norm = norm;
    // The next evaluation computes DP only when it is likely the last: the chord's
    // contraction (~1e-4 per iteration on the walker) then ends within one step.
    const bool with_dp = full || pt.residual <= kJacobianSwitch * o_.residual_tolerance;
    // Damping only when the full update leaves the walker's viable region.
    bool ok = false;
    for (double lambda = 1.0; lambda >= 1.0 / 8; lambda *= 0.5) {
      Point trial;
      if (Evaluate(y + lambda * dy, &trial, f, with_dp)) {
        y = y + lambda * dy;
        pt = std::move(trial);
        if (pt.has_dp) DP = pt.DP;
        ok = true;
        break;
      }
      if (f->kind == Failure::kRange) break;
    }
    if (!ok) {
      // A failing step at an iterate (the start was fine) is the corrector's failure, not
      // necessarily the branch's: the caller shortens the step rather than ending there.
      if (f->kind == Failure::kStep) {
        f->kind = Failure::kCorrector;
        f->message = "the corrector left the viable region: " + f->message;
      }
      return false;
    }
  }
  if (!ComputeFq(&pt, f)) return false;
  pt.tangent = Tangent(pt, orient, n_);
  Analyse(&pt);
  *out = std::move(pt);
  return true;
}

// The predictor direction d and constraint c from `base` in this method; the point at
// distance s satisfies c . (y - base.y - s d) = 0.
void Continuer::Directions(const Point& base, BVec* d, BVec* c) const {
  if (o_.method == ContinuationMethod::kPseudoArclength) {
    *d = base.tangent;
    *c = base.tangent;
    return;
  }
  const double tq = base.tangent[n_];
  *c = ParameterAxis(n_);
  // Natural parameter: q advances by s sign(t_q); z follows the tangent where it is not
  // (nearly) vertical.
  *d = std::abs(tq) > 1e-3 ? BVec(base.tangent / std::abs(tq)) : BVec(std::copysign(1.0, tq) * *c);
}

// The point at distance s from base. With `prev` (the point before base) the predictor
// adds the curvature of the quadratic through prev with base's tangent, and the chord's
// p-column is extrapolated linearly along the branch: both errors drop from O(s^2) and O(s)
// to O(s^3) and O(s^2), which saves about two corrector iterations per point.
bool Continuer::PointAt(const Point& base, double s, Point* out, Failure* f, const Point* prev) {
  BVec d, c;
  Directions(base, &d, &c);
  const BVec anchor = base.y + s * d;
  BVec y_start = anchor;
  SectionVector Fq = base.Fq;
  if (prev != nullptr) {
    const double sp = (base.y - prev->y).norm();
    if (sp > 0 && s <= 2.0 * sp) {
      BVec curvature = (prev->y - base.y + sp * base.tangent) / (sp * sp);
      if (o_.method == ContinuationMethod::kNaturalParameter) curvature[n_] = 0.0;
      y_start = anchor + s * s * curvature;
      Fq = base.Fq + (s / sp) * (base.Fq - prev->Fq);
    }
  }
  if (!CorrectFrom(y_start, anchor, c, Fq, base.tangent, out, f)) {
    if (f->kind != Failure::kCorrector) return false;
    if (!CorrectFrom(anchor, anchor, c, base.Fq, base.tangent, out, f, /*full=*/true)) {
      return false;
    }
  }
  out->arclength = base.arclength + s * sigma_ * Sign();
  return true;
}

// The point on the branch at q = qb, between base and `beyond` (a y past the bound).
bool Continuer::PointAtBound(const Point& base, const BVec& beyond, double qb, Point* out,
                             Failure* f) {
  const double span = beyond[n_] - base.y[n_];
  const double lambda = span != 0.0 ? (qb - base.y[n_]) / span : 1.0;
  BVec y_pred = base.y + lambda * (beyond - base.y);
  y_pred[n_] = qb;
  const BVec c = ParameterAxis(n_);
  if (!Correct(y_pred, c, base.Fq, base.tangent, out, f)) {
    if (f->kind != Failure::kCorrector) return false;
    if (!Correct(y_pred, c, base.Fq, base.tangent, out, f, /*full=*/true)) return false;
  }
  out->arclength = base.arclength + Distance(base, *out) * sigma_ * Sign();
  return true;
}

// Distance from base along its direction (the s of PointAt).
double Continuer::Distance(const Point& base, const Point& p) const {
  BVec d, c;
  Directions(base, &d, &c);
  return o_.method == ContinuationMethod::kPseudoArclength ? c.dot(p.y - base.y)
                                                           : std::abs(p.y[n_] - base.y[n_]);
}

}  // namespace gaitcont::internal
