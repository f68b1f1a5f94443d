// Two-parameter continuation of bifurcation curves (bifurcation_curve.h).
// The file is longer than 500 lines: the Curve class (defining system, corrector, follower,
// codimension-two tests) shares its state throughout and reads as one unit.
#include "gaitcont/continuation/bifurcation_curve.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "gaitcont/common/interrupt.h"
#include "gaitcont/model/parameter.h"

namespace gaitcont {

namespace {

using Clock = std::chrono::steady_clock;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

// The matrix whose singularity defines the bifurcation.
Matrix DefiningMatrix(CurveKind kind, const SectionMatrix& DP) {
  const Eigen::Index n = DP.rows();
  const Matrix I = Matrix::Identity(n, n);
  switch (kind) {
    case CurveKind::kFold:
      return Matrix(DP) - I;
    case CurveKind::kPeriodDoubling:
      return Matrix(DP) + I;
    case CurveKind::kNeimarkSacker: {
      const Matrix B = BialternateSquare(DP);
      return B - Matrix::Identity(B.rows(), B.cols());
    }
  }
  return I;
}

// The test functions of the other multipliers, whose sign changes along a curve are its
// codimension-two points. `critical` indexes the multipliers the curve is about.
struct Codim2Tests {
  double plus_one = 1.0;   // prod (mu - 1) over the others' real parts (a second +1)
  double minus_one = 1.0;  // prod (mu + 1) (a second -1)
  double unit_pair = 1.0;  // prod over the others' complex pairs of (|mu|^2 - 1)
};

bool IsComplex(const Multiplier& m) { return std::abs(m.im) > 1e-9 * std::max(1.0, m.abs); }

class Curve {
 public:
  Curve(const ReturnMap& map, const CurveOptions& o) : work_(map.Clone()), o_(o), n_(map.dim()) {}

  long evaluations() const { return evaluations_; }

  // Evaluates the system at u: F, DP and the multipliers. False when the step fails (its
  // outcome and message kept) or the parameters are not admitted.
  bool Evaluate(const Vector& u, Vector* F, SectionMatrix* DP, StepRecord* rec) {
    try {
      work_->SetParameters({{o_.parameter, u[n_]}, {o_.parameter2, u[n_ + 1]}}, {});
    } catch (const std::invalid_argument& e) {
      failure_outcome_ = StepOutcome::kHeelStrike;
      failure_message_ = e.what();
      parameters_refused_ = true;
      return false;
    }
    SectionMatrix J;
    *rec = work_->EvaluateWithJacobian(u.head(n_), &J);
    ++evaluations_;
    if (!rec->ok()) {
      failure_outcome_ = rec->outcome;
      failure_message_ = rec->message;
      parameters_refused_ = false;
      return false;
    }
    *F = rec->z_next - u.head(n_);
    *DP = J;
    return true;
  }

  // The bordered test function of A (Govaerts' minimally augmented system).
  double Test(const Matrix& A) const {
    const Eigen::Index m = A.rows();
    Matrix K(m + 1, m + 1);
    K.topLeftCorner(m, m) = A;
    K.topRightCorner(m, 1) = b_;
    K.bottomLeftCorner(1, m) = c_.transpose();
    K(m, m) = 0.0;
    Vector rhs = Vector::Zero(m + 1);
    rhs[m] = 1.0;
    const Vector x = K.fullPivLu().solve(rhs);
    return x[m];
  }

  // Borders from the singular vectors of A for its smallest singular value.
  void UpdateBorders(const Matrix& A) {
    Eigen::JacobiSVD<Matrix> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    b_ = svd.matrixU().col(A.rows() - 1);
    c_ = svd.matrixV().col(A.cols() - 1);
  }

  // H(u) = [F; g]: false when the map cannot be evaluated at u.
  bool System(const Vector& u, Vector* H, SectionMatrix* DP = nullptr, StepRecord* rec = nullptr) {
    Vector F;
    SectionMatrix J;
    StepRecord r;
    if (!Evaluate(u, &F, &J, &r)) return false;
    H->resize(n_ + 1);
    H->head(n_) = F;
    const Matrix A = DefiningMatrix(o_.kind, J);
    if (b_.size() != A.rows()) UpdateBorders(A);  // the first evaluation
    (*H)[n_] = Test(A);
    if (DP) *DP = J;
    if (rec) *rec = std::move(r);
    return true;
  }

  // dH/du: the fixed-point rows' z-columns exact (DP - I), the rest by central differences.
  bool Jacobian(const Vector& u, const SectionMatrix& DP, Matrix* J) {
    J->setZero(n_ + 1, n_ + 2);
    std::optional<Vector> H0;  // H(u), for a one-sided difference next to a parameter bound
    for (int j = 0; j < n_ + 2; ++j) {
      const double h = o_.difference_step * std::max(1.0, std::abs(u[j]));
      Vector up = u, um = u;
      up[j] += h;
      um[j] -= h;
      Vector Hp, Hm;
      const bool plus = System(up, &Hp), minus = plus ? System(um, &Hm) : false;
      if (plus && minus) {
        J->col(j) = (Hp - Hm) / (2 * h);
        continue;
      }
      // One side refused (e.g. R = 0 minus h): the other side's difference, first order.
      if (!plus && !System(um, &Hm)) return false;
      if (!H0) {
        H0.emplace();
        if (!System(u, &*H0)) return false;
      }
      J->col(j) = plus ? Vector((Hp - *H0) / h) : Vector((*H0 - Hm) / h);
    }
    J->topLeftCorner(n_, n_) = Matrix(DP) - Matrix::Identity(n_, n_);
    return true;
  }

  // The unit tangent of the curve at u (the null vector of dH/du), oriented along `like`.
  static Vector Tangent(const Matrix& J, const Vector& like) {
    Eigen::FullPivLU<Matrix> lu(J);
    Matrix K = lu.kernel();
    Vector t = K.col(0);
    if (K.cols() > 1) {
      // A rank drop (a branch point of the curve): keep the direction nearest the old one.
      t = K * (K.transpose() * like);
      if (t.norm() == 0) t = K.col(0);
    }
    t.normalize();
    if (like.size() == t.size() && t.dot(like) < 0) t = -t;
    return t;
  }

  // Newton on [H(u); constraint(u)] = 0 where the last equation is either the arclength
  // condition t . (u - u0) = 0 or p2 = value (landing on a bound). Returns the point.
  std::optional<Vector> Correct(Vector u, const Vector& u0, const Vector& t,
                                std::optional<std::pair<int, double>> fix, int* iterations) {
    for (int it = 0; it < o_.max_corrector_iterations; ++it) {
      if (InterruptRequested()) return std::nullopt;
      Vector H;
      SectionMatrix DP;
      if (!System(u, &H, &DP)) return std::nullopt;
      const double c = fix ? u[fix->first] - fix->second : t.dot(u - u0);
      const double res = std::max(H.lpNorm<Eigen::Infinity>(), std::abs(c));
      if (res <= o_.residual_tolerance) {
        *iterations = it;
        // On a bound, exactly on it (Newton leaves it within the tolerance).
        if (fix) u[fix->first] = fix->second;
        return u;
      }
      Matrix J;
      if (!Jacobian(u, DP, &J)) return std::nullopt;
      Matrix A(n_ + 2, n_ + 2);
      A.topRows(n_ + 1) = J;
      Vector rhs(n_ + 2);
      rhs.head(n_ + 1) = -H;
      if (fix) {
        A.row(n_ + 1).setZero();
        A(n_ + 1, fix->first) = 1.0;
      } else {
        A.row(n_ + 1) = t.transpose();
      }
      rhs[n_ + 1] = -c;
      const Vector du = A.fullPivLu().solve(rhs);
      if (!du.allFinite()) return std::nullopt;
      u += du;
    }
    return std::nullopt;
  }

  // The point's multipliers, figures and critical multiplier.
  CurvePoint MakePoint(const Vector& u) {
    CurvePoint p;
    p.z = u.head(n_);
    p.p1 = u[n_];
    p.p2 = u[n_ + 1];
    Vector H;
    SectionMatrix DP;
    StepRecord rec;
    if (System(u, &H, &DP, &rec)) {
      p.multipliers = SortedEigenvalues(DP);
      p.figures = FiguresOf(rec);
      p.critical = CriticalMultiplier(EventTypeOf(o_.kind), p.multipliers);
      UpdateBorders(DefiningMatrix(o_.kind, DP));
    }
    return p;
  }

  Codim2Tests TestsOf(const CurvePoint& p) const {
    Codim2Tests t;
    // The multipliers the curve is about: the critical one (and its conjugate for NS).
    std::vector<Multiplier> others;
    bool skipped = false, skipped_conjugate = o_.kind != CurveKind::kNeimarkSacker;
    for (const Multiplier& m : p.multipliers) {
      if (!skipped && m.re == p.critical.re && m.im == p.critical.im) {
        skipped = true;
        continue;
      }
      if (!skipped_conjugate && m.re == p.critical.re && m.im == -p.critical.im) {
        skipped_conjugate = true;
        continue;
      }
      others.push_back(m);
    }
    for (std::size_t i = 0; i < others.size(); ++i) {
      const Multiplier& m = others[i];
      if (IsComplex(m)) {
        if (m.im > 0) t.unit_pair *= m.abs * m.abs - 1.0;
        continue;
      }
      t.plus_one *= m.re - 1.0;
      t.minus_one *= m.re + 1.0;
    }
    return t;
  }

  // The label of a codimension-two point between a and b, or empty.
  std::string Label(const CurvePoint& a, const CurvePoint& b, const Vector& ta,
                    const Vector& tb) const {
    const Codim2Tests x = TestsOf(a), y = TestsOf(b);
    auto crossed = [](double u, double v) { return (u < 0) != (v < 0); };
    switch (o_.kind) {
      case CurveKind::kFold: {
        // The curve turns back in the parameter plane: a cusp.
        const double turn = ta[n_] * tb[n_] + ta[n_ + 1] * tb[n_ + 1];
        if (turn < 0) return "cusp";
        if (crossed(x.minus_one, y.minus_one)) return "fold_flip";
        if (crossed(x.plus_one, y.plus_one)) return "one_one_resonance";
        if (crossed(x.unit_pair, y.unit_pair)) return "fold_ns";
        return "";
      }
      case CurveKind::kPeriodDoubling:
        if (crossed(x.plus_one, y.plus_one)) return "fold_flip";
        if (crossed(x.minus_one, y.minus_one)) return "one_two_resonance";
        if (crossed(x.unit_pair, y.unit_pair)) return "flip_ns";
        return "";
      case CurveKind::kNeimarkSacker: {
        // cos of the pair's angle crossing -1/2 (1:3) or 0 (1:4).
        const double ka = a.critical.re / std::max(a.critical.abs, 1e-300);
        const double kb = b.critical.re / std::max(b.critical.abs, 1e-300);
        if (crossed(ka + 0.5, kb + 0.5)) return "one_three_resonance";
        if (crossed(ka, kb)) return "one_four_resonance";
        if (crossed(x.plus_one, y.plus_one)) return "fold_ns";
        if (crossed(x.minus_one, y.minus_one)) return "flip_ns";
        return "";
      }
    }
    return "";
  }

  // Follows the curve from u0 along t0 until a bound, an end or max_points.
  CurveEnd Follow(const Vector& u0, Vector t0, std::vector<CurvePoint>* out,
                  std::vector<Vector>* tangents) {
    Vector u = u0, t = t0;
    double h = o_.initial_step;
    CurveEnd end;
    for (int k = 0; k < o_.max_points; ++k) {
      if (InterruptRequested()) {
        end.termination = CurveTermination::kInterrupted;
        end.message = "interrupted";
        return end;
      }
      const Vector pred = u + h * t;
      int iterations = 0;
      std::optional<Vector> next;
      // Landing on a bound of p2 or p1 when the predictor crosses it.
      std::optional<std::pair<int, double>> bound;
      if (pred[n_ + 1] > o_.to2) bound = std::pair{n_ + 1, o_.to2};
      if (pred[n_ + 1] < o_.from2) bound = std::pair{n_ + 1, o_.from2};
      if (!bound && pred[n_] > o_.max1) bound = std::pair{n_, o_.max1};
      if (!bound && pred[n_] < o_.min1) bound = std::pair{n_, o_.min1};
      if (bound) {
        // From the predictor moved onto the bound (beyond it the model may refuse the
        // parameters, e.g. R < 0).
        Vector start = pred;
        start[bound->first] = bound->second;
        next = Correct(start, pred, t, bound, &iterations);
      } else {
        next = Correct(pred, pred, t, bound, &iterations);
      }
      if (!next && parameters_refused_ && !bound && t[n_ + 1] != 0) {
        // The corrector stepped out of the model's admissible range (R < 0 next to R = 0):
        // land on the bound of p2 ahead instead, when it is the one in the way.
        bound = std::pair{n_ + 1, t[n_ + 1] < 0 ? o_.from2 : o_.to2};
        next = Correct(u, u, t, bound, &iterations);
        if (!next) bound.reset();
      }
      if (!next) {
        if (InterruptRequested()) continue;  // reported at the top of the loop
        h *= 0.5;
        --k;
        if (h < o_.min_step) {
          if (parameters_refused_) {
            end.termination = CurveTermination::kReachedBounds;
            end.message = "the parameters leave the model's admissible range: " + failure_message_;
          } else if (IsPhysicalFailure(failure_outcome_)) {
            end.termination = CurveTermination::kPhysicalEnd;
            end.outcome = failure_outcome_;
            end.message = fmt::format("the curve ends at {} = {}, {} = {}: {}", o_.parameter,
                                      FormatDouble(u[n_]), o_.parameter2, FormatDouble(u[n_ + 1]),
                                      failure_message_);
          } else {
            end.termination = CurveTermination::kCorrectorFailed;
            end.message =
                fmt::format("the corrector fails beyond {} = {}, {} = {} (step below {}){}",
                            o_.parameter, FormatDouble(u[n_]), o_.parameter2,
                            FormatDouble(u[n_ + 1]), FormatDouble(o_.min_step),
                            failure_message_.empty() ? "" : ": last failure: " + failure_message_);
          }
          return end;
        }
        continue;
      }
      failure_message_.clear();
      failure_outcome_ = StepOutcome::kHeelStrike;
      parameters_refused_ = false;
      CurvePoint p = MakePoint(*next);
      Vector H;
      SectionMatrix DP;
      if (!System(*next, &H, &DP)) {
        end.termination = CurveTermination::kCorrectorFailed;
        end.message = "the map cannot be evaluated again at the last point: " + failure_message_;
        return end;
      }
      Matrix J;
      if (!Jacobian(*next, DP, &J)) {
        end.termination = CurveTermination::kCorrectorFailed;
        end.message = "the system's derivatives cannot be evaluated at the last point";
        return end;
      }
      const Vector tn = Tangent(J, t);
      p.arclength = out->back().arclength + (*next - u).norm();
      p.label = Label(out->back(), p, tangents->back(), tn);
      // A Neimark-Sacker pair that turned real: the curve continues as a neutral saddle
      // curve, which is no bifurcation; it ends at the resonance.
      const bool turned_real = o_.kind == CurveKind::kNeimarkSacker &&
                               IsComplex(out->back().critical) && !IsComplex(p.critical);
      if (turned_real) {
        p.label = p.critical.re > 0 ? "one_one_resonance" : "one_two_resonance";
      }
      out->push_back(std::move(p));
      tangents->push_back(tn);
      if (o_.progress) o_.progress(static_cast<int>(out->size()), (*next)[n_], (*next)[n_ + 1]);
      if (turned_real) {
        end.termination = CurveTermination::kResonance;
        end.message = fmt::format(
            "the pair of multipliers turns real at {} ({} = {}, {} = {}): beyond lies a neutral "
            "saddle curve, not a Neimark-Sacker curve",
            out->back().label, o_.parameter, FormatDouble((*next)[n_]), o_.parameter2,
            FormatDouble((*next)[n_ + 1]));
        return end;
      }
      if (bound) {
        end.termination = CurveTermination::kReachedBounds;
        end.message =
            fmt::format("reached {} = {}", bound->first == n_ + 1 ? o_.parameter2 : o_.parameter,
                        FormatDouble(bound->second));
        return end;
      }
      u = *next;
      t = tn;
      if (iterations <= 3) h = std::min(o_.max_step, 1.5 * h);
    }
    end.termination = CurveTermination::kMaxPoints;
    end.message = fmt::format("took {} points", o_.max_points);
    return end;
  }

  // Moves (z, p1) onto the curve at fixed p2.
  std::optional<Vector> CorrectStart(const CurveStart& s, double p2, std::string* why) {
    Vector u(n_ + 2);
    u.head(n_) = s.z;
    u[n_] = s.p1;
    u[n_ + 1] = p2;
    Vector H;
    SectionMatrix DP;
    if (!System(u, &H, &DP)) {
      *why = "the map cannot be evaluated at the start: " + failure_message_;
      return std::nullopt;
    }
    UpdateBorders(DefiningMatrix(o_.kind, DP));
    int iterations = 0;
    std::optional<Vector> c = Correct(u, u, Vector(), std::pair{n_ + 1, p2}, &iterations);
    if (!c) {
      *why = fmt::format("the start does not converge onto the {} curve at {} = {}{}",
                         ToString(o_.kind), o_.parameter2, FormatDouble(p2),
                         failure_message_.empty() ? "" : ": " + failure_message_);
    }
    return c;
  }

  int n() const { return n_; }

 private:
  std::unique_ptr<ReturnMap> work_;
  const CurveOptions& o_;
  const int n_;
  Vector b_, c_;
  long evaluations_ = 0;
  StepOutcome failure_outcome_ = StepOutcome::kHeelStrike;
  std::string failure_message_;
  bool parameters_refused_ = false;
};

int Severity(CurveTermination t) {
  switch (t) {
    case CurveTermination::kReachedBounds:
      return 0;
    case CurveTermination::kResonance:
      return 1;
    case CurveTermination::kPhysicalEnd:
      return 2;
    case CurveTermination::kMaxPoints:
      return 3;
    case CurveTermination::kCorrectorFailed:
      return 4;
    case CurveTermination::kInterrupted:
      return 5;
    case CurveTermination::kStartFailed:
      return 6;
  }
  return 6;
}

}  // namespace

CurveSummary ContinueBifurcationCurve(const ReturnMap& map, const CurveStart& start,
                                      const CurveOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("curve options: " + why);
  for (const std::string& name : {options.parameter, options.parameter2}) {
    (void)map.GetParameter(name);  // throws std::invalid_argument naming the known ones
  }
  if (start.z.size() != map.dim() || !start.z.allFinite() || !std::isfinite(start.p1)) {
    throw std::invalid_argument(
        fmt::format("curve start: a finite {} and {} finite section coordinates", options.parameter,
                    map.dim()));
  }
  if (options.kind == CurveKind::kNeimarkSacker && map.dim() < 2) {
    throw std::invalid_argument(
        "--from-event ns: a Neimark-Sacker curve needs a section of "
        "at least two dimensions");
  }
  const auto t0 = Clock::now();
  CurveSummary s;
  s.kind = options.kind;
  s.parameter = options.parameter;
  s.parameter2 = options.parameter2;
  Curve curve(map, options);
  const double p2 = map.GetParameter(options.parameter2);
  auto finish = [&] {
    s.map_evaluations = curve.evaluations();
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return std::move(s);
  };
  if (!(p2 >= options.from2 && p2 <= options.to2)) {
    throw std::invalid_argument(
        fmt::format("--from2/--to2: the start's {} = {} lies outside [{}, {}]", options.parameter2,
                    FormatDouble(p2), FormatDouble(options.from2), FormatDouble(options.to2)));
  }
  const std::optional<Eigen::VectorXd> u0 = curve.CorrectStart(start, p2, &why);
  if (!u0) {
    s.termination =
        InterruptRequested() ? CurveTermination::kInterrupted : CurveTermination::kStartFailed;
    s.message = why;
    return finish();
  }
  CurvePoint first = curve.MakePoint(*u0);
  Eigen::VectorXd H;
  SectionMatrix DP;
  Eigen::MatrixXd J;
  if (!curve.System(*u0, &H, &DP) || !curve.Jacobian(*u0, DP, &J)) {
    s.termination = CurveTermination::kStartFailed;
    s.message = "the system's derivatives cannot be evaluated at the start";
    return finish();
  }
  // Forward: the direction in which p2 grows (or p1 when the curve is vertical in p2).
  Eigen::VectorXd like = Eigen::VectorXd::Zero(curve.n() + 2);
  like[curve.n() + 1] = 1.0;
  like[curve.n()] = 1e-6;
  const Eigen::VectorXd t = Curve::Tangent(J, like);

  std::vector<CurvePoint> fwd{first}, bwd{first};
  std::vector<Eigen::VectorXd> tf{t}, tb{-t};
  s.forward = curve.Follow(*u0, t, &fwd, &tf);
  if (s.forward.termination != CurveTermination::kInterrupted) {
    s.backward = curve.Follow(*u0, -t, &bwd, &tb);
  } else {
    s.backward = s.forward;
  }
  // Points in order: the backward leg reversed (its labels belong to the later point of each
  // pair, which in reversed order is the earlier: moved one place on), then the forward leg.
  for (std::size_t i = bwd.size(); i-- > 1;) {
    CurvePoint p = bwd[i];
    p.label = i + 1 < bwd.size() ? bwd[i + 1].label : std::string();
    s.points.push_back(std::move(p));
  }
  {
    CurvePoint p = fwd.front();
    p.label = bwd.size() > 1 ? bwd[1].label : std::string();
    s.points.push_back(std::move(p));
  }
  for (std::size_t i = 1; i < fwd.size(); ++i) s.points.push_back(fwd[i]);
  // Arclength from the first point.
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (i == 0) {
      s.points[i].arclength = 0.0;
      continue;
    }
    Eigen::VectorXd a(curve.n() + 2), b(curve.n() + 2);
    a << s.points[i - 1].z, s.points[i - 1].p1, s.points[i - 1].p2;
    b << s.points[i].z, s.points[i].p1, s.points[i].p2;
    s.points[i].arclength = s.points[i - 1].arclength + (b - a).norm();
  }
  s.termination = Severity(s.forward.termination) >= Severity(s.backward.termination)
                      ? s.forward.termination
                      : s.backward.termination;
  s.message = fmt::format("backward: {}; forward: {}", s.backward.message, s.forward.message);
  return finish();
}

}  // namespace gaitcont
