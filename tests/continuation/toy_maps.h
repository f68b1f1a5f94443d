// Small return maps with known bifurcations, written for the continuation tests: a ReturnMap
// whose P(z; p, c) and DP are closed forms, with an optional failure region.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont::testing {

// Two parameters: `p` (continued) and `c` (a family parameter), both unbounded unless given.
struct ToyParams {
  double p = 0.0;
  double c = 0.0;
};

class ToyMap final : public ReturnMap {
 public:
  using Map = std::function<SectionVector(const SectionVector& z, const ToyParams& q)>;
  using Jacobian = std::function<SectionMatrix(const SectionVector& z, const ToyParams& q)>;
  // Returns kHeelStrike where the map may be evaluated, a failure outcome elsewhere.
  using Viability = std::function<StepOutcome(const SectionVector& z, const ToyParams& q)>;

  ToyMap(int dim, Map map, Jacobian jacobian, ToyParams params, Viability viability = {},
         double p_lower = -std::numeric_limits<double>::infinity(),
         double p_upper = std::numeric_limits<double>::infinity())
      : dim_(dim),
        map_(std::move(map)),
        jacobian_(std::move(jacobian)),
        viability_(std::move(viability)),
        params_(params),
        p_lower_(p_lower),
        p_upper_(p_upper) {}

  std::string_view model_name() const override { return "toy"; }
  int dim() const override { return dim_; }
  int state_dim() const override { return dim_; }
  std::vector<std::string> section_names() const override {
    std::vector<std::string> names;
    for (int i = 0; i < dim_; ++i) {
      std::string name = "z";  // (not "z" + ...: a false -Wrestrict in g++ 12)
      name += std::to_string(i);
      names.push_back(name);
    }
    return names;
  }
  std::string section_description() const override { return "toy section"; }

  StepRecord Evaluate(const SectionVector& z, const StepExtras& = {}) const override {
    StepRecord r;
    r.z_start = z;
    if (viability_) r.outcome = viability_(z, params_);
    if (!r.ok()) {
      r.message = "outside the toy map's viable region";
      r.integration_steps = failure_steps_;
      r.duration = failure_time_;
      return r;
    }
    r.z_next = map_(z, params_);
    r.duration = 1.0;
    if (strike_rate_) r.strike_rate = strike_rate_(z, params_);
    r.figures.step_length = 1.0 + z[0];  // speed = 1 + z0, period 1
    r.input_work = 0.5;
    r.min_monitor = 1.0;  // a forward rate well away from 0: never a standstill
    return r;
  }
  StepRecord EvaluateWithJacobian(const SectionVector& z, SectionMatrix* DP) const override {
    StepRecord r = Evaluate(z);
    if (r.ok()) *DP = jacobian_(z, params_);
    return r;
  }
  StepRecord SampleStep(const StateVector&, double, double, double,
                        const TrajectorySink&) const override {
    return {};
  }
  StateVector Embed(const SectionVector& z) const override { return z; }
  SectionVector Project(const StateVector& x) const override { return x; }
  double ProgressCoordinate(const StateVector&) const override { return 0.0; }
  SectionVector DefaultStart() const override { return SectionVector::Zero(dim_); }
  std::vector<std::string> trajectory_columns() const override { return {}; }

  std::vector<ParameterInfo> parameter_info() const override {
    ParameterInfo p{"p", "-", "continued parameter", 0.0, p_lower_, p_upper_, true, true, false};
    ParameterInfo c{"c", "-", "family parameter", 0.0};
    return {p, c};
  }
  std::vector<ChoiceInfo> choice_info() const override { return {}; }
  double GetParameter(std::string_view name) const override {
    if (name == "p") return params_.p;
    if (name == "c") return params_.c;
    throw std::invalid_argument("unknown toy parameter " + std::string(name));
  }
  void SetParameter(std::string_view name, double value) override {
    ToyParams q = params_;
    if (name == "p") {
      if (!(value >= p_lower_ && value <= p_upper_)) {
        throw std::invalid_argument("p is out of range");
      }
      q.p = value;
    } else if (name == "c") {
      q.c = value;
    } else {
      throw std::invalid_argument("unknown toy parameter " + std::string(name));
    }
    params_ = q;
  }
  void SetParameters(const std::vector<std::pair<std::string, double>>& values,
                     const std::vector<std::pair<std::string, std::string>>&) override {
    ToyMap copy = *this;
    for (const auto& [n, v] : values) copy.SetParameter(n, v);
    params_ = copy.params_;
  }
  std::string GetChoice(std::string_view) const override { return ""; }
  void SetChoice(std::string_view name, std::string_view) override {
    throw std::invalid_argument("unknown toy choice " + std::string(name));
  }
  std::unique_ptr<ReturnMap> Clone() const override { return std::make_unique<ToyMap>(*this); }

  // The integrator steps a failing evaluation reports having taken (0 by default).
  void set_failure_steps(long steps) { failure_steps_ = steps; }
  // When a failing evaluation failed (0 by default; a completed step takes 1).
  void set_failure_time(double t) { failure_time_ = t; }
  // The heel strike's rate of a completed step (StepRecord::strike_rate; 0 by default).
  void set_strike_rate(std::function<double(const SectionVector&, const ToyParams&)> rate) {
    strike_rate_ = std::move(rate);
  }

 private:
  int dim_;
  Map map_;
  Jacobian jacobian_;
  Viability viability_;
  ToyParams params_;
  double p_lower_, p_upper_;
  long failure_steps_ = 0;
  double failure_time_ = 0.0;
  std::function<double(const SectionVector&, const ToyParams&)> strike_rate_;
};

inline SectionVector Vec(std::initializer_list<double> v) {
  SectionVector z(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) z[i++] = x;
  return z;
}

inline SectionMatrix Mat1(double a) {
  SectionMatrix m(1, 1);
  m(0, 0) = a;
  return m;
}

// Fold: P(z; p) = z + (p - kFoldP) - (z - kFoldZ)^2. Fixed points z = kFoldZ +- sqrt(p -
// kFoldP) for p >= kFoldP, multiplier 1 -+ 2 sqrt(p - kFoldP): the branch turns at p = kFoldP
// where the multiplier is +1 (a period doubling at p = kFoldP + 1 on the upper branch).
inline constexpr double kFoldP = 0.3;
inline constexpr double kFoldZ = 0.2;
inline ToyMap FoldMap(double p) {
  return ToyMap(
      1,
      [](const SectionVector& z, const ToyParams& q) {
        return Vec({z[0] + (q.p - kFoldP) - (z[0] - kFoldZ) * (z[0] - kFoldZ)});
      },
      [](const SectionVector& z, const ToyParams&) { return Mat1(1.0 - 2.0 * (z[0] - kFoldZ)); },
      ToyParams{p, 0.0});
}

// Logistic map P(z; p) = p z (1 - z): fixed point 1 - 1/p with multiplier 2 - p, period
// doubling at p = 3; the period-2 orbit z = (p + 1 +- sqrt((p - 3)(p + 1))) / (2p) has the
// multiplier 4 + 2p - p^2 (period doubling again at p = 1 + sqrt(6)).
inline ToyMap LogisticMap(double p) {
  return ToyMap(
      1, [](const SectionVector& z, const ToyParams& q) { return Vec({q.p * z[0] * (1 - z[0])}); },
      [](const SectionVector& z, const ToyParams& q) { return Mat1(q.p * (1 - 2 * z[0])); },
      ToyParams{p, 0.0});
}

// Neimark-Sacker: P(z) = w + r R(theta) (z - w) + (|z - w|^2, 0), w = (p, p^2), r = 0.8 + p:
// the fixed point w has the multipliers r e^{+-i theta}, on the unit circle at p = 0.2.
inline constexpr double kNsTheta = 1.0;
inline ToyMap NeimarkSackerMap(double p) {
  auto jac = [](const SectionVector& z, const ToyParams& q) {
    const double r = 0.8 + q.p, c = std::cos(kNsTheta), s = std::sin(kNsTheta);
    SectionMatrix J(2, 2);
    J << r * c, -r * s, r * s, r * c;
    J(0, 0) += 2 * (z[0] - q.p);
    J(0, 1) += 2 * (z[1] - q.p * q.p);
    return J;
  };
  return ToyMap(
      2,
      [](const SectionVector& z, const ToyParams& q) {
        const double r = 0.8 + q.p, c = std::cos(kNsTheta), s = std::sin(kNsTheta);
        const double u = z[0] - q.p, v = z[1] - q.p * q.p;
        return Vec({q.p + r * (c * u - s * v) + u * u + v * v, q.p * q.p + r * (s * u + c * v)});
      },
      jac, ToyParams{p, 0.0});
}

// Neutral saddle: P(z) = w + diag(2 + p, 0.5) (z - w), w = (p, 0): real multipliers whose
// product 1 + p/2 passes 1 at p = 0, which changes the sign of the Neimark-Sacker test
// without being a Neimark-Sacker point.
inline ToyMap NeutralSaddleMap(double p) {
  return ToyMap(
      2,
      [](const SectionVector& z, const ToyParams& q) {
        return Vec({q.p + (2 + q.p) * (z[0] - q.p), 0.5 * z[1]});
      },
      [](const SectionVector&, const ToyParams& q) {
        SectionMatrix J(2, 2);
        J << 2 + q.p, 0, 0, 0.5;
        return J;
      },
      ToyParams{p, 0.0});
}

// A physical end: P(z) = p + c + 0.5 (z - p - c) has the fixed point p + c; the walker
// "falls" (the map cannot be evaluated) where z > 1, so the branch ends at p = 1 - c.
inline ToyMap FallingMap(double p, StepOutcome outcome = StepOutcome::kFall) {
  return ToyMap(
      1,
      [](const SectionVector& z, const ToyParams& q) {
        return Vec({q.p + q.c + 0.5 * (z[0] - q.p - q.c)});
      },
      [](const SectionVector&, const ToyParams&) { return Mat1(0.5); }, ToyParams{p, 0.0},
      [outcome](const SectionVector& z, const ToyParams&) {
        return z[0] > 1.0 ? outcome : StepOutcome::kHeelStrike;
      });
}

// A branch z* = p whose heel strike turns tangential at p = 1: the strike rate
// (1 - z)(1 + z/2) falls to 0 there, and where it is below 0.02 the step fails
// with `outcome` at `failure_time` (past the period 1: the swing foot missed the ground; inside
// it: a failure before the strike, which is no grazing).
inline ToyMap GrazingMap(double failure_time, StepOutcome outcome = StepOutcome::kFall) {
  // (Of z alone, as FallingMap's failure: the central differences in p at fixed z then do not
  // meet the failure before the branch does.)
  auto rate = [](const SectionVector& z, const ToyParams&) {
    return (1.0 - z[0]) * (1.0 + 0.5 * z[0]);
  };
  ToyMap map(
      1, [](const SectionVector& z, const ToyParams& q) { return Vec({0.5 * (z[0] + q.p)}); },
      [](const SectionVector&, const ToyParams&) { return Mat1(0.5); }, ToyParams{0.0, 0.0},
      [rate, outcome](const SectionVector& z, const ToyParams& q) {
        return rate(z, q) < 0.02 ? outcome : StepOutcome::kHeelStrike;
      });
  map.set_failure_time(failure_time);
  map.set_strike_rate(rate);
  return map;
}

}  // namespace gaitcont::testing
