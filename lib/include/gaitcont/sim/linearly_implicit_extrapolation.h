// A stepper for stiff stances: the linearly implicit Euler method extrapolated in the step
// number [Deuflhard 1985; Hairer and Wanner, Solving ODEs II, Sec. IV.9 (SEULEX)].
//
// One step of size h from (t0, x0) runs the linearly implicit Euler method
//   (I - hs A) (z_{i+1} - z_i) = hs f(z_i),   hs = h / n,
// for n = 1, ..., K substeps (the harmonic sequence) and extrapolates the K end values to
// h -> 0 (Aitken-Neville on an error expansion in powers of hs): the result is of order K,
// and the difference to the tableau's last-but-one entry estimates the error. A is the
// state's Jacobian at x0 (`F::StateJacobian`). The linearly implicit Euler method has an
// error expansion in h for any matrix A (it is a W-method), so the order holds whatever A
// is; A near the Jacobian makes the step stable for stiff decays of any rate. The state s
// is laid out in blocks of N: the first `Blocks` blocks are solved with the same A (the state,
// and for the variational equations each column of Phi, whose own Jacobian is A), the rest
// (quadratures) explicitly.
//
// Next to the UVPDW singularity a stance follows the control law's slow manifold, where the
// Jacobian has an eigenvalue of about -2250 s^-1 beside the walker's own +-2.25 s^-1: DOP853's
// step is held at its stability bound (1-4 ms), this method's at what the slow motion needs
// (20-70 ms), docs/performance.md.
//
// The state inside a step is an exact step from the step's start (Interpolate): events are
// located on it as on DOP853's dense output, at the cost of a step per evaluation.
#ifndef GAITCONT_SIM_LINEARLY_IMPLICIT_EXTRAPOLATION_H_
#define GAITCONT_SIM_LINEARLY_IMPLICIT_EXTRAPOLATION_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/LU>

namespace gaitcont::sim {

struct ExtrapolationOptions {
  double rtol = 1e-10;
  double atol = 1e-12;
  int error_components = 0;  // components in the error norm (0: all)
  double safety = 0.9;       // of the step-size proposal
  double min_factor = 0.2;   // bounds of h_new / h
  double max_factor = 4.0;
};

// Sensitivities: blocks 1 .. Blocks-1 are the columns of Phi with Phi' = J(x) Phi (the
// variational equations). The matrix of the substeps is then the whole system's Jacobian,
// block lower triangular: J on the diagonal, (dJ/dx . dx) Phi0 below it. Leaving the coupling
// out keeps the order but not the accuracy of Phi next to the UVPDW singularity, where dJ/dx
// grows as 1/thetadot_H^3 (the scan's multipliers moved by 8e-9 without it).
template <int Dim, int N, int Blocks, bool Sensitivities = false>
class LinearlyImplicitExtrapolation {
  static_assert(N > 0 && Blocks >= 1 && Blocks * N <= Dim, "blocks must fit in the state");
  static_assert(!Sensitivities || Blocks == N + 1, "sensitivities are the N columns of Phi");

 public:
  using State = std::array<double, Dim>;
  using Mat = Eigen::Matrix<double, N, N>;
  // Columns of the extrapolation tableau: the order of the method. At rtol 1e-10 order 8 took
  // 4625 evaluations over a stiff stance, order 6 8040, order 10 4212; at order 10 the
  // tableau's round-off changed 34 cells of the 61 x 51 scan (docs/performance.md).
  static constexpr int kOrder = 8;
  static constexpr int kMaxConsecutiveRejections = 100;

  explicit LinearlyImplicitExtrapolation(const ExtrapolationOptions& options = {}) : opt_(options) {
    ne_ = opt_.error_components > 0 && opt_.error_components < Dim ? opt_.error_components : Dim;
  }

  // Sets the initial value, evaluates f there and proposes h0 as the first step.
  template <class F>
  void Initialize(F& f, double t0, const State& x0, double h0) {
    t_ = t_prev_ = t0;
    x_ = x_prev_ = x0;
    f(x_, f_, t_);
    f_prev_ = f_;
    rhs_evaluations_ = 1;
    jacobian_evaluations_ = accepted_steps_ = rejected_steps_ = 0;
    h_ = h0;
    h_last_ = 0.0;
    jacobian_valid_ = false;
    J_ = J_prev_ = Linearization{};
  }

  // One accepted step (rejected trials retried inside). false, at the last good state, when
  // the step size underflows or too many trials in a row fail.
  template <class F>
  bool Step(F& f) {
    if (!jacobian_valid_) {
      Linearize(f, x_, &J_);
      jacobian_valid_ = true;
    }
    double h = h_;
    bool reject = false;
    int consecutive_rejections = 0;
    for (;;) {
      if (!(std::abs(h) >= 1e-14 * std::abs(t_) + 1e-300)) {
        h_ = h;
        return false;
      }
      State y;
      const double err = Extrapolate(f, t_, x_, f_, J_, h, &y);
      if (err <= 1.0) {
        State f_new;
        f(y, f_new, t_ + h);
        ++rhs_evaluations_;
        if (!AllFinite(f_new)) {
          h_ = h;
          return false;
        }
        x_prev_ = x_;
        f_prev_ = f_;
        J_prev_ = J_;
        x_ = y;
        f_ = f_new;
        t_prev_ = t_;
        t_ += h;
        h_last_ = h;
        ++accepted_steps_;
        jacobian_valid_ = false;
        double factor = Factor(err);
        if (reject) factor = std::min(factor, 1.0);
        h_ = h * factor;
        return true;
      }
      ++rejected_steps_;
      if (++consecutive_rejections > kMaxConsecutiveRejections) {
        h_ = h;
        return false;
      }
      reject = true;
      h *= std::isfinite(err) ? std::min(1.0, Factor(err)) : opt_.min_factor;
    }
  }

  double t() const { return t_; }
  double t_prev() const { return t_prev_; }
  double step_size() const { return h_; }  // next proposed h
  double last_step() const { return h_last_; }
  const State& x() const { return x_; }
  const State& x_prev() const { return x_prev_; }
  // The state Jacobian at the start of the last accepted step.
  const Mat& last_jacobian() const { return J_prev_.J; }
  template <class F>
  const State& Dxdt(F&) {
    return f_;
  }
  template <class F>
  const State& DxdtPrev(F&) {
    return f_prev_;
  }

  // The state at t in the last step, by an exact step from its start (no interpolant: a
  // cubic one was 1e-9 off in thetadot_H inside the stiff gait's steps, against DOP853's
  // 1e-13): 28 evaluations, reusing the step's f and Jacobian.
  template <class F>
  void Interpolate(F& f, double t, State& out) {
    if (accepted_steps_ == 0) {
      out = x_;
      return;
    }
    SingleStep(f, t_prev_, x_prev_, t - t_prev_, out);
  }

  // One step of exactly size h from (t0, x0) without error control. From the last step's
  // start it reuses that step's f and Jacobian.
  template <class F>
  void SingleStep(F& f, double t0, const State& x0, double h, State& out) {
    State y;
    if (accepted_steps_ > 0 && t0 == t_prev_ && x0 == x_prev_) {
      Extrapolate(f, t0, x0, f_prev_, J_prev_, h, &y);
    } else {
      State f0;
      f(x0, f0, t0);
      ++rhs_evaluations_;
      Linearization L;
      Linearize(f, x0, &L);
      Extrapolate(f, t0, x0, f0, L, h, &y);
    }
    out = y;
  }

  long rhs_evaluations() const { return rhs_evaluations_; }
  long jacobian_evaluations() const { return jacobian_evaluations_; }
  long accepted_steps() const { return accepted_steps_; }
  long rejected_steps() const { return rejected_steps_; }

 private:
  static bool AllFinite(const State& v) {
    for (double vi : v) {
      if (!std::isfinite(vi)) return false;
    }
    return true;
  }

  // The state's Jacobian J at s and, with sensitivities, its derivatives dJ/dx_j (forward
  // differences of J: the substeps' matrix need not be exact, the order holds for any).
  struct Linearization {
    Mat J = Mat::Zero();
    std::array<Mat, Sensitivities ? N : 0> dJ{};
  };
  template <class F>
  void Linearize(F& f, const State& s, Linearization* L) {
    f.StateJacobian(s, &L->J);
    ++jacobian_evaluations_;
    if constexpr (Sensitivities) {
      for (int j = 0; j < N; ++j) {
        State sp = s;
        const double eps = 1.5e-8 * std::max(1.0, std::abs(s[j]));
        sp[j] += eps;
        Mat Jp;
        f.StateJacobian(sp, &Jp);
        L->dJ[j] = (Jp - L->J) / (sp[j] - s[j]);
      }
      jacobian_evaluations_ += N;
    }
  }

  double Factor(double err) const {
    const double f = err > 0.0 ? opt_.safety * std::pow(1.0 / err, 1.0 / kOrder) : opt_.max_factor;
    return std::clamp(f, opt_.min_factor, opt_.max_factor);
  }

  // The extrapolated step: *y the order-K value; returns the scaled RMS norm of its
  // difference to the order-(K-1) value (infinity where a value is not finite).
  template <class F>
  double Extrapolate(F& f, double t0, const State& x0, const State& f0, const Linearization& L,
                     double h, State* y) {
    using Block = Eigen::Matrix<double, N, 1>;
    std::array<std::array<State, kOrder>, 2> rows;  // the tableau's last two rows
    for (int j = 0; j < kOrder; ++j) {
      const int n = j + 1;
      const double hs = h / n;
      // (I - hs J)^-1 once per substep size (a 4 x 4 inverse by cofactors is cheaper than an LU
      // solve per block), applied to all implicit blocks at once.
      const Mat W = (Mat::Identity() - hs * L.J).inverse();
      // The substeps accumulate the increment d = z - x0, and the tableau extrapolates it: its
      // weights (for K = 8 their magnitudes sum to about 3400) then amplify round-off relative
      // to the step's change, not to the state (which left a floor of ~1e-12 |x|).
      State d{}, z = x0, fz = f0;
      for (int i = 0; i < n; ++i) {
        if (i > 0) {
          for (int c = 0; c < Dim; ++c) z[c] = x0[c] + d[c];
          f(z, fz, t0 + i * hs);
          ++rhs_evaluations_;
        }
        if constexpr (Sensitivities) {
          // x first, then Phi's columns with the coupling (dJ/dx . dx) Phi0 on the right.
          const Block dx = W * (hs * Eigen::Map<const Block>(fz.data()));
          Mat D = Mat::Zero();
          for (int k = 0; k < N; ++k) D += dx[k] * L.dJ[k];
          const Eigen::Map<const Mat> Phi0(x0.data() + N);
          Eigen::Map<Block>(d.data()) += dx;
          Eigen::Map<Mat>(d.data() + N) +=
              W * (hs * (Eigen::Map<const Mat>(fz.data() + N) + D * Phi0));
        } else {
          Eigen::Map<Eigen::Matrix<double, N, Blocks>>(d.data()) +=
              W * (hs * Eigen::Map<const Eigen::Matrix<double, N, Blocks>>(fz.data()));
        }
        for (int c = Blocks * N; c < Dim; ++c) d[c] += hs * fz[c];
      }
      std::array<State, kOrder>& row = rows[j % 2];
      const std::array<State, kOrder>& above = rows[(j + 1) % 2];
      row[0] = d;
      for (int l = 1; l <= j; ++l) {
        // T_{j,l} = T_{j,l-1} + (T_{j,l-1} - T_{j-1,l-1}) / (n_j / n_{j-l} - 1)
        const double r = 1.0 / (static_cast<double>(n) / (n - l) - 1.0);
        for (int c = 0; c < Dim; ++c)
          row[l][c] = row[l - 1][c] + (row[l - 1][c] - above[l - 1][c]) * r;
      }
    }
    const std::array<State, kOrder>& last = rows[(kOrder - 1) % 2];
    for (int c = 0; c < Dim; ++c) (*y)[c] = x0[c] + last[kOrder - 1][c];
    double sum = 0.0;
    for (int c = 0; c < ne_; ++c) {
      const double sc = opt_.atol + opt_.rtol * std::max(std::abs(x0[c]), std::abs((*y)[c]));
      const double e = (last[kOrder - 1][c] - last[kOrder - 2][c]) / sc;
      sum += e * e;
    }
    const double err = std::sqrt(sum / ne_);
    return std::isfinite(err) && AllFinite(*y) ? err : std::numeric_limits<double>::infinity();
  }

  ExtrapolationOptions opt_;
  int ne_ = Dim;
  double t_ = 0.0, t_prev_ = 0.0, h_ = 0.0, h_last_ = 0.0;
  State x_{}, x_prev_{}, f_{}, f_prev_{};
  Linearization J_, J_prev_;
  bool jacobian_valid_ = false;
  long rhs_evaluations_ = 0, jacobian_evaluations_ = 0, accepted_steps_ = 0, rejected_steps_ = 0;
};

}  // namespace gaitcont::sim

#endif  // GAITCONT_SIM_LINEARLY_IMPLICIT_EXTRAPOLATION_H_
