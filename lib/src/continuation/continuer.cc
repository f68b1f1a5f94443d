// The map along a branch: a Continuer's clone of the return map at y = (z, q), with DP,
// dF/dq = sigma dP/dp by central differences, the branch tangent, the multipliers and test
// functions of a point, the first gait, and the gait figures of a point.
#include "continuer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "gaitcont/poincare/fixed_point.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/gait.h"

namespace gaitcont::internal {

BVec ParameterAxis(int n) {
  BVec e = BVec::Zero(n + 1);
  e[n] = 1.0;
  return e;
}

BVec Tangent(const Point& pt, const BVec& orient, int n) {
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

Continuer::Continuer(const ReturnMap& map, const ContinuationOptions& o, BranchSummary* summary)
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

// p of q = p / sigma; the interval's bounds and the start come back exactly (q * sigma
// may differ from them in the last bit).
double Continuer::Param(double q) const {
  if (q == qlo_) return std::min(o_.from, o_.to);
  if (q == qhi_) return std::max(o_.from, o_.to);
  if (q == qstart_) return start_;
  return q * sigma_;
}

void Continuer::SetStart(double p) {
  start_ = p;
  qstart_ = p / sigma_;
}

BVec Continuer::Make(const SectionVector& z, double p) const {
  BVec y(n_ + 1);
  y.head(n_) = z;
  y[n_] = p / sigma_;
  return y;
}

bool Continuer::SetP(double p, Failure* f) {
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

// P and (with_dp) DP at y.
bool Continuer::Evaluate(const BVec& y, Point* pt, Failure* f, bool with_dp) {
  pt->y = y;
  pt->p = Param(y[n_]);
  if (!y.allFinite()) {  // (the map would throw on a non-finite section state)
    f->kind = Failure::kCorrector;
    f->time = 0.0;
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
    f->time = pt->record.duration;
    f->message = fmt::format("{} at {} = {}: {}", ToString(f->outcome), o_.parameter,
                             FormatDouble(pt->p), pt->record.message);
    return false;
  }
  pt->F = pt->record.z_next - y.head(n_);
  pt->residual = pt->F.lpNorm<Eigen::Infinity>();
  if ((with_dp && !pt->DP.allFinite()) || !std::isfinite(pt->residual)) {
    f->kind = Failure::kStep;
    f->outcome = StepOutcome::kNonFinite;
    f->time = pt->record.duration;
    f->message = "the return map or its Jacobian is not finite";
    return false;
  }
  return true;
}

bool Continuer::Plain(const SectionVector& z, double p, SectionVector* out, Failure* f,
                      double* input_work) {
  if (!SetP(p, f)) return false;
  const StepRecord r = map_->Evaluate(z);
  if (input_work != nullptr) *input_work = r.input_work;
  ++summary_->map_evaluations;
  if (!r.ok()) {
    f->kind = Failure::kStep;
    f->outcome = r.outcome;
    f->time = r.duration;
    f->message = fmt::format("a finite-difference step in {} failed: {}", o_.parameter, r.message);
    return false;
  }
  *out = r.z_next;
  return true;
}

// dF/dq at pt by central differences in p (one-sided, second order, at a range bound, or
// where the step fails on one side: a point within h of the branch's physical end, whose
// own step succeeds). The two steps' input work gives the input work at p to second order in
// h as well (a relative error of order h^2 ~ 1e-10), which spares a third evaluation per point.
bool Continuer::ComputeFq(Point* pt, Failure* f) {
  const double p = pt->p;
  const double h = fd_step_ * std::max(1.0, std::abs(p));
  const SectionVector z = pt->y.head(n_);
  SectionVector dPdp;
  SectionVector a, b;
  double wa = 0, wb = 0;
  // (-3 P(p) + 4 P(p + s h) - P(p + 2 s h)) / (2 s h), P(p) = z + F.
  auto one_sided = [&](double s, Failure* fs) {
    if (!info_.Admits(p + 2 * s * h)) return false;
    if (!Plain(z, p + s * h, &a, fs, &wa) || !Plain(z, p + 2 * s * h, &b, fs, &wb)) return false;
    dPdp = s * (-3.0 * (z + pt->F) + 4.0 * a - b) / (2 * h);
    pt->input_work = 2.0 * wa - wb;
    return true;
  };
  if (info_.Admits(p + h) && info_.Admits(p - h)) {
    if (Plain(z, p + h, &a, f, &wa) && Plain(z, p - h, &b, f, &wb)) {
      dPdp = (a - b) / (2 * h);
      pt->input_work = 0.5 * (wa + wb);
    } else {
      Failure ignored;
      if (!one_sided(1.0, &ignored) && !one_sided(-1.0, &ignored)) return false;  // *f: central
    }
  } else if (!one_sided(info_.Admits(p + 2 * h) ? 1.0 : -1.0, f)) {
    return false;
  }
  pt->Fq = sigma_ * dPdp;
  SetP(p, f);
  return true;
}

// Multipliers and test functions at a point with its tangent.
void Continuer::Analyse(Point* pt) const {
  pt->multipliers = SortedEigenvalues(pt->DP);
  pt->tests[kTestFold] = pt->tangent[n_];
  pt->tests[kTestPeriodDoubling] = PeriodDoublingTest(pt->DP);
  pt->tests[kTestNeimarkSacker] = NeimarkSackerTest(pt->multipliers);
}

bool Continuer::StartAt(const SectionVector& z, double p, Point* pt, Failure* f) {
  SetStart(p);
  return Evaluate(Make(z, p), pt, f) && ComputeFq(pt, f);
}

bool Continuer::Start(double p0, Point* start) {
  Failure f;
  if (!SetP(p0, &f)) {
    summary_->start_solve.message = f.message;
    return false;
  }
  summary_->start_solve = FindFixedPoint(*map_, o_.start_solver);
  summary_->map_evaluations += summary_->start_solve.map_evaluations;
  if (!summary_->start_solve.IsSolutionUsable()) return false;
  if (!StartAt(summary_->start_solve.z, p0, start, &f)) {
    summary_->start_solve.termination = FixedPointTermination::kStepFailed;
    summary_->start_solve.message = f.message;
    return false;
  }
  start->tangent = Tangent(*start, ParameterAxis(n_), n_);
  Analyse(start);
  return true;
}

// Without refine_figures the figures come from the record of the point's last evaluation
// (with DP: the same integration of the state) and the input work of the central
// differences; with it, from one more evaluation with the extras.
GaitFigures Continuer::Figures(const Point& pt) {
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

}  // namespace gaitcont::internal
