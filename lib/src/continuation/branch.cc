// Continuation of a branch of gaits (continuation/branch.h): the options and summaries, the
// Continuer (pseudo-arclength predictor-corrector, the test functions at every point, the
// location of events and of the viability boundary) and ContinueBranch.
// It is longer than 500 lines because the Continuer's steps share one state (the leg, the
// current point, the step size) and read best together as one class.
#include "gaitcont/continuation/branch.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "gaitcont/continuation/iterated_return_map.h"
#include "gaitcont/internal/worker_pool.h"

namespace gaitcont {

std::string_view ToString(ContinuationMethod method) {
  return method == ContinuationMethod::kPseudoArclength ? "arclength" : "natural";
}

ContinuationMethod ContinuationMethodFromString(std::string_view name) {
  if (name == "arclength") return ContinuationMethod::kPseudoArclength;
  if (name == "natural") return ContinuationMethod::kNaturalParameter;
  throw std::invalid_argument(
      fmt::format("continuation method '{}' is not allowed: one of arclength, natural", name));
}

std::string_view ToString(BranchTermination t) {
  switch (t) {
    case BranchTermination::kReachedTo: return "reached_to";
    case BranchTermination::kReachedFrom: return "reached_from";
    case BranchTermination::kStopEvent: return "stop_event";
    case BranchTermination::kPhysicalEnd: return "physical_end";
    case BranchTermination::kStepFailed: return "step_failed";
    case BranchTermination::kStepTooSmall: return "step_too_small";
    case BranchTermination::kTurningPoint: return "turning_point";
    case BranchTermination::kMaxPoints: return "max_points";
    case BranchTermination::kStartFailed: return "start_failed";
    case BranchTermination::kSwitchFailed: return "switch_failed";
    case BranchTermination::kNotRun: return "not_run";
  }
  return "unknown";
}

FixedPointOptions ContinuationOptions::DefaultStartSolver() {
  FixedPointOptions o;
  o.jacobian = JacobianMethod::kExact;
  return o;
}

bool ContinuationOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (parameter.empty()) return fail("parameter must name one of the model's parameters");
  if (!std::isfinite(from)) return fail(fmt::format("from = {} must be finite", from));
  if (!std::isfinite(to)) return fail(fmt::format("to = {} must be finite", to));
  if (from == to) return fail(fmt::format("from = to = {}: the interval must not be empty", from));
  const double lo = std::min(from, to), hi = std::max(from, to);
  if (!std::isnan(start) && !(start >= lo && start <= hi)) {
    return fail(fmt::format("start = {} is out of range: allowed {} <= start <= {} (or NaN)",
                            FormatDouble(start), FormatDouble(lo), FormatDouble(hi)));
  }
  if (!finite_nonneg(initial_step))
    return fail(fmt::format("initial_step = {} is out of range: allowed >= 0", initial_step));
  if (!finite_nonneg(max_step))
    return fail(fmt::format("max_step = {} is out of range: allowed >= 0", max_step));
  if (!finite_nonneg(min_step))
    return fail(fmt::format("min_step = {} is out of range: allowed >= 0", min_step));
  const double range = hi - lo;
  const double hmax = max_step > 0 ? max_step : range / 20;
  const double h0 = initial_step > 0 ? initial_step : std::min(range / 50, hmax);
  const double hmin = min_step > 0 ? min_step : 1e-9 * range;
  if (!(hmin <= h0 && h0 <= hmax)) {
    return fail(fmt::format(
        "steps must satisfy min_step <= initial_step <= max_step: got {} <= {} <= {}",
        FormatDouble(hmin), FormatDouble(h0), FormatDouble(hmax)));
  }
  if (!finite_nonneg(parameter_scale))
    return fail(fmt::format("parameter_scale = {} is out of range: allowed >= 0 (0: automatic)",
                            parameter_scale));
  if (max_points < 1 || max_points > 10000000)
    return fail(fmt::format("max_points = {} is out of range: allowed 1..10000000", max_points));
  if (max_corrector_iterations < 1 || max_corrector_iterations > 100)
    return fail(fmt::format("max_corrector_iterations = {} is out of range: allowed 1..100",
                            max_corrector_iterations));
  if (!(residual_tolerance > 0 && std::isfinite(residual_tolerance)))
    return fail(fmt::format("residual_tolerance = {} is out of range: allowed > 0",
                            residual_tolerance));
  if (!(max_turn > 0 && max_turn <= M_PI / 2))
    return fail(fmt::format("max_turn = {} is out of range: allowed 0 < max_turn <= pi/2",
                            max_turn));
  if (!(event_tolerance > 0 && std::isfinite(event_tolerance)))
    return fail(fmt::format("event_tolerance = {} is out of range: allowed > 0", event_tolerance));
  if (!(end_tolerance >= 0 && std::isfinite(end_tolerance)))
    return fail(fmt::format("end_tolerance = {} is out of range: allowed >= 0 (0: event_tolerance)",
                            end_tolerance));
  if (!(fd_relative_step >= 0 && fd_relative_step < 0.1))
    return fail(fmt::format("fd_relative_step = {} is out of range: allowed 0 <= h < 0.1",
                            fd_relative_step));
  if (!(switch_offset > 0 && switch_offset < 1))
    return fail(fmt::format("switch_offset = {} is out of range: allowed 0 < offset < 1",
                            switch_offset));
  std::string inner;
  if (!start_solver.IsValid(&inner)) return fail("start_solver: " + inner);
  return true;
}

std::vector<const BranchEvent*> BranchSummary::EventsOf(BranchEventType type) const {
  std::vector<const BranchEvent*> out;
  for (const auto& e : events) {
    if (e.type == type) out.push_back(&e);
  }
  return out;
}

std::string BranchSummary::BriefReport() const {
  std::string out = fmt::format("branch {}{}: {} points, {} in [{}, {}]", label,
                                period > 1 ? fmt::format(" (period {})", period) : "",
                                points.size(), parameter, FormatDouble(from), FormatDouble(to));
  int stable = 0;
  for (const auto& p : points) stable += p.stable ? 1 : 0;
  out += fmt::format(", {} stable", stable);
  for (const auto& e : events) {
    if (IsBifurcation(e.type)) {
      out += fmt::format("; {} at {} = {:.10g}", ToString(e.type), parameter, e.parameter);
    }
  }
  out += fmt::format("; ends: {} / {}; {:.3f} s", ToString(backward_termination),
                     ToString(termination), seconds);
  return out;
}

std::string BranchSummary::FullReport() const {
  std::string out = fmt::format(
      "Branch {} (period {}) in {} from {} to {}, method {}\n", label, period, parameter,
      FormatDouble(from), FormatDouble(to), ToString(method));
  if (!origin.empty()) out += "  origin        " + origin + "\n";
  for (const auto& [name, value] : settings) {
    out += fmt::format("  setting       {} = {}\n", name, FormatDouble(value));
  }
  out += fmt::format("  start         {} = {}: {}\n", parameter, FormatDouble(start),
                     start_solve.BriefReport());
  out += fmt::format("  points        {} ({} rejected steps)\n", points.size(), rejected_steps);
  for (const auto& e : events) {
    out += fmt::format("  {:<15} {} = {:.12g} (bracket {:.1e}){}{}\n", ToString(e.type),
                       parameter, e.parameter, e.bracket,
                       IsBifurcation(e.type)
                           ? fmt::format(", critical multiplier {:+.6f} {:+.6f}i", e.critical.re,
                                         e.critical.im)
                           : "",
                       e.message.empty() ? "" : ": " + e.message);
  }
  out += fmt::format("  toward to     {}: {}\n", ToString(termination), message);
  out += fmt::format("  toward from   {}: {}\n", ToString(backward_termination),
                     backward_message);
  out += fmt::format("  evaluations   {} of P, {} of P with DP; {:.3f} s\n", map_evaluations,
                     jacobian_evaluations, seconds);
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kMaxBordered = kMaxSectionDim + 1;
using BVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBordered, 1>;
using BMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBordered, kMaxBordered>;

// Test functions, in this order, at every point.
constexpr int kTestFold = 0, kTestPeriodDoubling = 1, kTestNeimarkSacker = 2, kTests = 3;
constexpr BranchEventType kTestTypes[kTests] = {BranchEventType::kFold,
                                               BranchEventType::kPeriodDoubling,
                                               BranchEventType::kNeimarkSacker};

// A point y = (z, q), q = p / sigma, with what the corrector and the tests need there.
struct Point {
  BVec y;
  double p = 0.0;
  StepRecord record;  // of P (with DP when has_dp)
  bool has_dp = false;
  SectionMatrix DP;
  double input_work = 0.0;  // from the central differences in p (see Figures)
  SectionVector F;   // P(z) - z
  SectionVector Fq;  // dF/dq = sigma dP/dp
  double residual = 0.0;
  BVec tangent;
  std::vector<Multiplier> multipliers;
  double tests[kTests] = {0, 0, 0};
  int iterations = 0;
  double arclength = 0.0;
};

// Why a correction failed.
struct Failure {
  enum Kind { kNone, kStep, kCorrector, kRange } kind = kNone;
  StepOutcome outcome = StepOutcome::kHeelStrike;
  std::string message;
  bool physical() const { return kind == kStep && IsPhysicalFailure(outcome); }
};

// One direction of a branch: its points after the start, events and how it ended.
struct Leg {
  std::vector<Point> points;  // the start excluded
  struct Event {
    BranchEvent event;
    int position = 0;  // lies between leg point position-1 and position (0: the start)
  };
  std::vector<Event> events;
  BranchTermination termination = BranchTermination::kNotRun;
  std::string message;
};

class Continuer {
 public:
  Continuer(const ReturnMap& map, const ContinuationOptions& o, BranchSummary* summary)
      : map_(map.Clone()), o_(o), summary_(summary) {
    n_ = map_->dim();
    const double range = std::abs(o.to - o.from);
    sigma_ = o.parameter_scale > 0 ? o.parameter_scale : range;
    hmax_ = (o.max_step > 0 ? o.max_step : range / 20) / sigma_;
    h0_ = o.initial_step > 0 ? o.initial_step / sigma_ : std::min(range / 50 / sigma_, hmax_);
    hmin_ = (o.min_step > 0 ? o.min_step : 1e-9 * range) / sigma_;
    qlo_ = std::min(o.from, o.to) / sigma_;
    qhi_ = std::max(o.from, o.to) / sigma_;
    fd_step_ = o.fd_relative_step > 0 ? o.fd_relative_step : DefaultFiniteDifferenceStep(*map_);
    for (const auto& info : map_->parameter_info()) {
      if (info.name == o.parameter) info_ = info;
    }
    current_p_ = map_->GetParameter(o.parameter);
  }

  int n() const { return n_; }

  // p of q = p / sigma; the interval's bounds and the start come back exactly (q * sigma
  // may differ from them in the last bit).
  double Param(double q) const {
    if (q == qlo_) return std::min(o_.from, o_.to);
    if (q == qhi_) return std::max(o_.from, o_.to);
    if (q == qstart_) return start_;
    return q * sigma_;
  }
  void SetStart(double p) {
    start_ = p;
    qstart_ = p / sigma_;
  }

  BVec Make(const SectionVector& z, double p) const {
    BVec y(n_ + 1);
    y.head(n_) = z;
    y[n_] = p / sigma_;
    return y;
  }

  // P and (with_dp) DP at y.
  bool Evaluate(const BVec& y, Point* pt, Failure* f, bool with_dp = true) {
    pt->y = y;
    pt->p = Param(y[n_]);
    if (!y.allFinite()) {  // (the map would throw on a non-finite section state)
      f->kind = Failure::kCorrector;
      f->message = "the corrector produced a non-finite iterate";
      return false;
    }
    if (!SetP(pt->p, f)) return false;
    pt->DP.resize(n_, n_);
    if (with_dp) {
      pt->record = map_->EvaluateWithJacobian(y.head(n_), &pt->DP);
      ++summary_->jacobian_evaluations;
    } else {
      pt->record = map_->Evaluate(y.head(n_));
      ++summary_->map_evaluations;
    }
    pt->has_dp = with_dp;
    if (!pt->record.ok()) {
      f->kind = Failure::kStep;
      f->outcome = pt->record.outcome;
      f->message = fmt::format("{} at {} = {}: {}", ToString(pt->record.outcome), o_.parameter,
                               FormatDouble(pt->p), pt->record.message);
      return false;
    }
    pt->F = pt->record.z_next - y.head(n_);
    pt->residual = pt->F.lpNorm<Eigen::Infinity>();
    if ((with_dp && !pt->DP.allFinite()) || !std::isfinite(pt->residual)) {
      f->kind = Failure::kStep;
      f->outcome = StepOutcome::kNonFinite;
      f->message = "the return map or its Jacobian is not finite";
      return false;
    }
    return true;
  }

  // dF/dq at pt by central differences in p (one-sided, second order, at a range bound).
  // The two steps' input work gives the input work at p to second order in h as well (a
  // relative error of order h^2 ~ 1e-10), which spares a third evaluation per point.
  bool ComputeFq(Point* pt, Failure* f) {
    const double p = pt->p;
    const double h = fd_step_ * std::max(1.0, std::abs(p));
    const SectionVector z = pt->y.head(n_);
    SectionVector dPdp;
    SectionVector a, b;
    double wa = 0, wb = 0;
    if (info_.Admits(p + h) && info_.Admits(p - h)) {
      if (!Plain(z, p + h, &a, f, &wa) || !Plain(z, p - h, &b, f, &wb)) return false;
      dPdp = (a - b) / (2 * h);
      pt->input_work = 0.5 * (wa + wb);
    } else {
      const double s = info_.Admits(p + 2 * h) ? 1.0 : -1.0;
      if (!Plain(z, p + s * h, &a, f, &wa) || !Plain(z, p + 2 * s * h, &b, f, &wb)) return false;
      // (-3 P(p) + 4 P(p + h) - P(p + 2h)) / (2h), P(p) = z + F.
      dPdp = s * (-3.0 * (z + pt->F) + 4.0 * a - b) / (2 * h);
      pt->input_work = 2.0 * wa - wb;
    }
    pt->Fq = sigma_ * dPdp;
    SetP(p, f);
    return true;
  }

  // Unit null vector of [DP - I, Fq], oriented along `orient`.
  static BVec Tangent(const Point& pt, const BVec& orient, int n) {
    BMat A(n, n + 1);
    A.leftCols(n) = pt.DP - SectionMatrix::Identity(n, n);
    A.col(n) = pt.Fq;
    // The last column of Q in A^T = QR spans the null space of A (rank n).
    const BMat At = A.transpose();
    Eigen::HouseholderQR<BMat> qr(At);
    const BMat Q = qr.householderQ();
    BVec t = Q.col(n);
    if (t.dot(orient) < 0) t = -t;
    return t;
  }

  // Multipliers and test functions at a point with its tangent.
  void Analyse(Point* pt) const {
    pt->multipliers = SortedEigenvalues(pt->DP);
    pt->tests[kTestFold] = pt->tangent[n_];
    pt->tests[kTestPeriodDoubling] = PeriodDoublingTest(pt->DP);
    pt->tests[kTestNeimarkSacker] = NeimarkSackerTest(pt->multipliers);
  }

  // Newton on F(y) = 0, c . (y - y_pred) = 0, with the p-column Fq fixed at `Fq` (a chord
  // in that column: dP/dp changes slowly along a branch and costs two map evaluations).
  // On success *out is the corrected point with its fresh Fq and tangent (oriented by
  // `orient`) and analysed.
  //
  // With `full`, Fq is recomputed at every iterate (full Newton): needed next to a branch
  // point, where the bordered matrix is nearly singular and the chord's error in that column
  // is not small against it.
  bool Correct(const BVec& y_pred, const BVec& c, const SectionVector& Fq0, const BVec& orient,
               Point* out, Failure* f, bool full = false) {
    return Correct(y_pred, y_pred, c, Fq0, orient, out, f, full);
  }
  // The same from `y_start`, with the constraint's hyperplane through `anchor`.
  bool Correct(const BVec& y_start, const BVec& y_pred, const BVec& c, const SectionVector& Fq0,
               const BVec& orient, Point* out, Failure* f, bool full = false) {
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
        f->message = fmt::format(
            "the corrector did not converge in {} iterations (||P(z) - z|| = {:.2e} > {:.1e})",
            k, pt.residual, o_.residual_tolerance);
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
        f->message = "the bordered Jacobian is singular";
        return false;
      }
      BVec dy = lu.solve(rhs);
      // A fixed parameter stays exactly fixed (round-off could carry it out of its range).
      if (fixed_q) dy[n_] = y_pred[n_] - y[n_];
      const double norm = dy.lpNorm<Eigen::Infinity>();
      if (!std::isfinite(norm) || norm > 2.0 * last_norm) {
        f->kind = Failure::kCorrector;
        f->message = fmt::format("the corrector diverges (update {:.2e} after {:.2e})", norm,
                                 last_norm);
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
  void Directions(const Point& base, BVec* d, BVec* c) const {
    if (o_.method == ContinuationMethod::kPseudoArclength) {
      *d = base.tangent;
      *c = base.tangent;
      return;
    }
    const double tq = base.tangent[n_];
    *c = BVec::Zero(n_ + 1);
    (*c)[n_] = 1.0;
    // Natural parameter: q advances by s sign(t_q); z follows the tangent where it is not
    // (nearly) vertical.
    *d = std::abs(tq) > 1e-3 ? BVec(base.tangent / std::abs(tq)) : BVec(std::copysign(1.0, tq) * *c);
  }

  // The point at distance s from base. With `prev` (the point before base) the predictor
  // adds the curvature of the quadratic through prev with base's tangent, and the chord's
  // p-column is extrapolated linearly along the branch: both errors drop from O(s^2) and O(s)
  // to O(s^3) and O(s^2), which saves about two corrector iterations per point.
  bool PointAt(const Point& base, double s, Point* out, Failure* f, const Point* prev = nullptr) {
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
    if (!Correct(y_start, anchor, c, Fq, base.tangent, out, f)) {
      if (f->kind != Failure::kCorrector) return false;
      if (!Correct(anchor, anchor, c, base.Fq, base.tangent, out, f, /*full=*/true)) return false;
    }
    out->arclength = base.arclength + s * sigma_ * Sign();
    return true;
  }


  // The point on the branch at q = qb, between base and `beyond` (a y past the bound).
  bool PointAtBound(const Point& base, const BVec& beyond, double qb, Point* out, Failure* f) {
    const double span = beyond[n_] - base.y[n_];
    const double lambda = span != 0.0 ? (qb - base.y[n_]) / span : 1.0;
    BVec y_pred = base.y + lambda * (beyond - base.y);
    y_pred[n_] = qb;
    BVec c = BVec::Zero(n_ + 1);
    c[n_] = 1.0;
    if (!Correct(y_pred, c, base.Fq, base.tangent, out, f)) {
      if (f->kind != Failure::kCorrector) return false;
      if (!Correct(y_pred, c, base.Fq, base.tangent, out, f, /*full=*/true)) return false;
    }
    out->arclength = base.arclength + Distance(base, *out) * sigma_ * Sign();
    return true;
  }


  // Distance from base along its direction (the s of PointAt).
  double Distance(const Point& base, const Point& p) const {
    BVec d, c;
    Directions(base, &d, &c);
    return o_.method == ContinuationMethod::kPseudoArclength ? c.dot(p.y - base.y)
                                                             : std::abs(p.y[n_] - base.y[n_]);
  }

  // The first gait, solved at p0.
  bool Start(double p0, Point* start) {
    SetStart(p0);
    Failure f;
    if (!SetP(p0, &f)) {
      summary_->start_solve.message = f.message;
      return false;
    }
    summary_->start_solve = FindFixedPoint(*map_, o_.start_solver);
    summary_->map_evaluations += summary_->start_solve.map_evaluations;
    if (!summary_->start_solve.IsSolutionUsable()) return false;
    if (!Evaluate(Make(summary_->start_solve.z, p0), start, &f) || !ComputeFq(start, &f)) {
      summary_->start_solve.termination = FixedPointTermination::kStepFailed;
      summary_->start_solve.message = f.message;
      return false;
    }
    BVec e = BVec::Zero(n_ + 1);
    e[n_] = 1.0;
    start->tangent = Tangent(*start, e, n_);
    Analyse(start);
    return true;
  }

  // The gait figures of a point. Without refine_figures they come from the record of the
  // point's last evaluation (with DP: the same integration of the state) and the input work
  // of the central differences; with it, from one more evaluation with the extras.
  GaitFigures Figures(const Point& pt) {
    if (!o_.refine_figures) {
      StepRecord r = pt.record;
      r.input_work = pt.input_work;
      return FiguresOf(r);
    }
    Failure f;
    SetP(pt.p, &f);
    StepExtras extras;
    extras.refine_monitor_min = o_.refine_figures;
    extras.track_invariant = o_.refine_figures;
    const StepRecord r = map_->Evaluate(pt.y.head(n_), extras);
    ++summary_->map_evaluations;
    return r.ok() ? FiguresOf(r) : FiguresOf(pt.record);
  }

  // Continues from `start` with its tangent oriented along the leg. `sign` is +1 for legs
  // whose arclength counts up (toward `to`), -1 for the backward leg.
  void RunLeg(const Point& start, int sign, Leg* leg) {
    sign_ = sign;
    Point base = start, prev;
    bool has_prev = false;
    double h = h0_;
    const bool natural = o_.method == ContinuationMethod::kNaturalParameter;
    const double q_to = o_.to / sigma_;
    auto bound_termination = [&](double qb) {
      return qb == q_to ? BranchTermination::kReachedTo : BranchTermination::kReachedFrom;
    };
    while (true) {
      if (static_cast<int>(leg->points.size()) >= o_.max_points) {
        End(leg, base, BranchTermination::kMaxPoints,
            fmt::format("{} points accepted (max_points)", o_.max_points));
        return;
      }
      // A step whose predictor leaves the interval goes to the bound instead.
      BVec d, c;
      Directions(base, &d, &c);
      const double q_pred = base.y[n_] + h * d[n_];
      bool at_bound = false;
      double qb = 0;
      Point next;
      Failure f;
      bool ok;
      if (q_pred > qhi_ || q_pred < qlo_) {
        qb = q_pred > qhi_ ? qhi_ : qlo_;
        ok = PointAtBound(base, base.y + h * d, qb, &next, &f);
        at_bound = ok;
      } else {
        ok = PointAt(base, h, &next, &f, has_prev ? &prev : nullptr);
        // The corrector left the parameter's allowed range next to a bound of the interval
        // (which is inside it): end on that bound.
        if (!ok && f.kind == Failure::kRange) {
          const double nearest = base.y[n_] - qlo_ < qhi_ - base.y[n_] ? qlo_ : qhi_;
          if (std::abs(nearest - base.y[n_]) <= h) {
            BVec beyond = base.y;
            beyond[n_] = nearest;
            qb = nearest;
            ok = PointAtBound(base, beyond, qb, &next, &f);
            at_bound = ok;
          }
        }
      }
      if (!ok) {
        ++summary_->rejected_steps;
        if (f.kind == Failure::kStep) {
          const Boundary b = LocateBoundary(base, h, f);
          if (b.moved) {
            if (HandleEvents(base, b.last, Distance(base, b.last), leg)) return;
            Accept(b.last, leg);
            base = leg->points.back();
            has_prev = false;
          }
          if (b.ended) {
            EndPhysical(leg, base, b);
            return;
          }
          h = std::max(hmin_, 0.5 * h);
          continue;
        }
        h *= 0.5;
        if (h < hmin_) {
          End(leg, base, natural && std::abs(base.tangent[n_]) < 0.1
                             ? BranchTermination::kTurningPoint
                             : BranchTermination::kStepTooSmall,
              fmt::format("no correction at steps down to {} (min_step): {}",
                          FormatDouble(hmin_ * sigma_), f.message));
          return;
        }
        continue;
      }
      // Reject steps that turn too fast (or, in natural continuation, reverse in p).
      const double cosine = std::clamp(next.tangent.dot(base.tangent), -1.0, 1.0);
      const bool reversed = natural && next.tangent[n_] * base.tangent[n_] < 0;
      if ((std::acos(cosine) > o_.max_turn || reversed) && h > hmin_) {
        ++summary_->rejected_steps;
        h = std::max(hmin_, 0.5 * h);
        continue;
      }
      if (reversed) {
        End(leg, base, BranchTermination::kTurningPoint,
            "natural-parameter continuation cannot pass the turning point here; use "
            "pseudo-arclength");
        return;
      }
      // A corrected point past a bound: the last point exactly on it.
      if (!at_bound && (next.y[n_] > qhi_ || next.y[n_] < qlo_)) {
        qb = next.y[n_] > qhi_ ? qhi_ : qlo_;
        Point bound_point;
        if (!PointAtBound(base, next.y, qb, &bound_point, &f)) {
          h *= 0.5;
          ++summary_->rejected_steps;
          if (h < hmin_) {
            End(leg, base, BranchTermination::kStepTooSmall,
                "no correction onto the interval's bound: " + f.message);
            return;
          }
          continue;
        }
        next = std::move(bound_point);
        at_bound = true;
      } else if (!at_bound && (next.y[n_] == qhi_ || next.y[n_] == qlo_)) {
        qb = next.y[n_];
        at_bound = true;
      }
      if (HandleEvents(base, next, Distance(base, next), leg)) return;
      prev = std::move(base);
      has_prev = true;
      Accept(std::move(next), leg);
      base = leg->points.back();
      if (at_bound) {
        End(leg, base, bound_termination(qb),
            fmt::format("reached {} = {}", o_.parameter, FormatDouble(Param(qb))));
        return;
      }
      // Step control on the corrector's effort.
      const int k = base.iterations;
      if (k <= 2) {
        h = std::min(hmax_, 1.5 * h);
      } else if (k >= 5) {
        h = std::max(hmin_, 0.6 * h);
      }
    }
  }


  // Detects and locates the events between base and next (at distance s_next), in the
  // order met; true when one of them is in stop_at and ended the leg.
  bool HandleEvents(const Point& base, const Point& next, double s_next, Leg* leg) {
    if (!o_.detect_bifurcations) return false;
    std::vector<BranchEvent> found;
    for (int k = 0; k < kTests; ++k) {
      if (SignChange(base.tests[k], next.tests[k])) {
        BranchEvent e;
        if (Locate(base, next, s_next, k, &e)) found.push_back(std::move(e));
      }
    }
    std::sort(found.begin(), found.end(), [](const BranchEvent& a, const BranchEvent& b) {
      return std::abs(a.arclength) < std::abs(b.arclength);
    });
    const int position = static_cast<int>(leg->points.size()) + 1;
    for (auto& e : found) {
      const bool stop =
          std::find(o_.stop_at.begin(), o_.stop_at.end(), e.type) != o_.stop_at.end();
      leg->events.push_back({e, position});
      if (stop) {
        BranchEvent end = std::move(e);
        const BranchEventType type = end.type;
        end.type = BranchEventType::kEnd;
        end.termination = BranchTermination::kStopEvent;
        end.message = fmt::format("stopped at the {} (stop_at)", ToString(type));
        leg->termination = BranchTermination::kStopEvent;
        leg->message = fmt::format("stopped at the {} at {} = {}", ToString(type),
                                   o_.parameter, FormatDouble(end.parameter));
        leg->events.push_back({std::move(end), position});
        return true;
      }
    }
    return false;
  }
  // (An internal class: the drivers below use these helpers too.)
  bool SetP(double p, Failure* f) {
    if (p == current_p_) return true;
    if (!info_.Admits(p)) {
      f->kind = Failure::kRange;
      f->message = fmt::format("{} = {} is outside its allowed range {}", o_.parameter,
                               FormatDouble(p), info_.RangeText());
      return false;
    }
    map_->SetParameter(o_.parameter, p);
    current_p_ = p;
    return true;
  }

  bool Plain(const SectionVector& z, double p, SectionVector* out, Failure* f,
             double* input_work = nullptr) {
    if (!SetP(p, f)) return false;
    const StepRecord r = map_->Evaluate(z);
    if (input_work != nullptr) *input_work = r.input_work;
    ++summary_->map_evaluations;
    if (!r.ok()) {
      f->kind = Failure::kStep;
      f->outcome = r.outcome;
      f->message = fmt::format("a finite-difference step in {} failed: {}", o_.parameter,
                               r.message);
      return false;
    }
    *out = r.z_next;
    return true;
  }

  double Sign() const { return sign_; }

  static bool SignChange(double a, double b) { return (a < 0 && b >= 0) || (a >= 0 && b < 0); }

  void Accept(Point pt, Leg* leg) {
    leg->points.push_back(std::move(pt));
    if (o_.progress) {
      const Point& p = leg->points.back();
      ContinuationProgress pr;
      pr.label = o_.label;
      pr.points = static_cast<int>(leg->points.size());
      pr.parameter = p.p;
      pr.stable = !p.multipliers.empty() && p.multipliers.front().abs < 1.0;
      o_.progress(pr);
    }
  }

  BranchEvent EventAt(BranchEventType type, const Point& pt) {
    BranchEvent e;
    e.type = type;
    e.parameter = pt.p;
    e.z = pt.y.head(n_);
    e.figures = Figures(pt);
    e.multipliers = pt.multipliers;
    e.stable = !pt.multipliers.empty() && pt.multipliers.front().abs < 1.0;
    e.critical = CriticalMultiplier(type, pt.multipliers);
    e.arclength = pt.arclength;
    return e;
  }

  void End(Leg* leg, const Point& last, BranchTermination t, std::string message) {
    BranchEvent e = EventAt(BranchEventType::kEnd, last);
    e.termination = t;
    e.message = message;
    e.located = true;
    leg->events.push_back({std::move(e), static_cast<int>(leg->points.size()) + 1});
    leg->termination = t;
    leg->message = std::move(message);
  }

  // Locates the zero of test k between base (s = 0) and next (s = s1) by the Illinois
  // method on s; false when the sign change is not an event of that kind.
  bool Locate(const Point& base, const Point& next, double s1, int k, BranchEvent* out) {
    double a = 0.0, b = s1, ga = base.tests[k], gb = next.tests[k];
    Point best = std::abs(ga) < std::abs(gb) ? base : next;
    int side = 0;
    const double tol = o_.event_tolerance;
    int iterations = 0;
    for (; iterations < 60 && std::abs(b - a) * sigma_ > tol && ga != 0 && gb != 0;
         ++iterations) {
      double s = (a * gb - b * ga) / (gb - ga);
      if (!(s > a && s < b)) s = 0.5 * (a + b);
      Point pt;
      Failure f;
      if (!PointAt(base, s, &pt, &f)) {
        s = 0.5 * (a + b);
        if (!PointAt(base, s, &pt, &f)) break;
      }
      const double g = pt.tests[k];
      if (std::abs(g) <= std::abs(best.tests[k])) best = pt;
      if ((g < 0) == (gb < 0)) {
        b = s;
        gb = g;
        if (side == -1) ga *= 0.5;
        side = -1;
      } else {
        a = s;
        ga = g;
        if (side == +1) gb *= 0.5;
        side = +1;
      }
    }
    const BranchEventType type = kTestTypes[k];
    BranchEvent e = EventAt(type, best);
    e.test_value = best.tests[k];
    // The parameter is within the bracket of s (|dp/ds| <= 1 in the metric); at a fold the
    // parameter's error is of second order in it.
    e.bracket = (ga == 0 || gb == 0) ? 0.0 : std::abs(b - a) * sigma_;
    e.located = e.bracket <= tol;
    if (!e.located) {
      e.message = fmt::format("not located: bracket {:.2e} after {} iterations", e.bracket,
                              iterations);
    }
    if (type == BranchEventType::kNeimarkSacker) {
      // A neutral saddle (two real multipliers with product 1) also changes this sign.
      if (!(e.critical.im > 0.0 && std::abs(e.critical.abs - 1.0) < kNeimarkSackerModulusTolerance)) {
        return false;
      }
    }
    *out = std::move(e);
    return true;
  }

  // What LocateBoundary found.
  struct Boundary {
    bool ended = false;  // the branch ends within `bracket` beyond `last`
    bool moved = false;  // `last` is a new point on the branch
    Point last;
    double bracket = 0.0;
    Failure failure;
  };

  // A failing step at distance h from base: bisection with a moving base (each success
  // becomes the base, so a failure is always a short, accurate predictor away from a point on
  // the branch), then a verification step well beyond the located boundary. When that step
  // succeeds the first failure came from the predictor, not from the branch: not ended, and
  // `last` is the verification point.
  Boundary LocateBoundary(const Point& base, double h, const Failure& failure) {
    Boundary b;
    b.last = base;
    b.failure = failure;
    double d = h;
    const double tol = o_.end_tolerance > 0 ? o_.end_tolerance : o_.event_tolerance;
    while (d * sigma_ > tol) {
      const double half = 0.5 * d;
      Point pt;
      Failure f;
      if (PointAt(b.last, half, &pt, &f)) {
        b.last = std::move(pt);
        b.moved = true;
        d -= half;
      } else {
        d = half;
        b.failure = f;
      }
    }
    Point pt;
    Failure f;
    const double probe = 4.0 * std::max(d, tol / sigma_);
    if (PointAt(b.last, probe, &pt, &f)) {
      b.last = std::move(pt);
      b.moved = true;
      return b;
    }
    if (f.kind == Failure::kStep) b.failure = f;
    b.ended = true;
    b.bracket = d * sigma_;
    return b;
  }

  void EndPhysical(Leg* leg, const Point& last, const Boundary& b) {
    const BranchEventType type = b.failure.physical() ? EventTypeOfFailure(b.failure.outcome)
                                                      : BranchEventType::kEnd;
    BranchEvent e = EventAt(type, last);
    e.bracket = b.bracket;
    e.located = true;
    e.outcome = b.failure.outcome;
    e.termination = type == BranchEventType::kEnd ? BranchTermination::kStepFailed
                                                  : BranchTermination::kPhysicalEnd;
    e.message = fmt::format("{}; the last gait has period {:.6g} and monitor minimum {:.3g}",
                            b.failure.message, e.figures.period, e.figures.thetaH_dot_min);
    leg->termination = e.termination;
    leg->message = fmt::format("the step fails beyond {} = {} (bracket {:.1e}): {}",
                               o_.parameter, FormatDouble(e.parameter), e.bracket, e.message);
    leg->events.push_back({std::move(e), static_cast<int>(leg->points.size()) + 1});
  }

  // Residuals below this multiple of the tolerance switch the corrector's next evaluation to
  // one with DP (see Correct).
  static constexpr double kJacobianSwitch = 1e4;

  // A Neimark-Sacker point has a complex pair on the unit circle; the location leaves the
  // modulus within about the test function's slope times the bracket of 1e-10 of 1.
  static constexpr double kNeimarkSackerModulusTolerance = 1e-4;

  std::unique_ptr<ReturnMap> map_;
  const ContinuationOptions& o_;
  BranchSummary* summary_;
  ParameterInfo info_;
  int n_ = 0;
  double sigma_ = 1.0, h0_ = 0.0, hmax_ = 0.0, hmin_ = 0.0, qlo_ = 0.0, qhi_ = 0.0;
  double fd_step_ = 0.0;
  double current_p_ = 0.0;
  double start_ = std::numeric_limits<double>::quiet_NaN();
  double qstart_ = std::numeric_limits<double>::quiet_NaN();
  int sign_ = 1;
};

BranchPoint ToBranchPoint(const Point& pt, GaitFigures figures, int n) {
  BranchPoint b;
  b.parameter = pt.p;
  b.z = pt.y.head(n);
  b.figures = figures;
  b.multipliers = pt.multipliers;
  b.max_multiplier_abs = pt.multipliers.empty() ? 0.0 : pt.multipliers.front().abs;
  b.stable = b.max_multiplier_abs < 1.0;
  b.residual = pt.residual;
  b.arclength = pt.arclength;
  b.corrector_iterations = pt.iterations;
  return b;
}

void CheckAgainstMap(const ReturnMap& map, const ContinuationOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("continuation options: " + why);
  const ParameterInfo* info = nullptr;
  const auto infos = map.parameter_info();
  std::string known;
  for (const auto& i : infos) {
    known += (known.empty() ? "" : ", ") + i.name;
    if (i.name == o.parameter) info = &i;
  }
  if (info == nullptr) {
    throw std::invalid_argument(fmt::format(
        "continuation parameter '{}' is not a parameter of model {}: one of {}", o.parameter,
        map.model_name(), known));
  }
  for (auto [field, v] : {std::pair<const char*, double>{"from", o.from}, {"to", o.to}}) {
    if (!info->Admits(v)) {
      throw std::invalid_argument(fmt::format("continuation {}: {} = {} is out of range: {}",
                                              field, o.parameter, FormatDouble(v),
                                              info->RangeText()));
    }
  }
  if (o.start_solver.initial_guess && o.start_solver.initial_guess->size() != map.dim()) {
    throw std::invalid_argument(fmt::format(
        "continuation start_solver.initial_guess has {} entries; model {} needs {}",
        o.start_solver.initial_guess->size(), map.model_name(), map.dim()));
  }
}

// Assembles the summary from the legs: backward leg reversed, the start, the forward leg.
void Assemble(Continuer& c, const Point& start, Leg& back, Leg& fwd, BranchSummary* s,
              const std::function<GaitFigures(const Point&)>& figures) {
  const int nb = static_cast<int>(back.points.size());
  // Backward events: leg position k lies between leg points k-1 and k (k = 0: the start);
  // merged, leg point j (start = 0) has index nb - j.
  for (auto it = back.events.rbegin(); it != back.events.rend(); ++it) {
    BranchEvent e = it->event;
    e.after_point = nb - it->position;
    s->events.push_back(std::move(e));
  }
  for (int j = nb - 1; j >= 0; --j) {
    s->points.push_back(ToBranchPoint(back.points[j], figures(back.points[j]), c.n()));
  }
  s->points.push_back(ToBranchPoint(start, figures(start), c.n()));
  for (const auto& p : fwd.points) s->points.push_back(ToBranchPoint(p, figures(p), c.n()));
  for (const auto& le : fwd.events) {
    BranchEvent e = le.event;
    e.after_point = nb + le.position - 1;
    s->events.push_back(std::move(e));
  }
  s->termination = fwd.termination;
  s->message = fwd.message;
  s->backward_termination = back.termination;
  s->backward_message = back.message;
}

}  // namespace

BranchSummary ContinueBranch(const ReturnMap& map, const ContinuationOptions& options) {
  CheckAgainstMap(map, options);
  const auto t0 = Clock::now();
  BranchSummary s;
  s.label = options.label;
  s.parameter = options.parameter;
  s.from = options.from;
  s.to = options.to;
  s.start = std::isnan(options.start) ? options.from : options.start;
  s.method = options.method;
  s.period = MapIterations(map);
  Continuer c(map, options, &s);
  Point start;
  if (!c.Start(s.start, &start)) {
    s.termination = BranchTermination::kStartFailed;
    s.message = fmt::format("no gait at {} = {}: {}", options.parameter, FormatDouble(s.start),
                            s.start_solve.message);
    BranchEvent e;
    e.type = BranchEventType::kEnd;
    e.parameter = s.start;
    e.termination = BranchTermination::kStartFailed;
    e.message = s.message;
    s.events.push_back(std::move(e));
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return s;
  }
  if (options.progress) {
    ContinuationProgress pr;
    pr.label = options.label;
    pr.points = 1;
    pr.parameter = start.p;
    pr.stable = start.multipliers.front().abs < 1.0;
    options.progress(pr);
  }
  const double dir = options.to > options.from ? 1.0 : -1.0;
  auto oriented = [&](double sign) {
    Point p = start;
    if (p.tangent[c.n()] * sign * dir < 0) p.tangent = -p.tangent;
    // Re-run the tests with this orientation (the fold test is the tangent's p-component).
    p.tests[0] = p.tangent[c.n()];
    return p;
  };
  Leg fwd, back;
  if (s.start != options.to) c.RunLeg(oriented(+1.0), +1, &fwd);
  if (s.start != options.from) c.RunLeg(oriented(-1.0), -1, &back);
  // Figures at every point: one plain evaluation each, in branch order.
  auto figures = [&c](const Point& pt) { return c.Figures(pt); };
  Assemble(c, start, back, fwd, &s, figures);
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return s;
}

namespace {

// ||P(z) - z|| of a period-2 gait started at offset e from the period-1 point is about 2e
// (P maps z* + e v to about z* - e v); below half of that the corrector went back to the
// period-1 branch.
constexpr double kPeriodTwoSeparation = 1.0;

}  // namespace

BranchSummary ContinuePeriodDoubled(const ReturnMap& map, const BranchEvent& event,
                                    const ContinuationOptions& options) {
  if (event.type != BranchEventType::kPeriodDoubling) {
    throw std::invalid_argument(fmt::format(
        "branch switching needs a period_doubling event, got a {} event", ToString(event.type)));
  }
  CheckAgainstMap(map, options);
  if (event.z.size() != map.dim() || !event.z.allFinite() || !std::isfinite(event.parameter)) {
    throw std::invalid_argument(fmt::format(
        "branch switching: the event's gait must be {} finite numbers and a finite parameter",
        map.dim()));
  }
  const double lo = std::min(options.from, options.to), hi = std::max(options.from, options.to);
  if (!(event.parameter >= lo && event.parameter <= hi)) {
    throw std::invalid_argument(fmt::format(
        "branch switching: the period doubling at {} = {} is outside [{}, {}]", options.parameter,
        FormatDouble(event.parameter), FormatDouble(lo), FormatDouble(hi)));
  }
  const auto t0 = Clock::now();
  BranchSummary s;
  s.label = options.label;
  s.parameter = options.parameter;
  s.from = options.from;
  s.to = options.to;
  s.start = event.parameter;
  s.method = options.method;
  s.period = 2 * MapIterations(map);
  s.origin = fmt::format("period doubling at {} = {}", options.parameter,
                         FormatDouble(event.parameter));
  auto fail = [&](std::string why) {
    s.termination = BranchTermination::kSwitchFailed;
    s.message = "branch switching failed: " + why;
    s.start_solve.termination = FixedPointTermination::kStepFailed;
    s.start_solve.message = s.message;
    BranchEvent e;
    e.type = BranchEventType::kEnd;
    e.parameter = event.parameter;
    e.termination = BranchTermination::kSwitchFailed;
    e.message = s.message;
    s.events.push_back(std::move(e));
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return s;
  };
  // The period-1 side: DP, the critical eigenvector and the branch tangent there.
  Continuer c1(map, options, &s);
  const int n = c1.n();
  Point p1;
  Failure f;
  c1.SetStart(event.parameter);
  if (!c1.Evaluate(c1.Make(event.z, event.parameter), &p1, &f) || !c1.ComputeFq(&p1, &f)) {
    return fail(f.message);
  }
  BVec eq = BVec::Zero(n + 1);
  eq[n] = 1.0;
  p1.tangent = Continuer::Tangent(p1, eq, n);
  SectionVector v;
  double mu = 0.0;
  if (!RealEigenvector(p1.DP, -1.0, &v, &mu)) return fail("DP has no real multiplier near -1");
  // Direction of the new branch: the eigenvector, orthogonal to the period-1 tangent (the
  // period-1 branch meets that hyperplane only at distance ~sqrt(offset)).
  BVec d = BVec::Zero(n + 1);
  d.head(n) = v;
  d -= d.dot(p1.tangent) * p1.tangent;
  d.normalize();
  // The period-2 side: P o P.
  const IteratedReturnMap map2(map.Clone(), 2);
  Continuer c2(map2, options, &s);
  c2.SetStart(event.parameter);
  Point base;
  if (!c2.Evaluate(p1.y, &base, &f) || !c2.ComputeFq(&base, &f)) return fail(f.message);
  const double scale = options.switch_offset / d.head(n).lpNorm<Eigen::Infinity>();
  Point start;
  if (!c2.Correct(p1.y + scale * d, d, base.Fq, d, &start, &f, /*full=*/true)) {
    return fail("no period-2 gait next to the period doubling: " + f.message);
  }
  SectionVector once;
  if (!c1.Plain(start.y.head(n), start.p, &once, &f)) return fail(f.message);
  const double separation = (once - start.y.head(n)).lpNorm<Eigen::Infinity>();
  if (separation < kPeriodTwoSeparation * options.switch_offset) {
    return fail(fmt::format(
        "the corrector returned to the period-1 gait (||P(z) - z|| = {:.2e} < {:.2e})",
        separation, kPeriodTwoSeparation * options.switch_offset));
  }
  s.start = start.p;
  s.start_solve.termination = FixedPointTermination::kConverged;
  s.start_solve.z = start.y.head(n);
  s.start_solve.residual = start.residual;
  s.start_solve.iterations = start.iterations;
  s.start_solve.message = fmt::format(
      "branch switching: offset {:.1e} along the eigenvector of multiplier {:.6f}, "
      "||P(z) - z|| = {:.2e}, ||P(P(z)) - z|| = {:.2e}",
      options.switch_offset, mu, separation, start.residual);
  if (options.progress) {
    ContinuationProgress pr;
    pr.label = options.label;
    pr.points = 1;
    pr.parameter = start.p;
    pr.stable = start.multipliers.front().abs < 1.0;
    options.progress(pr);
  }
  Leg fwd, back;
  back.message = "a switched branch is continued away from the bifurcation only";
  c2.RunLeg(start, +1, &fwd);
  auto figures = [&c2](const Point& pt) { return c2.Figures(pt); };
  Assemble(c2, start, back, fwd, &s, figures);
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return s;
}

namespace {

// The summary of a branch whose first gait was not found.
BranchSummary NoStart(const ContinuationOptions& o, const std::string& why) {
  BranchSummary s;
  s.label = o.label;
  s.parameter = o.parameter;
  s.from = o.from;
  s.to = o.to;
  s.start = std::isnan(o.start) ? o.from : o.start;
  s.method = o.method;
  s.start_solve.termination = FixedPointTermination::kNoProgress;
  s.start_solve.message = why;
  s.start_solve.residual = std::numeric_limits<double>::quiet_NaN();
  s.termination = BranchTermination::kStartFailed;
  s.message = fmt::format("no gait at {} = {}: {}", o.parameter, FormatDouble(s.start), why);
  BranchEvent e;
  e.type = BranchEventType::kEnd;
  e.parameter = s.start;
  e.termination = BranchTermination::kStartFailed;
  e.message = s.message;
  s.events.push_back(std::move(e));
  return s;
}

}  // namespace

std::vector<BranchSummary> RunBranches(
    const ReturnMap& map, const std::vector<BranchJob>& jobs, int threads,
    const std::function<void(const ContinuationProgress&)>& progress) {
  if (threads < 0 || threads > 1024) {
    throw std::invalid_argument(
        fmt::format("threads = {} is out of range: allowed 0 (all cores) .. 1024", threads));
  }
  // Everything that can be wrong with the input is checked before any branch starts.
  for (const auto& job : jobs) {
    auto m = map.Clone();
    try {
      m->SetParameters(job.settings, {});
      CheckAgainstMap(*m, job.options);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("branch {}: {}", job.label, e.what()));
    }
  }
  std::vector<std::vector<BranchSummary>> results(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  std::mutex progress_mutex;
  std::atomic<std::size_t> next{0};
  auto run = [&](std::size_t i) {
    const BranchJob& job = jobs[i];
    auto m = map.Clone();
    m->SetParameters(job.settings, {});
    ContinuationOptions o = job.options;
    if (o.label.empty()) o.label = job.label;
    if (progress || o.progress) {
      auto own = o.progress;
      o.progress = [&progress_mutex, &progress, own](const ContinuationProgress& p) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        if (own) own(p);
        if (progress) progress(p);
      };
    }
    std::string start_failure;
    bool start_found = true;
    if (job.find_start) {
      auto at = m->Clone();
      at->SetParameter(o.parameter, std::isnan(o.start) ? o.from : o.start);
      const std::optional<SectionVector> z = job.find_start(*at, &start_failure);
      if (z) {
        o.start_solver.initial_guess = *z;
      } else {
        start_found = false;
      }
    }
    BranchSummary b = start_found ? ContinueBranch(*m, o) : NoStart(o, start_failure);
    b.settings = job.settings;
    results[i].push_back(std::move(b));
    if (!job.switch_period_doubling) return;
    std::vector<BranchEvent> doublings;
    for (const auto* e : results[i].front().EventsOf(BranchEventType::kPeriodDoubling)) {
      if (e->located) doublings.push_back(*e);
    }
    for (const auto& e : doublings) {
      ContinuationOptions o2 = o;
      o2.label = fmt::format("{}/period2@{}", o.label, FormatDouble(e.parameter));
      BranchSummary b2 = ContinuePeriodDoubled(*m, e, o2);
      b2.settings = job.settings;
      results[i].push_back(std::move(b2));
    }
  };
  auto worker = [&]() {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      try {
        run(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  internal::RunOnThreads(internal::PoolSize(threads, jobs.size()), worker);
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  std::vector<BranchSummary> out;
  for (auto& r : results) {
    for (auto& b : r) out.push_back(std::move(b));
  }
  return out;
}

std::vector<BranchJob> FamilyJobs(const ContinuationOptions& options,
                                  const std::string& family_parameter,
                                  const std::vector<double>& values, bool switch_period_doubling) {
  if (family_parameter == options.parameter) {
    throw std::invalid_argument(fmt::format(
        "the family parameter '{}' must differ from the continued parameter", family_parameter));
  }
  std::vector<BranchJob> jobs;
  for (double v : values) {
    BranchJob job;
    job.label = fmt::format("{}={}", family_parameter, FormatDouble(v));
    job.settings = {{family_parameter, v}};
    job.options = options;
    job.options.label = job.label;
    job.switch_period_doubling = switch_period_doubling;
    jobs.push_back(std::move(job));
  }
  return jobs;
}

}  // namespace gaitcont
