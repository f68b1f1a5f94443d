// Tests of gaitcont::sim::Dop853 [Hairer, Norsett, Wanner, Solving ODEs I,
// 2nd ed., Sec. II.5 and II.6]: tableau order conditions, exactness on
// polynomials, convergence order, agreement with Boost.Odeint and closed
// forms, dense output, efficiency and failure modes.
// The file is longer than 500 lines: one integrator's tests (order conditions, convergence,
// dense output, failure modes) with the problems they integrate.

#include "gaitcont/sim/dop853.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <vector>

// Odeint's steppers copy default-initialized std::array scratch members;
// after inlining, GCC's -Wuninitialized reports that inside the Boost header.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// Counts heap allocations in this test binary, to check that the integrator
// never allocates. Replaces the global operator new/delete (plain forms;
// array forms forward to them). Kept out of line: inlined into new/delete
// expressions, malloc/free trip GCC's -Wmismatched-new-delete.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace gaitcont::sim {
namespace {

namespace odeint = boost::numeric::odeint;
using T = dop853_detail::Tableau;
constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------
// Test problems. All are callables void(const State&, State&, double).

// x'' = -x as a first order system; exact: (cos t, -sin t) from (1, 0).
struct Harmonic {
  void operator()(const std::array<double, 2>& x, std::array<double, 2>& dx, double /*t*/) const {
    dx[0] = x[1];
    dx[1] = -x[0];
  }
};

// Nonlinear pendulum theta'' = -sin(theta).
struct Pendulum {
  void operator()(const std::array<double, 2>& x, std::array<double, 2>& dx, double /*t*/) const {
    dx[0] = x[1];
    dx[1] = -std::sin(x[0]);
  }
};

// Van der Pol oscillator, mu = 1 (non-stiff).
struct VanDerPol {
  void operator()(const std::array<double, 2>& x, std::array<double, 2>& dx, double /*t*/) const {
    dx[0] = x[1];
    dx[1] = (1.0 - x[0] * x[0]) * x[1] - x[0];
  }
};

// Kepler problem (GM = 1), state (q1, q2, p1, p2).
struct Kepler {
  void operator()(const std::array<double, 4>& x, std::array<double, 4>& dx, double /*t*/) const {
    const double r2 = x[0] * x[0] + x[1] * x[1];
    const double r3 = r2 * std::sqrt(r2);
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = -x[0] / r3;
    dx[3] = -x[1] / r3;
  }
};

// Kepler orbit with semi-major axis 1 (period 2*pi) and eccentricity e,
// starting at pericentre.
std::array<double, 4> KeplerPericentre(double e) {
  return {1.0 - e, 0.0, 0.0, std::sqrt((1.0 + e) / (1.0 - e))};
}
double KeplerEnergy(const std::array<double, 4>& x) {
  return 0.5 * (x[2] * x[2] + x[3] * x[3]) - 1.0 / std::sqrt(x[0] * x[0] + x[1] * x[1]);
}
double KeplerAngularMomentum(const std::array<double, 4>& x) { return x[0] * x[3] - x[1] * x[2]; }

// Wraps a problem and counts its evaluations (for odeint, which copies the
// system, the counter lives outside).
template <class P>
struct Counted {
  P problem;
  long* count;
  template <class S>
  void operator()(const S& x, S& dx, double t) const {
    ++*count;
    problem(x, dx, t);
  }
};

template <std::size_t N>
double MaxAbsDiff(const std::array<double, N>& a, const std::array<double, N>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < N; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// Integrates with Step() until t() >= t_end, then lands exactly on t_end with
// a SingleStep from the last step's start. Returns false on failure.
template <int N, class F>
bool IntegrateTo(Dop853<N>& solver, F& f, double t_end, typename Dop853<N>::State& out) {
  while (solver.t() < t_end) {
    if (!solver.Step(f)) return false;
  }
  solver.SingleStep(f, solver.t_prev(), solver.x_prev(), t_end - solver.t_prev(), out);
  return true;
}

// odeint reference: Runge-Kutta-Fehlberg 7(8) at tolerance 1e-13.
template <class S, class F>
S OdeintRkf78(F f, S x, double t0, double t1) {
  odeint::integrate_adaptive(
      odeint::make_controlled(1e-13, 1e-13, odeint::runge_kutta_fehlberg78<S>()), f, x, t0, t1,
      1e-3);
  return x;
}

// ---------------------------------------------------------------------------
// Tableau: all order conditions, checked on the coefficients as compiled.

constexpr int kStages = 16;  // 12 method stages, FSAL stage 13, dense 14..16
using Vec = std::array<double, kStages>;
using Mat = std::array<Vec, kStages>;

Mat ButcherMatrix() {
  Mat a{};  // a[i-1][j-1] = Hairer's a_ij
  a[1][0] = T::kA21;
  a[2][0] = T::kA31, a[2][1] = T::kA32;
  a[3][0] = T::kA41, a[3][2] = T::kA43;
  a[4][0] = T::kA51, a[4][2] = T::kA53, a[4][3] = T::kA54;
  a[5][0] = T::kA61, a[5][3] = T::kA64, a[5][4] = T::kA65;
  a[6][0] = T::kA71, a[6][3] = T::kA74, a[6][4] = T::kA75, a[6][5] = T::kA76;
  a[7][0] = T::kA81, a[7][3] = T::kA84, a[7][4] = T::kA85, a[7][5] = T::kA86;
  a[7][6] = T::kA87;
  a[8][0] = T::kA91, a[8][3] = T::kA94, a[8][4] = T::kA95, a[8][5] = T::kA96;
  a[8][6] = T::kA97, a[8][7] = T::kA98;
  a[9][0] = T::kA10_1, a[9][3] = T::kA10_4, a[9][4] = T::kA10_5;
  a[9][5] = T::kA10_6, a[9][6] = T::kA10_7, a[9][7] = T::kA10_8;
  a[9][8] = T::kA10_9;
  a[10][0] = T::kA11_1, a[10][3] = T::kA11_4, a[10][4] = T::kA11_5;
  a[10][5] = T::kA11_6, a[10][6] = T::kA11_7, a[10][7] = T::kA11_8;
  a[10][8] = T::kA11_9, a[10][9] = T::kA11_10;
  a[11][0] = T::kA12_1, a[11][3] = T::kA12_4, a[11][4] = T::kA12_5;
  a[11][5] = T::kA12_6, a[11][6] = T::kA12_7, a[11][7] = T::kA12_8;
  a[11][8] = T::kA12_9, a[11][9] = T::kA12_10, a[11][10] = T::kA12_11;
  a[12][0] = T::kB1, a[12][5] = T::kB6, a[12][6] = T::kB7, a[12][7] = T::kB8;
  a[12][8] = T::kB9, a[12][9] = T::kB10, a[12][10] = T::kB11;
  a[12][11] = T::kB12;
  a[13][0] = T::kA14_1, a[13][6] = T::kA14_7, a[13][7] = T::kA14_8;
  a[13][8] = T::kA14_9, a[13][9] = T::kA14_10, a[13][10] = T::kA14_11;
  a[13][11] = T::kA14_12, a[13][12] = T::kA14_13;
  a[14][0] = T::kA15_1, a[14][5] = T::kA15_6, a[14][6] = T::kA15_7;
  a[14][7] = T::kA15_8, a[14][10] = T::kA15_11, a[14][11] = T::kA15_12;
  a[14][12] = T::kA15_13, a[14][13] = T::kA15_14;
  a[15][0] = T::kA16_1, a[15][5] = T::kA16_6, a[15][6] = T::kA16_7;
  a[15][7] = T::kA16_8, a[15][8] = T::kA16_9, a[15][12] = T::kA16_13;
  a[15][13] = T::kA16_14, a[15][14] = T::kA16_15;
  return a;
}

Vec Nodes() {
  return {0.0,    T::kC2,  T::kC3,  T::kC4, T::kC5, T::kC6,  T::kC7,  T::kC8,
          T::kC9, T::kC10, T::kC11, 1.0,    1.0,    T::kC14, T::kC15, T::kC16};
}

Vec Weights() {
  return {T::kB1, 0,       0,       0,       0, T::kB6, T::kB7, T::kB8,
          T::kB9, T::kB10, T::kB11, T::kB12, 0, 0,      0,      0};
}

// Rooted trees up to order 8 with their density gamma and the stage vector
// Phi_i(t) = prod_{children u} (A Phi(u))_i, so that a method with weights w
// has order p iff sum_i w_i Phi_i(t) = 1/gamma(t) for all |t| <= p
// [Hairer, Sec. II.2].
struct Tree {
  int order;
  double gamma;
  Vec phi;
};

std::vector<Tree> TreesUpTo(int max_order, const Mat& a) {
  std::vector<Tree> trees;
  trees.push_back({1, 1.0, {}});
  trees[0].phi.fill(1.0);
  std::vector<Vec> a_phi;  // A * phi for each tree
  auto mult = [&a](const Vec& v) {
    Vec w{};
    for (int i = 0; i < kStages; ++i) {
      for (int j = 0; j < kStages; ++j) w[i] += a[i][j] * v[j];
    }
    return w;
  };
  for (int n = 2; n <= max_order; ++n) {
    a_phi.clear();
    for (const Tree& t : trees) a_phi.push_back(mult(t.phi));
    const std::size_t existing = trees.size();
    // Children: multisets of existing trees (non-decreasing index) with total
    // order n - 1.
    std::vector<std::size_t> children;
    auto grow = [&](auto& self, int remaining, std::size_t first) -> void {
      if (remaining == 0) {
        Tree t{n, static_cast<double>(n), {}};
        t.phi.fill(1.0);
        for (std::size_t c : children) {
          t.gamma *= trees[c].gamma;
          for (int i = 0; i < kStages; ++i) t.phi[i] *= a_phi[c][i];
        }
        trees.push_back(t);
        return;
      }
      for (std::size_t c = first; c < existing; ++c) {
        if (trees[c].order > remaining) continue;
        children.push_back(c);
        self(self, remaining - trees[c].order, c);
        children.pop_back();
      }
    };
    grow(grow, n - 1, 0);
  }
  return trees;
}

double Dot(const Vec& w, const Vec& v) {
  double s = 0.0;
  for (int i = 0; i < kStages; ++i) s += w[i] * v[i];
  return s;
}

// Double-precision residuals of conditions that hold exactly for the
// 30-digit coefficients; the largest products of coefficients are ~1e3, so
// round-off stays below ~1e-13, whereas a typo in any of the first ~12
// significant digits of a coefficient would show up above this.
constexpr double kOrderConditionTol = 1e-12;

TEST(Dop853TableauTest, RowSumsEqualNodes) {
  const Mat a = ButcherMatrix();
  const Vec c = Nodes();
  for (int i = 0; i < kStages; ++i) {
    double row = 0.0;
    for (int j = 0; j < kStages; ++j) row += a[i][j];
    EXPECT_NEAR(row, c[i], kOrderConditionTol) << "stage " << i + 1;
  }
}

TEST(Dop853TableauTest, OrderConditions) {
  const Mat a = ButcherMatrix();
  const std::vector<Tree> trees = TreesUpTo(8, a);
  ASSERT_EQ(trees.size(), 200u);  // 1+1+2+4+9+20+48+115 rooted trees
  const Vec b = Weights();
  Vec er{};  // 5th order estimator b - bhat5: annihilates trees up to order 5
  er[0] = T::kEr1, er[5] = T::kEr6, er[6] = T::kEr7, er[7] = T::kEr8;
  er[8] = T::kEr9, er[9] = T::kEr10, er[10] = T::kEr11, er[11] = T::kEr12;
  Vec bhh{};  // 3rd order weights of err3
  bhh[0] = T::kBhh1, bhh[8] = T::kBhh2, bhh[11] = T::kBhh3;
  for (std::size_t k = 0; k < trees.size(); ++k) {
    const Tree& t = trees[k];
    EXPECT_NEAR(Dot(b, t.phi), 1.0 / t.gamma, kOrderConditionTol) << k;
    if (t.order <= 5) {
      EXPECT_NEAR(Dot(er, t.phi), 0.0, kOrderConditionTol) << k;
    }
    if (t.order <= 3) {
      EXPECT_NEAR(Dot(bhh, t.phi), 1.0 / t.gamma, kOrderConditionTol) << k;
    }
  }
}

// The continuous extension y(t0 + s h) = y0 + h sum_j B_j(s) k_j implied by
// Hairer's rcont1..8 has order 7: sum_j B_j(s) Phi_j(t) = s^|t| / gamma(t).
TEST(Dop853TableauTest, DenseOutputOrderConditions) {
  const Mat a = ButcherMatrix();
  const std::vector<Tree> trees = TreesUpTo(7, a);
  const Vec b = Weights();
  // rcont2..rcont8 as combinations h * sum_j r[m][j] k_j.
  std::array<Vec, 7> r{};
  r[0] = b;
  for (int j = 0; j < kStages; ++j) r[1][j] = (j == 0 ? 1.0 : 0.0) - b[j];
  for (int j = 0; j < kStages; ++j) {
    r[2][j] = r[0][j] - (j == 12 ? 1.0 : 0.0) - r[1][j];
  }
  r[3] = {T::kD41, 0,         0,         0,         0,         T::kD46,   T::kD47,   T::kD48,
          T::kD49, T::kD4_10, T::kD4_11, T::kD4_12, T::kD4_13, T::kD4_14, T::kD4_15, T::kD4_16};
  r[4] = {T::kD51, 0,         0,         0,         0,         T::kD56,   T::kD57,   T::kD58,
          T::kD59, T::kD5_10, T::kD5_11, T::kD5_12, T::kD5_13, T::kD5_14, T::kD5_15, T::kD5_16};
  r[5] = {T::kD61, 0,         0,         0,         0,         T::kD66,   T::kD67,   T::kD68,
          T::kD69, T::kD6_10, T::kD6_11, T::kD6_12, T::kD6_13, T::kD6_14, T::kD6_15, T::kD6_16};
  r[6] = {T::kD71, 0,         0,         0,         0,         T::kD76,   T::kD77,   T::kD78,
          T::kD79, T::kD7_10, T::kD7_11, T::kD7_12, T::kD7_13, T::kD7_14, T::kD7_15, T::kD7_16};
  for (double s : {0.1, 0.25, 0.4, 0.5, 0.63, 0.8, 0.9, 1.0}) {
    // y = r1 + s(r2 + s1(r3 + s(r4 + s1(r5 + s(r6 + s1(r7 + s r8))))))
    Vec weights{};
    double prefactor = 1.0;
    for (int m = 0; m < 7; ++m) {
      prefactor *= (m % 2 == 0) ? s : 1.0 - s;
      for (int j = 0; j < kStages; ++j) weights[j] += prefactor * r[m][j];
    }
    for (std::size_t k = 0; k < trees.size(); ++k) {
      EXPECT_NEAR(Dot(weights, trees[k].phi), std::pow(s, trees[k].order) / trees[k].gamma,
                  kOrderConditionTol)
          << "s=" << s << " tree " << k;
    }
  }
}

// ---------------------------------------------------------------------------
// 1. Exactness on polynomials.

// Values are O(1); one step accumulates ~20 rounded operations.
constexpr double kRoundOffTol = 1e-14;

// x_k' = k t^(k-1), k = 0..9: x_k = t^k. Quadrature order 8 of the weights
// makes degrees <= 8 exact; degree 9 must not be (sum b c^8 - 1/9 = 2.7e-5).
struct Monomials {
  void operator()(const std::array<double, 10>& /*x*/, std::array<double, 10>& dx, double t) const {
    for (int k = 0; k < 10; ++k) dx[k] = k * std::pow(t, k - 1);
    dx[0] = 0.0;
  }
};

TEST(Dop853Test, IntegratesPolynomialsOfDegreeEightExactly) {
  Monomials f;
  Dop853<10> solver;
  const double t0 = 0.5;
  const double h = 1.0;
  std::array<double, 10> x0;
  for (int k = 0; k < 10; ++k) x0[k] = std::pow(t0, k);
  std::array<double, 10> x1;
  solver.SingleStep(f, t0, x0, h, x1);
  for (int k = 0; k <= 8; ++k) {
    EXPECT_NEAR(x1[k], std::pow(t0 + h, k), kRoundOffTol * std::pow(1.5, k)) << "degree " << k;
  }
  EXPECT_GT(std::abs(x1[9] - std::pow(t0 + h, 9)), 1e-5);  // 9 * 2.7e-5
  EXPECT_EQ(solver.rhs_evaluations(), 12);
}

// Autonomous chain x_1' = x_2, ..., x_8' = x_9, x_9' = 0: the solution is a
// polynomial of degree 8 in t; exactness exercises the A matrix, not only b.
struct Chain {
  void operator()(const std::array<double, 9>& x, std::array<double, 9>& dx, double /*t*/) const {
    for (int k = 0; k < 8; ++k) dx[k] = x[k + 1];
    dx[8] = 0.0;
  }
};

TEST(Dop853Test, IntegratesPolynomialChainExactly) {
  Chain f;
  Dop853<9> solver;
  std::array<double, 9> x0;
  x0.fill(1.0);
  const double h = 1.5;
  std::array<double, 9> x1;
  solver.SingleStep(f, 0.0, x0, h, x1);
  // Exact: x_k(h) = sum_{m >= k} h^(m-k) / (m-k)!.
  for (int k = 0; k < 9; ++k) {
    double exact = 0.0;
    double term = 1.0;
    for (int m = k; m < 9; ++m) {
      exact += term;
      term *= h / (m - k + 1);
    }
    EXPECT_NEAR(x1[k], exact, kRoundOffTol * exact) << k;
  }
}

// ---------------------------------------------------------------------------
// 2. Convergence order of fixed steps.

// Global error of n fixed SingleSteps over [0, t_end].
template <int N, class F>
std::array<double, N> FixedSteps(F& f, std::array<double, N> x, double t_end, int n) {
  Dop853<N> solver;
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) solver.SingleStep(f, i * h, x, h, x);
  return x;
}

// Observed order log2(e(h)/e(h/2)) of an 8th order method in the asymptotic
// range, where the errors here are ~1e-6..1e-12, well above round-off.
constexpr double kMinOrder = 7.5;
constexpr double kMaxOrder = 8.5;

TEST(Dop853Test, HarmonicOscillatorErrorScalesAsH8) {
  Harmonic f;
  const double t_end = 4.0 * kPi;
  const std::array<double, 2> exact = {std::cos(t_end), -std::sin(t_end)};
  std::vector<double> errors;
  for (int n : {8, 16, 32, 64}) {
    errors.push_back(MaxAbsDiff(FixedSteps<2>(f, {1.0, 0.0}, t_end, n), exact));
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    std::printf("harmonic: e=%.3e -> %.3e, order %.3f\n", errors[i], errors[i + 1], order);
    EXPECT_GT(order, kMinOrder);
    EXPECT_LT(order, kMaxOrder);
  }
}

// Nonlinear, non-autonomous test: the linear oscillator only tests the
// "tall tree" conditions. Reference: 4096 steps (error ~4e-15). Pairwise
// ratios wobble (7.2..8.5) in this pre-asymptotic range because error terms
// of different order compete, so the order is the least-squares slope of
// log(error) over n = 8..48 steps, where errors fall from 2e-7 to 1e-13.
struct ForcedPendulum {
  void operator()(const std::array<double, 2>& x, std::array<double, 2>& dx, double t) const {
    dx[0] = x[1];
    dx[1] = -std::sin(x[0]) + 0.5 * std::cos(1.3 * t) * x[0] * x[1];
  }
};

TEST(Dop853Test, NonlinearErrorScalesAsH8) {
  ForcedPendulum f;
  const std::array<double, 2> x0 = {1.0, 0.5};
  const double t_end = 6.0;
  const std::array<double, 2> reference = FixedSteps<2>(f, x0, t_end, 4096);
  std::vector<double> log_h;
  std::vector<double> log_e;
  for (int n : {8, 12, 16, 24, 32, 48}) {
    const double e = MaxAbsDiff(FixedSteps<2>(f, x0, t_end, n), reference);
    std::printf("forced pendulum: n=%d e=%.3e\n", n, e);
    log_h.push_back(std::log(t_end / n));
    log_e.push_back(std::log(e));
  }
  const double m = static_cast<double>(log_h.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < log_h.size(); ++i) {
    sx += log_h[i];
    sy += log_e[i];
    sxx += log_h[i] * log_h[i];
    sxy += log_h[i] * log_e[i];
  }
  const double order = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  std::printf("forced pendulum: fitted order %.3f\n", order);
  EXPECT_GT(order, kMinOrder);
  EXPECT_LT(order, kMaxOrder);
}

// ---------------------------------------------------------------------------
// 3. Adaptive integration against Boost.Odeint and closed forms.

Dop853Options Tight() {
  Dop853Options o;
  o.rtol = 1e-12;
  o.atol = 1e-12;
  return o;
}

// Both integrators run at ~1e-12..1e-13 local tolerance over tens of steps
// per period; their global errors accumulate to a few 1e-11 over these
// horizons, so 1e-10 leaves margin while catching any real defect.
constexpr double kAgreementTol = 1e-10;

TEST(Dop853Test, HarmonicOscillatorMatchesClosedForm) {
  Harmonic f;
  Dop853<2> solver(Tight());
  solver.Initialize(f, 0.0, {1.0, 0.0});
  const double t_end = 10.0 * 2.0 * kPi;
  std::array<double, 2> x;
  ASSERT_TRUE(IntegrateTo(solver, f, t_end, x));
  EXPECT_NEAR(x[0], 1.0, kAgreementTol);
  EXPECT_NEAR(x[1], 0.0, kAgreementTol);
  const std::array<double, 2> ref = OdeintRkf78(f, std::array<double, 2>{1.0, 0.0}, 0.0, t_end);
  EXPECT_LT(MaxAbsDiff(x, ref), kAgreementTol);
}

TEST(Dop853Test, KeplerOrbitMatchesOdeintAndClosedForm) {
  Kepler f;
  const std::array<double, 4> x0 = KeplerPericentre(0.5);
  const double t_end = 3.0 * 2.0 * kPi;  // 3 periods: back at pericentre
  Dop853<4> solver(Tight());
  solver.Initialize(f, 0.0, x0);
  std::array<double, 4> x;
  ASSERT_TRUE(IntegrateTo(solver, f, t_end, x));
  const std::array<double, 4> ref = OdeintRkf78(f, x0, 0.0, t_end);
  std::printf(
      "kepler: |dop853 - x0| = %.3e, |dop853 - rkf78| = %.3e, "
      "steps %ld (+%ld rejected)\n",
      MaxAbsDiff(x, x0), MaxAbsDiff(x, ref), solver.accepted_steps(), solver.rejected_steps());
  EXPECT_LT(MaxAbsDiff(x, x0), kAgreementTol);
  EXPECT_LT(MaxAbsDiff(x, ref), kAgreementTol);
  EXPECT_NEAR(KeplerEnergy(x), KeplerEnergy(x0), kAgreementTol);
  EXPECT_NEAR(KeplerAngularMomentum(x), KeplerAngularMomentum(x0), kAgreementTol);
}

TEST(Dop853Test, PendulumAndVanDerPolMatchOdeint) {
  {
    Pendulum f;
    const std::array<double, 2> x0 = {2.5, 0.0};  // large amplitude
    Dop853<2> solver(Tight());
    solver.Initialize(f, 0.0, x0);
    std::array<double, 2> x;
    ASSERT_TRUE(IntegrateTo(solver, f, 30.0, x));
    const double d = MaxAbsDiff(x, OdeintRkf78(f, x0, 0.0, 30.0));
    std::printf("pendulum: |dop853 - rkf78| = %.3e\n", d);
    EXPECT_LT(d, kAgreementTol);
  }
  {
    VanDerPol f;
    const std::array<double, 2> x0 = {2.0, 0.0};
    Dop853<2> solver(Tight());
    solver.Initialize(f, 0.0, x0);
    std::array<double, 2> x;
    ASSERT_TRUE(IntegrateTo(solver, f, 20.0, x));
    const double d = MaxAbsDiff(x, OdeintRkf78(f, x0, 0.0, 20.0));
    std::printf("van der pol: |dop853 - rkf78| = %.3e\n", d);
    EXPECT_LT(d, kAgreementTol);
  }
}

TEST(Dop853Test, IntegratesBackwardWithNegativeInitialStep) {
  Harmonic f;
  Dop853Options o = Tight();
  o.initial_step = -0.1;
  Dop853<2> solver(o);
  solver.Initialize(f, 0.0, {1.0, 0.0});
  while (solver.t() > -5.0) ASSERT_TRUE(solver.Step(f));
  EXPECT_LT(solver.t_prev(), 0.0);
  std::array<double, 2> x;
  solver.SingleStep(f, solver.t_prev(), solver.x_prev(), -5.0 - solver.t_prev(), x);
  EXPECT_NEAR(x[0], std::cos(-5.0), kAgreementTol);
  EXPECT_NEAR(x[1], -std::sin(-5.0), kAgreementTol);
}

TEST(Dop853Test, HonoursMaxStepAndCountsEvaluations) {
  Kepler f;
  Dop853Options o;
  o.max_step = 0.05;
  Dop853<4> solver(o);
  solver.Initialize(f, 0.0, KeplerPericentre(0.9));  // needs rejections
  EXPECT_EQ(solver.rhs_evaluations(), 2);            // f(x0) and hinit
  for (int i = 0; i < 300; ++i) {
    ASSERT_TRUE(solver.Step(f));
    // t() - t_prev() carries the rounding error of t() (a few ulp of |t|).
    EXPECT_LE(solver.t() - solver.t_prev(),
              0.05 + 4.0 * std::numeric_limits<double>::epsilon() * std::abs(solver.t()));
    EXPECT_LE(solver.step_size(), 0.05);
  }
  EXPECT_EQ(solver.accepted_steps(), 300);
  // Hairer's count: 11 new stages per trial plus the FSAL stage per accepted.
  EXPECT_EQ(solver.rhs_evaluations(),
            2 + 12 * solver.accepted_steps() + 11 * solver.rejected_steps());
  std::printf("e=0.9 kepler: %ld accepted, %ld rejected\n", solver.accepted_steps(),
              solver.rejected_steps());
  EXPECT_GT(solver.rejected_steps(), 0);
  std::array<double, 4> x;
  solver.Interpolate(f, 0.5 * (solver.t_prev() + solver.t()), x);
  EXPECT_EQ(solver.rhs_evaluations(),
            5 + 12 * solver.accepted_steps() + 11 * solver.rejected_steps());
}

// Dop853Options::error_components: a rider component (an oscillation 40 times faster than
// the Kepler orbit, without feedback into it) left out of the error norm does not change the
// orbit's steps: the orbit and its step counts are bit-identical to the orbit integrated
// alone; in the norm it forces far more steps.
TEST(Dop853Test, ComponentsLeftOutOfTheErrorNormRideOnTheOthersSteps) {
  Kepler kepler;
  auto with_rider = [&kepler](const std::array<double, 5>& s, std::array<double, 5>& ds, double t) {
    std::array<double, 4> x{s[0], s[1], s[2], s[3]}, dx;
    kepler(x, dx, t);
    for (int i = 0; i < 4; ++i) ds[i] = dx[i];
    ds[4] = std::cos(40.0 * t);
  };
  const std::array<double, 4> x0 = KeplerPericentre(0.5);
  Dop853<4> alone{Dop853Options{}};
  alone.Initialize(kepler, 0.0, x0);
  Dop853Options o;
  o.error_components = 4;
  Dop853<5> riding(o);
  riding.Initialize(with_rider, 0.0, {x0[0], x0[1], x0[2], x0[3], 0.0});
  Dop853<5> controlled{Dop853Options{}};
  controlled.Initialize(with_rider, 0.0, {x0[0], x0[1], x0[2], x0[3], 0.0});
  while (alone.t() < 6.0) ASSERT_TRUE(alone.Step(kepler));
  while (riding.t() < 6.0) ASSERT_TRUE(riding.Step(with_rider));
  while (controlled.t() < 6.0) ASSERT_TRUE(controlled.Step(with_rider));
  EXPECT_EQ(riding.t(), alone.t());
  EXPECT_EQ(riding.accepted_steps(), alone.accepted_steps());
  EXPECT_EQ(riding.rejected_steps(), alone.rejected_steps());
  for (int i = 0; i < 4; ++i) EXPECT_EQ(riding.x()[i], alone.x()[i]) << i;
  // In the norm, the rider is integrated to the tolerance (sin(40 t) / 40); left out, its
  // error is whatever the orbit's steps give it (here 7e-2: the steps span radians of it).
  EXPECT_NEAR(controlled.x()[4], std::sin(40.0 * controlled.t()) / 40.0, 1e-9);
  EXPECT_GT(controlled.accepted_steps(), 2 * alone.accepted_steps());
}

// ---------------------------------------------------------------------------
// 4. Dense output.

TEST(Dop853Test, DenseOutputMatchesExactSolution) {
  Harmonic f;
  Dop853Options o;
  o.rtol = 1e-10;
  o.atol = 1e-10;
  Dop853<2> solver(o);
  solver.Initialize(f, 0.0, {1.0, 0.0});
  double max_dense_error = 0.0;
  double max_node_error = 0.0;
  while (solver.t() < 20.0) {
    ASSERT_TRUE(solver.Step(f));
    const double t = solver.t();
    max_node_error = std::max(
        max_node_error, MaxAbsDiff(solver.x(), std::array<double, 2>{std::cos(t), -std::sin(t)}));
    for (double s : {0.13, 0.37, 0.5, 0.71, 0.94}) {
      const double ts = solver.t_prev() + s * (solver.t() - solver.t_prev());
      std::array<double, 2> x;
      solver.Interpolate(f, ts, x);
      max_dense_error = std::max(max_dense_error,
                                 MaxAbsDiff(x, std::array<double, 2>{std::cos(ts), -std::sin(ts)}));
    }
  }
  std::printf("dense output: max error %.3e (at nodes %.3e), %ld steps\n", max_dense_error,
              max_node_error, solver.accepted_steps());
  // The 7th order extension's local error is of the size of the tolerance;
  // on top of it comes the global error at the nodes.
  constexpr double kDenseTol = 1e-9;  // 10 * tol over ~3 periods
  EXPECT_LT(max_dense_error, kDenseTol);
  EXPECT_LT(max_dense_error, max_node_error + 10.0 * o.rtol);
}

// Takes one step of exactly h from the exact state (loose tolerances so it is
// accepted) and returns the dense output error at t0 + s*h.
double DenseErrorOneStep(double h, double s) {
  Harmonic f;
  Dop853Options o;
  o.rtol = o.atol = 1.0;
  o.initial_step = o.max_step = h;
  Dop853<2> solver(o);
  const double t0 = 0.3;
  solver.Initialize(f, t0, {std::cos(t0), -std::sin(t0)});
  EXPECT_TRUE(solver.Step(f));
  EXPECT_EQ(solver.t(), t0 + h);
  const double ts = t0 + s * h;
  std::array<double, 2> x;
  solver.Interpolate(f, ts, x);
  return MaxAbsDiff(x, std::array<double, 2>{std::cos(ts), -std::sin(ts)});
}

TEST(Dop853Test, DenseOutputErrorScalesAsSeventhOrderExtension) {
  // A continuous extension of order 7 has local error O(h^8).
  for (double s : {0.3, 0.5, 0.8}) {
    std::vector<double> errors;
    for (double h : {2.0, 1.0, 0.5}) errors.push_back(DenseErrorOneStep(h, s));
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
      const double order = std::log2(errors[i] / errors[i + 1]);
      std::printf("dense s=%.1f: e=%.3e -> %.3e, local order %.3f\n", s, errors[i], errors[i + 1],
                  order);
      EXPECT_GT(order, kMinOrder);
      EXPECT_LT(order, kMaxOrder);
    }
  }
}

TEST(Dop853Test, DenseOutputReproducesStepEndpoints) {
  Pendulum f;
  Dop853<2> solver;
  solver.Initialize(f, 0.0, {2.0, 0.0});
  std::array<double, 2> x;
  solver.Interpolate(f, 0.0, x);  // before any step: the initial value
  EXPECT_EQ(x, solver.x());
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(solver.Step(f));
    solver.Interpolate(f, solver.t_prev(), x);
    EXPECT_EQ(x, solver.x_prev());  // s = 0 exactly
    solver.Interpolate(f, solver.t(), x);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(x[k], solver.x()[k], kRoundOffTol * std::max(1.0, std::abs(solver.x()[k])));
    }
  }
}

// Lazy dense output: no extra stages unless asked, 3 on the first call.
TEST(Dop853Test, DenseOutputIsLazy) {
  Pendulum f;
  Dop853<2> solver;
  solver.Initialize(f, 0.0, {1.0, 0.0});
  ASSERT_TRUE(solver.Step(f));
  const long before = solver.rhs_evaluations();
  std::array<double, 2> x;
  solver.Interpolate(f, 0.5 * solver.t(), x);
  EXPECT_EQ(solver.rhs_evaluations(), before + 3);
  solver.Interpolate(f, 0.7 * solver.t(), x);
  EXPECT_EQ(solver.rhs_evaluations(), before + 3);
  ASSERT_TRUE(solver.Step(f));
  EXPECT_EQ(solver.rhs_evaluations(), before + 3 + 12);
}

// ---------------------------------------------------------------------------
// 5. Cost compared with odeint's Dormand-Prince 5(4).

TEST(Dop853Test, FewerRhsEvaluationsThanOdeintDopri5) {
  using S = std::array<double, 4>;
  const S x0 = KeplerPericentre(0.5);
  const double t_end = 2.0 * 2.0 * kPi;
  constexpr double kTol = 1e-10;

  long dop853_count = 0;
  Counted<Kepler> f{Kepler{}, &dop853_count};
  Dop853Options o;
  o.rtol = o.atol = kTol;
  Dop853<4> solver(o);
  solver.Initialize(f, 0.0, x0);
  S x;
  ASSERT_TRUE(IntegrateTo(solver, f, t_end, x));
  EXPECT_EQ(dop853_count, solver.rhs_evaluations());

  long dopri5_count = 0;
  S y = x0;
  odeint::integrate_adaptive(odeint::make_controlled(kTol, kTol, odeint::runge_kutta_dopri5<S>()),
                             Counted<Kepler>{Kepler{}, &dopri5_count}, y, 0.0, t_end, 1e-3);
  std::printf(
      "RHS evaluations at tol %.0e: dop853 %ld, odeint dopri5 %ld "
      "(|dop853 - x0| = %.2e, |dopri5 - x0| = %.2e)\n",
      kTol, dop853_count, dopri5_count, MaxAbsDiff(x, x0), MaxAbsDiff(y, x0));
  EXPECT_LT(dop853_count, dopri5_count);
}

// ---------------------------------------------------------------------------
// 6. Failure modes and memory.

TEST(Dop853Test, BlowUpMakesStepReturnFalse) {
  struct BlowUp {  // x' = x^2, x(0) = 1: x = 1/(1-t), singular at t = 1
    void operator()(const std::array<double, 1>& x, std::array<double, 1>& dx, double /*t*/) const {
      dx[0] = x[0] * x[0];
    }
  } f;
  Dop853<1> solver;
  solver.Initialize(f, 0.0, {1.0});
  Dop853<1> last_good = solver;  // copy taken after each successful step
  int steps = 0;
  while (solver.Step(f)) {
    ASSERT_LT(++steps, 100000) << "did not stop";
    last_good = solver;
  }
  std::printf("blow-up: stopped at t = %.15f, x = %.3e after %d steps\n", solver.t(), solver.x()[0],
              steps);
  // The numerical solution blows up within ~tolerance of t = 1 (here it
  // reaches 1 + 8e-12 with x ~ 1e13), where the step size underflows.
  EXPECT_NEAR(solver.t(), 1.0, 1e-9);
  EXPECT_GT(solver.x()[0], 1e10);
  EXPECT_TRUE(std::isfinite(solver.x()[0]));
  EXPECT_TRUE(std::isfinite(solver.x_prev()[0]));
  // Left at the last good state; calling again fails again, harmlessly.
  EXPECT_EQ(solver.t(), last_good.t());
  EXPECT_EQ(solver.x(), last_good.x());
  EXPECT_FALSE(solver.Step(f));
  EXPECT_EQ(solver.t(), last_good.t());
  EXPECT_EQ(solver.x(), last_good.x());
  // The failed trials overwrote the stages; the dense output of the last
  // good step is rebuilt and equals the one of the untouched copy.
  const double t_mid = 0.5 * (solver.t_prev() + solver.t());
  std::array<double, 1> x;
  std::array<double, 1> x_ref;
  solver.Interpolate(f, t_mid, x);
  last_good.Interpolate(f, t_mid, x_ref);
  EXPECT_NEAR(x[0], x_ref[0], kRoundOffTol * std::abs(x_ref[0]));
}

TEST(Dop853Test, NanFromRhsIsRejectedThenReported) {
  struct Nan {  // x' = sqrt(1 - t): NaN for t > 1
    void operator()(const std::array<double, 1>& /*x*/, std::array<double, 1>& dx, double t) const {
      dx[0] = std::sqrt(1.0 - t);
    }
  } f;
  Dop853<1> solver;
  solver.Initialize(f, 0.0, {0.0});
  int steps = 0;
  while (solver.Step(f)) ASSERT_LT(++steps, 100000);
  EXPECT_LE(solver.t(), 1.0);
  EXPECT_TRUE(std::isfinite(solver.x()[0]));
  // Exact x = (2/3)(1 - (1-t)^1.5); the tolerance controls the error.
  EXPECT_NEAR(solver.x()[0], 2.0 / 3.0 * (1.0 - std::pow(1.0 - solver.t(), 1.5)), 1e-8);
}

TEST(Dop853Test, DoesNotAllocate) {
  Kepler f;
  Dop853<4> solver;
  std::array<double, 4> x;
  const long before = g_allocations.load();
  solver.Initialize(f, 0.0, KeplerPericentre(0.3));
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(solver.Step(f));
    solver.Interpolate(f, 0.5 * (solver.t_prev() + solver.t()), x);
  }
  solver.SingleStep(f, solver.t(), solver.x(), 0.1, x);
  EXPECT_EQ(g_allocations.load(), before);
}

}  // namespace
}  // namespace gaitcont::sim
