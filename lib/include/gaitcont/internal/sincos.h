// The sine and cosine of one angle, inlined for arguments within pi/4 (the stance flow's half
// angles): the polynomial kernels of fdlibm (Sun Microsystems' k_sin.c and k_cos.c, also in
// FreeBSD's and musl's libm), which need no range reduction there and are accurate to under
// 1 ulp. Outside [-pi/4, pi/4], and for NaN, std::sin and std::cos.
//
// Why by hand (docs/performance.md, "The stance flow's sines by an inlined kernel"): the
// stance flow waits for its two sincos, and the C library's call costs about twice the
// latency of the inlined kernels, whose two angles also overlap. Tested against std::sin and
// std::cos (tests/model/sincos_test.cc).
#pragma once

#include <cmath>

namespace gaitcont::internal {

namespace sincos_detail {

// fdlibm's minimax coefficients on [-pi/4, pi/4]: sin x = x + x^3 (S1 + x^2 P(x^2)) and
// cos x = 1 - x^2/2 + x^4 Q(x^2).
constexpr double kS1 = -1.66666666666666324348e-01, kS2 = 8.33333333332248946124e-03,
                 kS3 = -1.98412698298579493134e-04, kS4 = 2.75573137070700676789e-06,
                 kS5 = -2.50507602534068634195e-08, kS6 = 1.58969099521155010221e-10;
constexpr double kC1 = 4.16666666666666019037e-02, kC2 = -1.38888888888741095749e-03,
                 kC3 = 2.48015872894767294178e-05, kC4 = -2.75573143513906633035e-07,
                 kC5 = 2.08757232129817482790e-09, kC6 = -1.13596475577881948265e-11;
constexpr double kQuarterPi = 0.78539816339744830962;

}  // namespace sincos_detail

// sin and cos of x; within 1 ulp of the C library's.
inline void SinCos(double x, double* s, double* c) {
  using namespace sincos_detail;
  if (!(std::abs(x) <= kQuarterPi)) {  // also NaN
    *s = std::sin(x);
    *c = std::cos(x);
    return;
  }
  // The polynomials by Estrin's scheme (shorter dependency chains than Horner's, the same
  // accuracy here); the cosine's last sum as in k_cos.c, with 1 - x^2/2 split for its error.
  const double z = x * x, z2 = z * z, z4 = z2 * z2;
  const double ps = (kS2 + z * kS3) + z2 * (kS4 + z * kS5) + z4 * kS6;
  // copysign only for x = -0 (which the sum would make +0); elsewhere the sign is x's already.
  *s = std::copysign(x + (z * x) * (kS1 + z * ps), x);
  const double pc = (kC1 + z * kC2) + z2 * (kC3 + z * kC4) + z4 * (kC5 + z * kC6);
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  *c = w + (((1.0 - w) - hz) + z2 * pc);
}

// The same for a forward-mode dual number (ceres::Jet: a value `a` and derivative lanes `v`),
// and std::sin / std::cos for any other scalar type.
template <class T>
void SinCos(const T& x, T* s, T* c) {
  if constexpr (requires {
                  x.a;
                  x.v;
                }) {
    double sa, ca;
    SinCos(x.a, &sa, &ca);
    s->a = sa;
    s->v = ca * x.v;
    c->a = ca;
    c->v = -sa * x.v;
  } else {
    using std::cos;
    using std::sin;
    *s = sin(x);
    *c = cos(x);
  }
}

}  // namespace gaitcont::internal
