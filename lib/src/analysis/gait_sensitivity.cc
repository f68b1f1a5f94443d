#include "gaitcont/analysis/gait_sensitivity.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gaitcont/poincare/floquet.h"

namespace gaitcont {
namespace {

using Values = std::vector<double>;

Values Indicators(const std::vector<Indicator>& which, const StepRecord& r) {
  Values v;
  v.reserve(which.size());
  for (Indicator i : which) v.push_back(IndicatorValue(i, r));
  return v;
}

// (I(+) - I(-)) / (2 s), or empty when a step failed.
Values Central(const std::vector<Indicator>& which, const StepRecord& plus, const StepRecord& minus,
               double s) {
  if (!plus.ok() || !minus.ok()) return {};
  const Values a = Indicators(which, plus), b = Indicators(which, minus);
  Values d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = (a[i] - b[i]) / (2 * s);
  return d;
}

double SquaredNorm(const Values& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return s;
}

}  // namespace

bool SensitivityOptions::IsValid(std::string* why) const {
  auto fail = [why](std::string text) {
    if (why) *why = std::move(text);
    return false;
  };
  if (indicators.empty()) return fail("indicators: at least one of step_time, step_length, speed");
  if (disturbances.empty()) return fail("disturbances: at least one (floor or push:NAME)");
  if (!(std::isfinite(fd_step) && fd_step >= 1e-8 && fd_step <= 1e-2)) {
    return fail(
        fmt::format("fd_step = {} is out of range: allowed 1e-8 <= fd_step <= 1e-2", fd_step));
  }
  if (max_steps < 10 || max_steps > 10000000) {
    return fail(fmt::format("max_steps = {} is out of range: allowed 10 <= max_steps <= 10000000",
                            max_steps));
  }
  return true;
}

SensitivityResult GaitSensitivity(const ReturnMap& map, const SectionVector& z_star,
                                  const SensitivityOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("sensitivity: " + why);
  if (z_star.size() != map.dim() || !z_star.allFinite()) {
    throw std::invalid_argument(
        fmt::format("fixed point: {} finite numbers are needed", map.dim()));
  }
  SensitivityResult res;
  res.indicators = options.indicators;
  res.z_star = z_star;
  const int n = map.dim();
  const auto& which = options.indicators;

  // A = DP(z*), exact, and the stability the sum needs.
  const FloquetResult fl = ComputeFloquet(map, z_star, FloquetMethod::kExact);
  res.map_evaluations += fl.map_evaluations;
  if (!fl.ok) {
    res.message = fl.message;
    return res;
  }
  res.A = fl.jacobian;
  res.max_multiplier_abs = fl.max_abs;
  if (!(fl.max_abs < 1.0)) {
    res.message = fmt::format(
        "the gait is not stable (max |multiplier| = {:.9g}): the response to a disturbance "
        "does not decay and the sensitivity norm is infinite",
        fl.max_abs);
    return res;
  }

  // C = d e / d z on the section, by central differences.
  std::vector<Values> C_columns(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double s = options.fd_step * std::max(1.0, std::abs(z_star[i]));
    SectionVector zp = z_star, zm = z_star;
    zp[i] += s;
    zm[i] -= s;
    C_columns[static_cast<std::size_t>(i)] = Central(which, map.Evaluate(zp), map.Evaluate(zm), s);
    res.map_evaluations += 2;
    if (C_columns[static_cast<std::size_t>(i)].empty()) {
      res.message = fmt::format(
          "a step {} {} away from the gait failed: the gait is at the edge of viability",
          map.section_names()[static_cast<std::size_t>(i)], s);
      return res;
    }
  }
  auto apply_C = [&](const SectionVector& dz) {
    Values e(which.size(), 0.0);
    for (int i = 0; i < n; ++i)
      for (std::size_t j = 0; j < which.size(); ++j)
        e[j] += C_columns[static_cast<std::size_t>(i)][j] * dz[i];
    return e;
  };

  for (const Disturbance& d : options.disturbances) {
    DisturbanceResponse r;
    r.disturbance = d;
    SectionVector dz(n);  // the section response of the first step on the section
    double total = 0.0;
    if (d.kind == Disturbance::Kind::kPush) {
      if (d.coordinate < 0 || d.coordinate >= n) {
        throw std::invalid_argument("disturbance: push coordinate out of range");
      }
      SectionVector e_i = SectionVector::Zero(n);
      e_i[d.coordinate] = 1.0;
      r.e.push_back(apply_C(e_i));  // e_0 = D = C e_i
      dz = res.A * e_i;             // z_1 = B = A e_i
    } else {
      const StateVector x_star = map.Embed(z_star);
      StateMatrix J;
      StateVector b;
      const StepRecord nominal = map.EvaluateFromState(x_star, 0.0, &J, &b);
      ++res.map_evaluations;
      if (!nominal.ok() || !b.allFinite()) {
        res.message = "the step from the gait with its floor derivative failed: " + nominal.message;
        return res;
      }
      // e_0 = D: the disturbed step's own indicators against the floor's height.
      const double s = options.fd_step * std::max(std::abs(nominal.figures.step_length), 1e-3);
      const Values D = Central(which, map.EvaluateFromState(x_star, s, nullptr, nullptr),
                               map.EvaluateFromState(x_star, -s, nullptr, nullptr), s);
      // e_1: the next step's indicators along x_1 = x* + b (a full state, off the section).
      const double bs = options.fd_step * std::max(1.0, x_star.cwiseAbs().maxCoeff()) /
                        std::max(b.cwiseAbs().maxCoeff(), 1e-300);
      const Values e1 =
          Central(which, map.EvaluateFromState(x_star + bs * b, 0.0, nullptr, nullptr),
                  map.EvaluateFromState(x_star - bs * b, 0.0, nullptr, nullptr), bs);
      res.map_evaluations += 4;
      if (D.empty() || e1.empty()) {
        res.message =
            "a step on a slightly displaced floor failed: the gait is at the edge "
            "of viability";
        return res;
      }
      r.e.push_back(D);
      r.e.push_back(e1);
      dz = map.Project(StateVector(J * b));  // z_2 = Project(J b)
    }
    for (const Values& e : r.e) total += SquaredNorm(e);
    // The tail: e_k = C dz_k, dz_{k+1} = A dz_k, until the terms no longer change the sum.
    const double scale = std::max(dz.cwiseAbs().maxCoeff(), 1e-300);
    bool decayed = false;
    while (static_cast<int>(r.e.size()) < options.max_steps) {
      Values e = apply_C(dz);
      const double t = SquaredNorm(e);
      total += t;
      r.e.push_back(std::move(e));
      dz = res.A * dz;
      if (dz.cwiseAbs().maxCoeff() <= 1e-17 * scale && t <= 1e-32 * total) {
        decayed = true;
        break;
      }
    }
    if (!decayed) {
      res.message = fmt::format(
          "the response to {} did not decay within {} steps (max |multiplier| = {:.9g})", d.name,
          options.max_steps, fl.max_abs);
      return res;
    }
    r.norm = std::sqrt(total);
    res.responses.push_back(std::move(r));
  }
  res.ok = true;
  return res;
}

}  // namespace gaitcont
