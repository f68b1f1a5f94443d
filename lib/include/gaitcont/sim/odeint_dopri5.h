// Boost.Odeint's Dormand-Prince 5(4) with dense output, behind the same small stepper API as
// sim/dop853.h, so that the event-locating loop of sim/hybrid_step.h runs on either. This is
// the reference method: the tests check our DOP853 against it.
#pragma once

#include <array>
#include <utility>

#include "gaitcont/internal/eigen.h"  // before odeint: see the warning note there

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace gaitcont::sim {

struct OdeintDopri5Options {
  double rtol = 1e-10;
  double atol = 1e-12;
  double initial_step = 1e-3;
};

template <int N>
class OdeintDopri5 {
 public:
  using State = std::array<double, N>;

  explicit OdeintDopri5(const OdeintDopri5Options& options = {})
      : stepper_(boost::numeric::odeint::make_dense_output(
            options.atol, options.rtol, boost::numeric::odeint::runge_kutta_dopri5<State>())),
        initial_step_(options.initial_step) {}

  template <class F>
  void Initialize(F& f, double t0, const State& x0) {
    (void)f;
    stepper_.initialize(x0, t0, initial_step_);
  }

  // One accepted step; false when odeint gives up on step-size adjustment.
  template <class F>
  bool Step(F& f) {
    Counted<F> counted{&f, &rhs_evaluations_};
    try {
      stepper_.do_step(counted);
    } catch (const boost::numeric::odeint::step_adjustment_error&) {
      return false;
    }
    ++accepted_steps_;
    return true;
  }

  double t() const { return stepper_.current_time(); }
  double t_prev() const { return stepper_.previous_time(); }
  const State& x() const { return stepper_.current_state(); }
  const State& x_prev() const { return stepper_.previous_state(); }
  // f at the start and at the end of the last accepted step, evaluated (odeint keeps its FSAL
  // derivative private): one evaluation each, counted.
  template <class F>
  const State& DxdtPrev(F& f) {
    Counted<F> counted{&f, &rhs_evaluations_};
    counted(x_prev(), dxdt_, t_prev());
    return dxdt_;
  }
  template <class F>
  const State& Dxdt(F& f) {
    Counted<F> counted{&f, &rhs_evaluations_};
    counted(x(), dxdt_, t());
    return dxdt_;
  }

  template <class F>
  void Interpolate(F& f, double t, State& out) {
    (void)f;
    stepper_.calc_state(t, out);
  }

  template <class F>
  void SingleStep(F& f, double t0, const State& x0, double h, State& out) {
    // runge_kutta_dopri5 is FSAL: its do_step without a derivative reuses the derivative
    // of its last output, which is not x0 here; reset() makes it evaluate f(x0) afresh.
    Counted<F> counted{&f, &rhs_evaluations_};
    single_.reset();
    single_.do_step(counted, x0, t0, out, h);
  }

  long rhs_evaluations() const { return rhs_evaluations_; }
  long accepted_steps() const { return accepted_steps_; }
  long rejected_steps() const { return 0; }  // odeint does not report them

 private:
  template <class F>
  struct Counted {
    F* f;
    long* count;
    void operator()(const State& x, State& dxdt, double t) const {
      ++*count;
      (*f)(x, dxdt, t);
    }
  };

  using Dense = boost::numeric::odeint::dense_output_runge_kutta<
      boost::numeric::odeint::controlled_runge_kutta<
          boost::numeric::odeint::runge_kutta_dopri5<State>>>;
  Dense stepper_;
  boost::numeric::odeint::runge_kutta_dopri5<State> single_;
  double initial_step_;
  State dxdt_{};  // the last derivative Dxdt or DxdtPrev evaluated
  long rhs_evaluations_ = 0;
  long accepted_steps_ = 0;
};

}  // namespace gaitcont::sim
