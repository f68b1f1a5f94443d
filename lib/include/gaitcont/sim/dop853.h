// DOP853: the explicit Runge-Kutta method of order 8 with embedded 5th and
// 3rd order error estimators and a 7th order continuous extension, by
// Dormand & Prince, as implemented in Hairer & Wanner's code `dop853`
// [Hairer, Norsett, Wanner, Solving ODEs I, 2nd ed., Sec. II.5 (the method)
// and Sec. II.6 (dense output); step-size control as in Sec. II.4], and in
// scipy's DOP853.
//
// This is a header-only, allocation-free, fixed-size (N states) port of the
// step-size control of Hairer's `dopcor`, restructured as a stepper: the
// caller drives it one accepted step at a time, and asks for dense output
// only on steps where it needs it (e.g. where an event was bracketed).
//
// Differences from Hairer's driver, by design:
//  * no end point: Step() never shortens a step to hit a target time; land on
//    a time with Interpolate() (dense output) or SingleStep().
//  * no nmax, and the stiffness test is not acted on: StiffnessIndicator() reports
//    Hairer's h |lambda| estimate for a caller to switch methods
//    (sim/stiffness_switching.h); failure is reported when the step size
//    underflows, the state becomes non-finite, or more than
//    kMaxConsecutiveRejections rejections happen in a row.
//  * a trial step that produces a non-finite error estimate (e.g. the RHS
//    returned NaN/Inf at a stage) is rejected and retried with h * min_factor.
//  * rejected_steps() counts every rejection (Hairer does not count the ones
//    before the first accepted step).
//  * a negative Dop853Options::initial_step integrates backwards in time.
//  * Dop853Options::predictive adds Gustafsson's predictive step-size proposal
//    (sim/step_size_control.h); off by default, as in dopcor.
//
// The file is longer than 500 lines: one integrator (the stages written out as in Hairer's
// code, the dense output's coefficients, the initial step), which reads best whole.

#ifndef GAITCONT_SIM_DOP853_H_
#define GAITCONT_SIM_DOP853_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "gaitcont/internal/dop853_tableau.h"
#include "gaitcont/sim/step_size_control.h"

namespace gaitcont::sim {

struct Dop853Options {
  double rtol = 1e-10;        // relative tolerance (per component, Hairer's
                              // sk = atol + rtol*max(|y0|,|y1|))
  double atol = 1e-12;        // absolute tolerance
  double initial_step = 0.0;  // 0: chosen automatically (Hairer's hinit);
                              // its sign sets the direction of integration
  double max_step = 0.0;      // 0: unlimited
  double safety = 0.9;        // Hairer's safe
  double min_factor = 0.333;  // Hairer's fac1: hnew/h >= min_factor
  double max_factor = 6.0;    // Hairer's fac2: hnew/h <= max_factor
  double beta = 0.0;          // Lund stabilization exponent (Hairer's beta)
  // Gustafsson's predictive step-size control too (sim/step_size_control.h); Hairer's
  // dopcor has only the standard one.
  bool predictive = false;
  // Only the first error_components components enter the error norms of the step-size
  // control and of the initial step (0 or more than N: all). The rest ride on their steps:
  // for the variational equations, the sensitivities on the state's (CVODES' errconS off).
  int error_components = 0;
};

template <int N>
class Dop853 {
  static_assert(N > 0, "Dop853 needs at least one state");

 public:
  using State = std::array<double, N>;

  // Step() gives up after this many rejections in a row.
  static constexpr int kMaxConsecutiveRejections = 100;

  // Hairer's expo1 = 1/8 - 0.2*beta: the step-size exponent of an 8th order method, reduced
  // by the Lund (PI) stabilization.
  explicit Dop853(const Dop853Options& options = {})
      : opt_(options),
        control_(opt_.safety, opt_.min_factor, opt_.max_factor, opt_.beta, 0.125 - 0.2 * opt_.beta,
                 opt_.predictive) {
    ne_ = opt_.error_components > 0 && opt_.error_components < N ? opt_.error_components : N;
  }

  // Sets the initial value and evaluates f(t0, x0) (FSAL stage of the first
  // step). Chooses the first step with Hairer's hinit if
  // options.initial_step == 0. Resets the counters.
  template <class F>
  void Initialize(F& f, double t0, const State& x0) {
    Start(f, t0, x0);
    h_ = opt_.initial_step != 0.0 ? opt_.initial_step : InitialStep(f);
  }
  // The same with the first step h0 (e.g. from another stepper that ran before).
  template <class F>
  void Initialize(F& f, double t0, const State& x0, double h0) {
    Start(f, t0, x0);
    h_ = h0;
  }

  // Takes one accepted step (retrying rejected ones internally). Returns
  // false, leaving the object at the last good state, if the step size
  // underflows (|h| < 1e-14*|t| + 1e-300), the state becomes non-finite, or
  // more than kMaxConsecutiveRejections rejections happen in a row.
  template <class F>
  bool Step(F& f) {
    using T = dop853_detail::Tableau;
    if (!initialized_) return false;
    double h = h_;
    bool reject = false;  // was the previous trial of this step rejected?
    int consecutive_rejections = 0;
    // Trial stages overwrite those of the last accepted step; if we fail
    // before its dense output was built, Interpolate() has to redo the step.
    stages_valid_ = dense_ready_;

    while (true) {
      if (opt_.max_step > 0.0 && std::abs(h) > opt_.max_step) {
        h = direction_ * opt_.max_step;
      }
      // Negated comparison so that a NaN step size fails too.
      if (!(std::abs(h) >= 1e-14 * std::abs(t_) + 1e-300)) {
        h_ = h;
        return false;
      }

      RkStages(f, t_, x_, f_, h, k_, y1_, &y12_);
      rhs_evaluations_ += 11;

      // Error estimate, as in Hairer's dop853: err5 and err3 are the
      // scaled RMS norms of the 5th and 3rd order embedded differences,
      // combined as err = |h| * err5^2 / sqrt(err5^2 + 0.01 * err3^2), which
      // behaves like an 8th order error for small h (hence expo1 = 1/8).
      double err5 = 0.0;
      double err3 = 0.0;
      for (int i = 0; i < ne_; ++i) {
        const double sk = opt_.atol + opt_.rtol * std::max(std::abs(x_[i]), std::abs(y1_[i]));
        // k_[3] holds the increment sum_j b_j k_j (Hairer's k4).
        const double e3 = k_[3][i] - T::kBhh1 * f_[i] - T::kBhh2 * k_[8][i] - T::kBhh3 * k_[11][i];
        const double e5 = T::kEr1 * f_[i] + T::kEr6 * k_[5][i] + T::kEr7 * k_[6][i] +
                          T::kEr8 * k_[7][i] + T::kEr9 * k_[8][i] + T::kEr10 * k_[9][i] +
                          T::kEr11 * k_[10][i] + T::kEr12 * k_[11][i];
        err3 += (e3 / sk) * (e3 / sk);
        err5 += (e5 / sk) * (e5 / sk);
      }
      double deno = err5 + 0.01 * err3;
      if (deno <= 0.0) deno = 1.0;
      const double err = std::abs(h) * err5 * std::sqrt(1.0 / (deno * ne_));

      if (!std::isfinite(err)) {
        // NaN/Inf somewhere in the trial: shrink as much as allowed, retry.
        ++rejected_steps_;
        if (++consecutive_rejections > kMaxConsecutiveRejections) {
          h_ = h;
          return false;
        }
        reject = true;
        h *= opt_.min_factor;
        continue;
      }

      if (err <= 1.0) {
        // Accepted: evaluate the FSAL stage k13 = f(t+h, y1) for next step.
        State f_new;
        f(y1_, f_new, t_ + h);
        ++rhs_evaluations_;
        if (!AllFinite(y1_) || !AllFinite(f_new)) {
          h_ = h;
          return false;
        }
        // The next step's size (clamped so that min_factor <= hnew/h <= max_factor).
        double hnew = control_.AfterAccept(h, err);
        k1_ = f_;
        f_ = f_new;
        x_prev_ = x_;
        x_ = y1_;
        t_prev_ = t_;
        t_ += h;
        h_last_ = h;
        ++accepted_steps_;
        dense_ready_ = false;
        stages_valid_ = true;

        if (opt_.max_step > 0.0 && std::abs(hnew) > opt_.max_step) {
          hnew = direction_ * opt_.max_step;
        }
        // After a rejection, do not let the step grow again right away.
        if (reject) hnew = direction_ * std::min(std::abs(hnew), std::abs(h));
        h_ = hnew;
        return true;
      }

      // Rejected: shrink.
      ++rejected_steps_;
      if (++consecutive_rejections > kMaxConsecutiveRejections) {
        h_ = h;
        return false;
      }
      reject = true;
      h = control_.AfterReject(h, err);
    }
  }

  double t() const { return t_; }
  double t_prev() const { return t_prev_; }
  double step_size() const { return h_; }  // next proposed h
  const State& x() const { return x_; }
  const State& x_prev() const { return x_prev_; }
  // f at the start and at the end of the last accepted step (its FSAL stages: no evaluation).
  template <class F>
  const State& DxdtPrev(F& f) {
    (void)f;
    return k1_;
  }
  template <class F>
  const State& Dxdt(F& f) {
    (void)f;
    return f_;
  }

  // Dense output on [t_prev(), t()] with Hairer's 7th order continuous
  // extension [Hairer, Sec. II.6]. The first call after a step computes the
  // three extra stages k14..k16 (3 RHS evaluations); later calls on the same
  // step cost a few flops per component. Outside [t_prev(), t()] this
  // extrapolates (inaccurately).
  template <class F>
  void Interpolate(F& f, double t, State& out) {
    if (accepted_steps_ == 0) {
      out = x_;
      return;
    }
    if (!dense_ready_) PrepareDenseOutput(f);
    // Hairer's contd8: a Hermite-like nested form in s and s1 = 1 - s.
    const double s = (t - t_prev_) / h_last_;
    const double s1 = 1.0 - s;
    for (int i = 0; i < N; ++i) {
      out[i] = r_[0][i] +
               s * (r_[1][i] +
                    s1 * (r_[2][i] +
                          s * (r_[3][i] +
                               s1 * (r_[4][i] + s * (r_[5][i] + s1 * (r_[6][i] + s * r_[7][i]))))));
    }
  }

  // One explicit DOP853 step of exactly size h from (t0, x0), without error
  // control (12 RHS evaluations). Does not change the integrator's state
  // other than rhs_evaluations().
  template <class F>
  void SingleStep(F& f, double t0, const State& x0, double h, State& out) {
    State k1;
    f(x0, k1, t0);
    Stages k;
    State y1;  // not `out` directly: out may alias x0
    RkStages(f, t0, x0, k1, h, k, y1);
    out = y1;
    rhs_evaluations_ += 12;
  }

  // Hairer's stiffness indicator of the last accepted step, h |lambda| estimated from the two
  // stages at t + h: h ||f(y1) - f(y12)|| / ||y1 - y12|| over the error components. It stays
  // near the stability bound of the method's real interval (about 6) while the step is held
  // there by a stiff decay, and far below it where accuracy sets the step. Valid right after
  // a Step() that returned true (a later redo of the stages for the dense output keeps it).
  double StiffnessIndicator() const {
    double num = 0.0, den = 0.0;
    for (int i = 0; i < ne_; ++i) {
      num += (f_[i] - k_[11][i]) * (f_[i] - k_[11][i]);
      den += (x_[i] - y12_[i]) * (x_[i] - y12_[i]);
    }
    return den > 0.0 ? std::abs(h_last_) * std::sqrt(num / den) : 0.0;
  }
  double last_step() const { return h_last_; }

  long rhs_evaluations() const { return rhs_evaluations_; }
  long accepted_steps() const { return accepted_steps_; }
  long rejected_steps() const { return rejected_steps_; }

 private:
  // k[j] holds stage j+1 (0-based storage of Hairer's k1..k12). k[0] is not
  // used by RkStages (k1 is passed separately, FSAL) and k[3] is reused for
  // the weighted increment sum_j b_j k_j once stage 4 is no longer needed.
  using Stages = std::array<State, 12>;

  template <class F>
  void Start(F& f, double t0, const State& x0) {
    t_ = t_prev_ = t0;
    x_ = x_prev_ = x0;
    h_last_ = 0.0;
    rhs_evaluations_ = accepted_steps_ = rejected_steps_ = 0;
    dense_ready_ = false;
    stages_valid_ = true;
    control_.Reset();
    f(x_, f_, t_);
    ++rhs_evaluations_;
    direction_ = opt_.initial_step < 0.0 ? -1.0 : 1.0;
    initialized_ = true;
  }

  static bool AllFinite(const State& v) {
    for (double vi : v) {
      if (!std::isfinite(vi)) return false;
    }
    return true;
  }

  // The 12 stages of the method from (t0, x0) with k1 = f(t0, x0) and step
  // h. Writes the stages k2..k12 into k, the increment sum_j b_j k_j into
  // k[3], and the 8th order solution into y1. 11 RHS evaluations.
  template <class F>
  static void RkStages(F& f, double t0, const State& x0, const State& k1, double h, Stages& k,
                       State& y1, State* y12 = nullptr) {
    using T = dop853_detail::Tableau;
    State& k2 = k[1];
    State& k3 = k[2];
    State& k4 = k[3];
    State& k5 = k[4];
    State& k6 = k[5];
    State& k7 = k[6];
    State& k8 = k[7];
    State& k9 = k[8];
    State& k10 = k[9];
    State& k11 = k[10];
    State& k12 = k[11];
    State& y = y1;  // stage argument; y1 is overwritten at the end
    for (int i = 0; i < N; ++i) y[i] = x0[i] + h * T::kA21 * k1[i];
    f(y, k2, t0 + T::kC2 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] + h * (T::kA31 * k1[i] + T::kA32 * k2[i]);
    }
    f(y, k3, t0 + T::kC3 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] + h * (T::kA41 * k1[i] + T::kA43 * k3[i]);
    }
    f(y, k4, t0 + T::kC4 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] + h * (T::kA51 * k1[i] + T::kA53 * k3[i] + T::kA54 * k4[i]);
    }
    f(y, k5, t0 + T::kC5 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] + h * (T::kA61 * k1[i] + T::kA64 * k4[i] + T::kA65 * k5[i]);
    }
    f(y, k6, t0 + T::kC6 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] + h * (T::kA71 * k1[i] + T::kA74 * k4[i] + T::kA75 * k5[i] + T::kA76 * k6[i]);
    }
    f(y, k7, t0 + T::kC7 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] + h * (T::kA81 * k1[i] + T::kA84 * k4[i] + T::kA85 * k5[i] + T::kA86 * k6[i] +
                          T::kA87 * k7[i]);
    }
    f(y, k8, t0 + T::kC8 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] + h * (T::kA91 * k1[i] + T::kA94 * k4[i] + T::kA95 * k5[i] + T::kA96 * k6[i] +
                          T::kA97 * k7[i] + T::kA98 * k8[i]);
    }
    f(y, k9, t0 + T::kC9 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] +
             h * (T::kA10_1 * k1[i] + T::kA10_4 * k4[i] + T::kA10_5 * k5[i] + T::kA10_6 * k6[i] +
                  T::kA10_7 * k7[i] + T::kA10_8 * k8[i] + T::kA10_9 * k9[i]);
    }
    f(y, k10, t0 + T::kC10 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] +
             h * (T::kA11_1 * k1[i] + T::kA11_4 * k4[i] + T::kA11_5 * k5[i] + T::kA11_6 * k6[i] +
                  T::kA11_7 * k7[i] + T::kA11_8 * k8[i] + T::kA11_9 * k9[i] + T::kA11_10 * k10[i]);
    }
    f(y, k11, t0 + T::kC11 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x0[i] + h * (T::kA12_1 * k1[i] + T::kA12_4 * k4[i] + T::kA12_5 * k5[i] +
                          T::kA12_6 * k6[i] + T::kA12_7 * k7[i] + T::kA12_8 * k8[i] +
                          T::kA12_9 * k9[i] + T::kA12_10 * k10[i] + T::kA12_11 * k11[i]);
    }
    if (y12 != nullptr) *y12 = y;
    f(y, k12, t0 + h);
    for (int i = 0; i < N; ++i) {
      k4[i] = T::kB1 * k1[i] + T::kB6 * k6[i] + T::kB7 * k7[i] + T::kB8 * k8[i] + T::kB9 * k9[i] +
              T::kB10 * k10[i] + T::kB11 * k11[i] + T::kB12 * k12[i];
      y1[i] = x0[i] + h * k4[i];
    }
  }

  // Builds Hairer's rcont1..rcont8 for the last accepted step, computing the
  // extra stages k14..k16 (k13 = f(t, x) is the FSAL stage).
  template <class F>
  void PrepareDenseOutput(F& f) {
    using T = dop853_detail::Tableau;
    const double h = h_last_;
    if (!stages_valid_) {
      // A failed Step() overwrote the stages: redo the last step (the same
      // arithmetic, hence the same stages and x()).
      State y1;
      RkStages(f, t_prev_, x_prev_, k1_, h, k_, y1);
      rhs_evaluations_ += 11;
      stages_valid_ = true;
    }
    const State& k1 = k1_;
    const State& k6 = k_[5];
    const State& k7 = k_[6];
    const State& k8 = k_[7];
    const State& k9 = k_[8];
    const State& k10 = k_[9];
    const State& k11 = k_[10];
    const State& k12 = k_[11];
    const State& k13 = f_;
    State y;
    State k14;
    State k15;
    State k16;
    for (int i = 0; i < N; ++i) {
      y[i] = x_prev_[i] + h * (T::kA14_1 * k1[i] + T::kA14_7 * k7[i] + T::kA14_8 * k8[i] +
                               T::kA14_9 * k9[i] + T::kA14_10 * k10[i] + T::kA14_11 * k11[i] +
                               T::kA14_12 * k12[i] + T::kA14_13 * k13[i]);
    }
    f(y, k14, t_prev_ + T::kC14 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x_prev_[i] + h * (T::kA15_1 * k1[i] + T::kA15_6 * k6[i] + T::kA15_7 * k7[i] +
                               T::kA15_8 * k8[i] + T::kA15_11 * k11[i] + T::kA15_12 * k12[i] +
                               T::kA15_13 * k13[i] + T::kA15_14 * k14[i]);
    }
    f(y, k15, t_prev_ + T::kC15 * h);
    for (int i = 0; i < N; ++i) {
      y[i] = x_prev_[i] + h * (T::kA16_1 * k1[i] + T::kA16_6 * k6[i] + T::kA16_7 * k7[i] +
                               T::kA16_8 * k8[i] + T::kA16_9 * k9[i] + T::kA16_13 * k13[i] +
                               T::kA16_14 * k14[i] + T::kA16_15 * k15[i]);
    }
    f(y, k16, t_prev_ + T::kC16 * h);
    rhs_evaluations_ += 3;

    for (int i = 0; i < N; ++i) {
      const double ydiff = x_[i] - x_prev_[i];
      const double bspl = h * k1[i] - ydiff;
      r_[0][i] = x_prev_[i];
      r_[1][i] = ydiff;
      r_[2][i] = bspl;
      r_[3][i] = ydiff - h * k13[i] - bspl;
      r_[4][i] =
          h * (T::kD41 * k1[i] + T::kD46 * k6[i] + T::kD47 * k7[i] + T::kD48 * k8[i] +
               T::kD49 * k9[i] + T::kD4_10 * k10[i] + T::kD4_11 * k11[i] + T::kD4_12 * k12[i] +
               T::kD4_13 * k13[i] + T::kD4_14 * k14[i] + T::kD4_15 * k15[i] + T::kD4_16 * k16[i]);
      r_[5][i] =
          h * (T::kD51 * k1[i] + T::kD56 * k6[i] + T::kD57 * k7[i] + T::kD58 * k8[i] +
               T::kD59 * k9[i] + T::kD5_10 * k10[i] + T::kD5_11 * k11[i] + T::kD5_12 * k12[i] +
               T::kD5_13 * k13[i] + T::kD5_14 * k14[i] + T::kD5_15 * k15[i] + T::kD5_16 * k16[i]);
      r_[6][i] =
          h * (T::kD61 * k1[i] + T::kD66 * k6[i] + T::kD67 * k7[i] + T::kD68 * k8[i] +
               T::kD69 * k9[i] + T::kD6_10 * k10[i] + T::kD6_11 * k11[i] + T::kD6_12 * k12[i] +
               T::kD6_13 * k13[i] + T::kD6_14 * k14[i] + T::kD6_15 * k15[i] + T::kD6_16 * k16[i]);
      r_[7][i] =
          h * (T::kD71 * k1[i] + T::kD76 * k6[i] + T::kD77 * k7[i] + T::kD78 * k8[i] +
               T::kD79 * k9[i] + T::kD7_10 * k10[i] + T::kD7_11 * k11[i] + T::kD7_12 * k12[i] +
               T::kD7_13 * k13[i] + T::kD7_14 * k14[i] + T::kD7_15 * k15[i] + T::kD7_16 * k16[i]);
    }
    dense_ready_ = true;
  }

  // InitialStep is Hairer's hinit for a method of order iord = 8: an Euler
  // step of size h0 = 0.01*||y||/||f|| estimates ||y''||; then h is chosen so
  // that h^8 * max(||f||, ||y''||) = 0.01, and h <= min(100*h0, max_step).
  // (Hairer's norms here are root-sum-of-squares, not RMS.)
  template <class F>
  double InitialStep(F& f) {
    const double hmax =
        opt_.max_step > 0.0 ? opt_.max_step : std::numeric_limits<double>::infinity();
    double dnf = 0.0;
    double dny = 0.0;
    for (int i = 0; i < ne_; ++i) {
      const double sk = opt_.atol + opt_.rtol * std::abs(x_[i]);
      dnf += (f_[i] / sk) * (f_[i] / sk);
      dny += (x_[i] / sk) * (x_[i] / sk);
    }
    double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : std::sqrt(dny / dnf) * 0.01;
    h = direction_ * std::min(h, hmax);

    State y;
    State f1;
    for (int i = 0; i < N; ++i) y[i] = x_[i] + h * f_[i];
    f(y, f1, t_ + h);
    ++rhs_evaluations_;

    double der2 = 0.0;
    for (int i = 0; i < ne_; ++i) {
      const double sk = opt_.atol + opt_.rtol * std::abs(x_[i]);
      der2 += ((f1[i] - f_[i]) / sk) * ((f1[i] - f_[i]) / sk);
    }
    der2 = std::sqrt(der2) / std::abs(h);

    const double der12 = std::max(der2, std::sqrt(dnf));
    const double h1 =
        der12 <= 1e-15 ? std::max(1e-6, std::abs(h) * 1e-3) : std::pow(0.01 / der12, 1.0 / 8.0);
    return direction_ * std::min(100.0 * std::abs(h), std::min(h1, hmax));
  }

  Dop853Options opt_;
  double direction_ = 1.0;  // +1 forward, -1 backward in time
  double t_ = 0.0;
  double t_prev_ = 0.0;
  double h_ = 0.0;       // next proposed step
  double h_last_ = 0.0;  // size of the last accepted step
  StepSizeControl control_;
  int ne_ = N;  // components in the error norms (Dop853Options::error_components)
  State x_{};
  State x_prev_{};
  State f_{};   // f(t, x): FSAL stage k13 of the last step, k1 of the next
  State k1_{};  // f(t_prev, x_prev): k1 of the last accepted step
  State y1_{};
  State y12_{};  // the state of stage 12 (at t + h) of the last trial, for StiffnessIndicator
  Stages k_{};
  std::array<State, 8> r_{};  // Hairer's rcont1..rcont8
  long rhs_evaluations_ = 0;
  long accepted_steps_ = 0;
  long rejected_steps_ = 0;
  bool initialized_ = false;
  bool dense_ready_ = false;  // r_ holds the dense output of the last step
  bool stages_valid_ = true;  // k_ holds the stages of the last step
};

}  // namespace gaitcont::sim

#endif  // GAITCONT_SIM_DOP853_H_
