// The inlined sine and cosine of the stance flow's half angles (internal/sincos.h) against
// the C library's, and its dual-number overload against ceres::Jet's sin and cos.
#include "gaitcont/internal/sincos.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace gaitcont::internal {
namespace {

constexpr double kQuarterPi = 0.78539816339744830962;

// Distance in units in the last place of the reference's magnitude.
double Ulps(double value, long double reference) {
  const double r = static_cast<double>(std::fabs(reference));
  const double ulp = std::nextafter(r, std::numeric_limits<double>::infinity()) - r;
  return static_cast<double>(std::fabs(static_cast<long double>(value) - reference)) / ulp;
}

TEST(SinCos, WithinAQuarterPiItIsAccurateToUnderOneUlp) {
  // fdlibm's kernels are accurate to under 1 ulp on [-pi/4, pi/4] (measured here: 0.73 ulp
  // for the sine, 0.77 for the cosine), the x87 long double sinl/cosl is the reference (64-bit
  // mantissa, 11 bits beyond double's). A wrong coefficient digit would show as many ulps.
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<double> angle(-kQuarterPi, kQuarterPi);
  double worst_sin = 0.0, worst_cos = 0.0, worst_vs_libm = 0.0;
  for (int i = 0; i < 400000; ++i) {
    double x = angle(rng);
    if (i % 4 == 1) x *= 1e-4;                                    // small angles, where sin x ~ x
    if (i % 4 == 2) x = std::copysign(kQuarterPi, x) - x * 1e-6;  // next to the edge
    double s, c;
    SinCos(x, &s, &c);
    worst_sin = std::max(worst_sin, Ulps(s, sinl(static_cast<long double>(x))));
    worst_cos = std::max(worst_cos, Ulps(c, cosl(static_cast<long double>(x))));
    worst_vs_libm = std::max({worst_vs_libm, Ulps(s, std::sin(x)), Ulps(c, std::cos(x))});
  }
  EXPECT_LT(worst_sin, 1.0);
  EXPECT_LT(worst_cos, 1.0);
  // Both round to a neighbour of the exact value: at most one double apart.
  EXPECT_LE(worst_vs_libm, 1.0);
  double s, c;
  SinCos(0.0, &s, &c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  SinCos(-0.0, &s, &c);
  EXPECT_TRUE(std::signbit(s));  // sin(-0) = -0, as the C library's
}

TEST(SinCos, OutsideAQuarterPiAndForNaNItIsTheCLibrarys) {
  for (const double x : {std::nextafter(kQuarterPi, 1.0), -1.0, 2.5, 40.0, -1e6}) {
    double s, c;
    SinCos(x, &s, &c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  double s, c;
  SinCos(std::numeric_limits<double>::quiet_NaN(), &s, &c);
  EXPECT_TRUE(std::isnan(s));
  EXPECT_TRUE(std::isnan(c));
  SinCos(std::numeric_limits<double>::infinity(), &s, &c);
  EXPECT_TRUE(std::isnan(s));
  EXPECT_TRUE(std::isnan(c));
}

TEST(SinCos, ADualNumbersDerivativesAreCosAndMinusSin) {
  using Jet = ceres::Jet<double, 4>;
  for (const double x : {0.3, -0.7, 1.2}) {
    Jet j(x, 1);
    j.v[3] = -2.5;
    Jet s, c;
    SinCos(j, &s, &c);
    const Jet sr = ceres::sin(j), cr = ceres::cos(j);
    // The values within 1 ulp of the C library's (above); the lanes are cos and -sin of that
    // value times the argument's lanes, one more rounding.
    EXPECT_NEAR(s.a, sr.a, 2.3e-16) << x;
    EXPECT_NEAR(c.a, cr.a, 2.3e-16) << x;
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(s.v[i], sr.v[i], 1e-15) << x << " lane " << i;
      EXPECT_NEAR(c.v[i], cr.v[i], 1e-15) << x << " lane " << i;
    }
  }
  // Any other scalar: std::sin and std::cos.
  float fs, fc;
  SinCos(0.5f, &fs, &fc);
  EXPECT_EQ(fs, std::sin(0.5f));
  EXPECT_EQ(fc, std::cos(0.5f));
}

}  // namespace
}  // namespace gaitcont::internal
