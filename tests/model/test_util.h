// Helpers shared by the seed walker's tests: matrix comparison that prints both sides,
// scalar flavours (double and ceres::Jet), seeded random states and parameter sets.
#pragma once

#include <gtest/gtest.h>

#include <ceres/jet.h>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitcont/internal/eigen.h"
#include "gaitcont/model/torso_biped_params.h"

namespace gaitcont::test_util {

// ||a - b||_inf <= tol * max(1, ||b||_inf), printing both matrices and the difference when
// it fails. `what` says what is compared.
template <class A, class B>
::testing::AssertionResult MatricesNear(const Eigen::MatrixBase<A>& a,
                                        const Eigen::MatrixBase<B>& b, double tol,
                                        const std::string& what = "") {
  const Eigen::MatrixXd da = a.template cast<double>();
  const Eigen::MatrixXd db = b.template cast<double>();
  if (da.rows() != db.rows() || da.cols() != db.cols()) {
    return ::testing::AssertionFailure() << what << ": sizes differ, " << da.rows() << "x"
                                         << da.cols() << " vs " << db.rows() << "x" << db.cols();
  }
  const double scale = std::max(1.0, db.lpNorm<Eigen::Infinity>());
  const double err = (da - db).lpNorm<Eigen::Infinity>();
  if (std::isfinite(err) && err <= tol * scale) return ::testing::AssertionSuccess();
  const Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", "\n", "  [", "]");
  std::ostringstream os;
  os << what << ": max |a - b| = " << err << " > " << tol << " * " << scale << "\n a =\n"
     << da.format(fmt) << "\n b =\n"
     << db.format(fmt) << "\n a - b =\n"
     << (da - db).format(fmt);
  return ::testing::AssertionFailure() << os.str();
}

// A RecordProperty key from a label (XML attribute names take no spaces or punctuation).
inline std::string PropertyKey(std::string label) {
  for (char& c : label) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return label;
}

// The message of the std::invalid_argument that f throws ("" and a test failure if it
// throws nothing or something else).
template <class F>
std::string InvalidArgumentMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something else than std::invalid_argument: " << e.what();
    return "";
  }
  ADD_FAILURE() << "did not throw";
  return "";
}

// ---------------------------------------------------------------------------------------------
// Scalar flavours. Value() strips the derivative part of a Jet.

using Jet4 = ceres::Jet<double, 4>;

inline double Value(double x) { return x; }
template <int N>
double Value(const ceres::Jet<double, N>& x) {
  return x.a;
}
template <class Derived>
Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime> Values(
    const Eigen::MatrixBase<Derived>& m) {
  Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime> out(m.rows(),
                                                                                    m.cols());
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.cols(); ++j) out(i, j) = Value(m(i, j));
  }
  return out;
}

// A double vector as scalars of type T (Jets with zero derivative part).
template <class T, int N>
Eigen::Matrix<T, N, 1> Lift(const Eigen::Matrix<double, N, 1>& x) {
  Eigen::Matrix<T, N, 1> out;
  for (int i = 0; i < N; ++i) out[i] = T(x[i]);
  return out;
}

// How a flavour differentiates a function f: R^N -> R^M given as a generic lambda that takes
// Eigen::Matrix<S, N, 1> and returns Eigen::Matrix<S, M, 1> for any scalar S.
//  - double: central differences, an oracle independent of the templates' derivatives;
//  - Jet: forward-mode automatic differentiation through the same templates.
template <class T>
struct Flavour;

template <>
struct Flavour<double> {
  static constexpr const char* kName = "double";
  // Central-difference step: truncation h^2/6 |f'''| and round-off eps |f| / h balance near
  // h = cbrt(eps) ~ 6e-6; 1e-5 gives ~1e-10 of each for the O(10) quantities here.
  static constexpr double kStep = 1e-5;
  // What central differences at kStep reach, with two orders of margin.
  static constexpr double kDerivativeTolerance = 1e-8;

  template <int N, class F>
  static auto Jacobian(F&& f, const Eigen::Matrix<double, N, 1>& x) {
    using Out = decltype(f(x));
    constexpr int M = Out::RowsAtCompileTime;
    Eigen::Matrix<double, M, N> J;
    for (int j = 0; j < N; ++j) {
      Eigen::Matrix<double, N, 1> xp = x, xm = x;
      xp[j] += kStep;
      xm[j] -= kStep;
      J.col(j) = (f(xp) - f(xm)) / (2 * kStep);
    }
    return J;
  }
};

template <>
struct Flavour<Jet4> {
  static constexpr const char* kName = "Jet";
  // Automatic differentiation is exact up to round-off in the O(10..100) quantities.
  static constexpr double kDerivativeTolerance = 1e-13;

  template <int N, class F>
  static auto Jacobian(F&& f, const Eigen::Matrix<double, N, 1>& x) {
    static_assert(N <= 4, "Jet4 seeds at most four inputs");
    Eigen::Matrix<Jet4, N, 1> xj;
    for (int i = 0; i < N; ++i) xj[i] = Jet4(x[i], i);
    const auto y = f(xj);
    constexpr int M = decltype(y)::RowsAtCompileTime;
    Eigen::Matrix<double, M, N> J;
    for (int i = 0; i < M; ++i) {
      for (int j = 0; j < N; ++j) J(i, j) = y[i].v[j];
    }
    return J;
  }
};

// Exact Jacobian by Jets, whatever the flavour (for oracles that must be exact).
template <int N, class F>
auto JetJacobian(F&& f, const Eigen::Matrix<double, N, 1>& x) {
  return Flavour<Jet4>::Jacobian<N>(std::forward<F>(f), x);
}

// ---------------------------------------------------------------------------------------------
// Parameter sets: Table I and others that move every field off its default.

inline TorsoBipedParams TableI() { return TorsoBipedParams{}; }

// Every field changed, the legs' CoM off centre, a torso offset, a slope.
inline TorsoBipedParams OtherParams() {
  TorsoBipedParams p;
  p.m = 3.0;
  p.m_T = 8.0;
  p.I = 0.02;
  p.I_T = 0.05;
  p.a = 0.6;
  p.b = 0.35;
  p.l_T = 0.45;
  p.R = 0.15;
  p.psi = 0.03;
  p.phi = 0.02;
  p.g = 9.5;
  p.gamma = 0.03;
  return p;
}

// Degenerate values the model admits: point feet, no torso, point-mass inertias.
inline TorsoBipedParams DegenerateParams() {
  TorsoBipedParams p;
  p.m_T = 0.0;
  p.l_T = 0.0;
  p.I = 0.0;
  p.I_T = 0.0;
  p.R = 0.0;
  return p;
}

// A heavy torso far above the hip leaning back, big feet, downhill.
inline TorsoBipedParams HeavyTorsoParams() {
  TorsoBipedParams p;
  p.m_T = 12.0;
  p.l_T = 0.5;
  p.I_T = 0.3;
  p.R = 0.5;
  p.psi = -0.05;
  p.gamma = 0.03;
  return p;
}

struct NamedParams {
  std::string name;
  TorsoBipedParams params;
};
inline std::vector<NamedParams> AllParamSets() {
  return {{"TableI", TableI()},
          {"Other", OtherParams()},
          {"Degenerate", DegenerateParams()},
          {"HeavyTorso", HeavyTorsoParams()}};
}

// Seeded random stance states x = [th1 th2 thd1 thd2] in a walking range.
class StateGenerator {
 public:
  explicit StateGenerator(unsigned seed) : rng_(seed) {}
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  Eigen::Vector4d Next() {
    return Eigen::Vector4d(Uniform(-0.7, 0.7), Uniform(-0.7, 0.7), Uniform(-2.5, 2.5),
                           Uniform(-2.5, 2.5));
  }

 private:
  std::mt19937 rng_;
};

}  // namespace gaitcont::test_util
