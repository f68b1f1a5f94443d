// Step-size control of an embedded explicit Runge-Kutta pair: the proposal of the next step
// size from the error estimate of the last trial (err, scaled so that err <= 1 accepts).
//
// - Standard: hnew = h * safety / err^expo (Hairer, Norsett, Wanner, Solving ODEs I, Sec. II.4,
//   Eq. 4.13), with Lund's PI stabilisation err_prev^beta when beta != 0 (Hairer's dopcor).
// - Predictive (Gustafsson, "Control-theoretic techniques for stepsize selection in implicit
//   Runge-Kutta methods", ACM TOMS 20, 1994; as the `pred` option of Hairer and Wanner's
//   radau5, Solving ODEs II, Sec. IV.8): after an accepted step it also proposes
//   hnew = h * (h / h_prev) * (err_prev / err)^expo * (1 / err)^expo * safety, which
//   extrapolates the trend of the last two errors, and takes the smaller of the two. Where the
//   step has to shrink steadily (the seed walker's late stance) the standard proposal finds
//   each shrink by a rejected trial; the predictive one anticipates it (docs/performance.md).
#pragma once

#include <algorithm>
#include <cmath>

namespace gaitcont::sim {

class StepSizeControl {
 public:
  // expo: the step-size exponent, 1/(q+1) for a local error O(h^(q+1)), less Lund's term.
  StepSizeControl(double safety, double min_factor, double max_factor, double beta, double expo,
                  bool predictive)
      : safety_(safety),
        facc1_(1.0 / min_factor),
        facc2_(1.0 / max_factor),
        beta_(beta),
        expo_(expo),
        predictive_(predictive),
        eacc_floor_(Pow(1e-2, expo)) {}

  // Forgets the history (a new integration).
  void Reset() {
    facold_ = 1e-4;
    accepted_ = 0;
  }

  // The next trial's size after an accepted trial of size h with error err <= 1.
  double AfterAccept(double h, double err) {
    const double e = Pow(err, expo_);  // err^expo, once: the predictive factor reuses it
    double fac = e;
    if (beta_ != 0.0) fac /= std::pow(facold_, beta_);
    fac = std::clamp(fac / safety_, facc2_, facc1_);  // fac = h / hnew
    if (predictive_) {
      // (err^2 / err_prev)^expo = e^2 / err_prev^expo, with err_prev^expo kept from the last
      // accepted step.
      if (accepted_ > 0) {
        const double gus = (hacc_ / h) * (e * e / eacc_) / safety_;
        fac = std::max(fac, std::clamp(gus, facc2_, facc1_));
      }
      hacc_ = h;
      // radau5's floor on err_prev (1e-2): a tiny error proposes no wild growth.
      eacc_ = std::max(eacc_floor_, e);
    }
    facold_ = std::max(err, 1e-4);
    ++accepted_;
    return h / fac;
  }

  // The next trial's size after a rejected trial of size h with (finite) error err > 1: the
  // standard proposal without Lund's factor, as in dopcor.
  double AfterReject(double h, double err) const {
    return h / std::min(facc1_, Pow(err, expo_) / safety_);
  }

  // exp(expo * log(x)); expo = 1/8 (DOP853 without Lund's factor) by three square roots,
  // exact to rounding and much cheaper than pow.
  static double Pow(double x, double expo) {
    if (expo == 0.125) return std::sqrt(std::sqrt(std::sqrt(x)));
    return std::pow(x, expo);
  }

 private:
  double safety_, facc1_, facc2_, beta_, expo_;
  bool predictive_;
  double facold_ = 1e-4;  // the last accepted error (Lund)
  double eacc_floor_;
  double hacc_ = 0.0, eacc_ = 0.0;  // the last accepted step, its error^expo (Gustafsson)
  long accepted_ = 0;
};

}  // namespace gaitcont::sim
