// The functions of common/math/elementary.h against the C library's long double ones (x87, 64-bit
// significands: their error is a thousandth of a double ulp), over the ranges the model uses and
// beyond, and at the special values C defines.
#include "common/math/elementary.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include "common/math/series.h"
#include "common/util/rng.h"

namespace skyweave::math {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// |got - want| in units of the last place of want rounded to double.
double ulps(double got, long double want) {
  const double w = static_cast<double>(want);
  if (w == 0.0) return got == 0.0 ? 0.0 : kInf;
  const double ulp = std::nextafter(std::fabs(w), kInf) - std::fabs(w);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - want) / ulp);
}

// The largest error over n points drawn uniformly from [lo, hi].
double worst_ulps(const std::function<double(double)>& f,
                  const std::function<long double(long double)>& reference, double lo, double hi,
                  int n = 20000) {
  Rng rng(12345);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(lo, hi);
    worst = std::max(worst, ulps(f(x), reference(x)));
  }
  return worst;
}

// exp's scaling by 2^k gives std::ldexp's bits for every k, also where the product is subnormal,
// overflows, or 2^k itself is not a normal double.
TEST(Elementary, TimesPow2IsLdexp) {
  const double min_normal = std::numeric_limits<double>::min();
  for (const double p : {1.0, 0.7071067811865476, 1.4142135623730951, std::nextafter(1.0, 0.0),
                         std::nextafter(2.0, 0.0), -1.25, 0.0, min_normal, min_normal / 3.0,
                         std::numeric_limits<double>::max(), kInf}) {
    for (int k = -1100; k <= 1100; ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(times_pow2(p, k)),
                std::bit_cast<std::uint64_t>(std::ldexp(p, k)))
          << p << " 2^" << k;
    }
  }
}

TEST(Elementary, ExpWithinOneUlp) {
  auto ref = [](long double x) { return expl(x); };
  EXPECT_LE(worst_ulps(exp, ref, -1.0, 1.0), 1.0);
  EXPECT_LE(worst_ulps(exp, ref, -700.0, 700.0), 1.0);
  EXPECT_LE(worst_ulps(exp, ref, -1e-8, 1e-8), 1.0);
}

TEST(Elementary, ExpSpecialValues) {
  EXPECT_EQ(exp(0.0), 1.0);
  EXPECT_EQ(exp(-kInf), 0.0);
  EXPECT_EQ(exp(kInf), kInf);
  EXPECT_EQ(exp(710.0), kInf);  // e^710 > DBL_MAX = 1.8e308 (e^709.78)
  EXPECT_EQ(exp(-746.0), 0.0);  // e^-746 < 2^-1075, half the smallest subnormal
  EXPECT_GT(exp(-740.0), 0.0);  // e^-740 = 4.2e-322, a subnormal
  EXPECT_TRUE(std::isnan(exp(std::nan(""))));
}

TEST(Elementary, Expm1AccurateNearZero) {
  auto ref = [](long double x) { return expm1l(x); };
  EXPECT_LE(worst_ulps(expm1, ref, -0.35, 0.35), 1.0);
  EXPECT_LE(worst_ulps(expm1, ref, -1e-10, 1e-10), 1.0);
  // Beyond |x| = 0.35, exp(x) - 1: exp's half ulp grows by e^x / (e^x - 1), up to 3.4 at 0.35.
  EXPECT_LE(worst_ulps(expm1, ref, -30.0, 30.0), 4.0);
  EXPECT_EQ(expm1(0.0), 0.0);
  EXPECT_EQ(expm1(-100.0), -1.0);
}

TEST(Elementary, LogAndLog2WithinOneAndAHalfUlps) {
  auto ref = [](long double x) { return logl(x); };
  auto ref2 = [](long double x) { return log2l(x); };
  EXPECT_LE(worst_ulps(log, ref, 0.5, 2.0), 1.5);
  EXPECT_LE(worst_ulps(log, ref, 1e-300, 1e300), 1.5);
  EXPECT_LE(worst_ulps(log, ref, 1.0, 1.0 + 1e-9), 1.5);
  // 1 + SNR in the radio model: [1, 1e12].
  EXPECT_LE(worst_ulps(log2, ref2, 1.0, 1e12), 1.0);
  EXPECT_LE(worst_ulps(log2, ref2, 0.5, 2.0), 2.0);
}

TEST(Elementary, LogSpecialValues) {
  EXPECT_EQ(log(1.0), 0.0);
  EXPECT_EQ(log2(1.0), 0.0);
  EXPECT_EQ(log2(1024.0), 10.0);          // m = 1, e = 10: e + 0
  EXPECT_EQ(log2(0x1.0p-1074), -1074.0);  // the smallest subnormal
  EXPECT_EQ(log(0.0), -kInf);
  EXPECT_EQ(log(kInf), kInf);
  EXPECT_TRUE(std::isnan(log(-1.0)));
  EXPECT_TRUE(std::isnan(log2(-1.0)));
}

TEST(Elementary, PowWithinItsBound) {
  // pow(10, dBm / 10) of the scenario and the path loss d^-alpha: |y log x| <= 35.
  Rng rng(7);
  for (int i = 0; i < 20000; ++i) {
    const double x = rng.uniform(1e-3, 1e7);
    const double y = rng.uniform(-2.0, 2.0);
    // y log x rounded costs up to |y log x| / 2 ulp of the result, log's error as much again.
    const double bound = 2.0 + 1.5 * std::fabs(y * std::log(x));
    ASSERT_LE(ulps(pow(x, y), powl(x, y)), bound) << "pow(" << x << ", " << y << ")";
  }
  EXPECT_EQ(pow(5.0, 0.0), 1.0);
  EXPECT_EQ(pow(1.0, kInf), 1.0);
  EXPECT_EQ(pow(0.0, 2.0), 0.0);
  EXPECT_EQ(pow(0.0, -1.0), kInf);
  EXPECT_TRUE(std::isnan(pow(-2.0, 0.5)));
  // (-2)^3 = -8 and (-2)^2 = 4 within the bound of 2^3 and 2^2.
  EXPECT_LE(ulps(pow(-2.0, 3.0), -8.0L), 2.0 + 1.5 * 3.0 * std::log(2.0));
  EXPECT_LE(ulps(pow(-2.0, 2.0), 4.0L), 2.0 + 1.5 * 2.0 * std::log(2.0));
  EXPECT_EQ(pow(0.5, kInf), 0.0);
  EXPECT_EQ(pow(2.0, kInf), kInf);
}

TEST(Elementary, TanhWithinThreeUlps) {
  auto ref = [](long double x) { return tanhl(x); };
  EXPECT_LE(worst_ulps(tanh, ref, -3.0, 3.0), 3.0);
  EXPECT_LE(worst_ulps(tanh, ref, -1e-6, 1e-6), 3.0);
  EXPECT_EQ(tanh(30.0), 1.0);
  EXPECT_EQ(tanh(-30.0), -1.0);
  EXPECT_EQ(tanh(0.0), 0.0);
}

TEST(Elementary, SinCosWithinOneAndAHalfUlpsOfTheModelsAngles) {
  auto sref = [](long double x) { return sinl(x); };
  auto cref = [](long double x) { return cosl(x); };
  // Angles of the model lie in [-2 pi, 2 pi].
  EXPECT_LE(worst_ulps(sin, sref, -7.0, 7.0), 1.5);
  EXPECT_LE(worst_ulps(cos, cref, -7.0, 7.0), 1.5);
  // The reduced argument's rounding adds up to an ulp far out.
  EXPECT_LE(worst_ulps(sin, sref, -1e5, 1e5), 2.5);
  EXPECT_LE(worst_ulps(cos, cref, -1e5, 1e5), 2.5);
}

TEST(Elementary, SinCosSpecialValues) {
  EXPECT_EQ(sin(0.0), 0.0);
  EXPECT_EQ(cos(0.0), 1.0);
  EXPECT_TRUE(std::signbit(sin(-0.0)));
  EXPECT_TRUE(std::isnan(sin(kInf)));
  EXPECT_TRUE(std::isnan(cos(std::nan(""))));
  // sin^2 + cos^2 = 1 within a few ulps, the identity rather than a reference.
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const double x = rng.uniform(-100.0, 100.0);
    EXPECT_NEAR(sin(x) * sin(x) + cos(x) * cos(x), 1.0, 4e-16) << x;
  }
  // Beyond 2^20 pi/2 still a value in [-1, 1].
  EXPECT_LE(std::fabs(sin(1e300)), 1.0);
}

TEST(Elementary, Atan2WithinTwoAndAHalfUlps) {
  Rng rng(11);
  for (int i = 0; i < 20000; ++i) {
    const double y = rng.uniform(-1e3, 1e3);
    const double x = rng.uniform(-1e3, 1e3);
    ASSERT_LE(ulps(atan2(y, x), atan2l(y, x)), 2.5) << "atan2(" << y << ", " << x << ")";
  }
}

TEST(Elementary, Atan2SpecialValues) {
  const double pi = 3.14159265358979323846;
  EXPECT_EQ(atan2(0.0, 1.0), 0.0);
  EXPECT_TRUE(std::signbit(atan2(-0.0, 1.0)));
  EXPECT_EQ(atan2(0.0, -1.0), pi);
  EXPECT_EQ(atan2(-0.0, -0.0), -pi);
  EXPECT_EQ(atan2(1.0, 0.0), pi / 2);
  EXPECT_EQ(atan2(-1.0, 0.0), -pi / 2);
  EXPECT_EQ(atan2(kInf, kInf), pi / 4);
  EXPECT_EQ(atan2(kInf, -kInf), 3 * pi / 4);
  EXPECT_EQ(atan2(1.0, -kInf), pi);
  EXPECT_EQ(atan2(kInf, 5.0), pi / 2);
  EXPECT_LE(ulps(atan2(1.0, 1.0), 0.785398163397448309615660845819875721L), 1.0);
  EXPECT_TRUE(std::isnan(atan2(std::nan(""), 1.0)));
}

TEST(Elementary, ErfcWithinFourUlps) {
  auto ref = [](long double x) { return erfcl(x); };
  EXPECT_LE(worst_ulps(erfc, ref, -0.5, 0.5), 4.0);
  EXPECT_LE(worst_ulps(erfc, ref, 0.5, 4.0), 4.0);
  EXPECT_LE(worst_ulps(erfc, ref, 4.0, 27.0), 4.0);
  EXPECT_LE(worst_ulps(erfc, ref, -6.0, -0.5), 4.0);
  // Every interval of the Chebyshev table at its ends.
  for (double x : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 26.0}) {
    EXPECT_LE(ulps(erfc(x), erfcl(x)), 4.0) << x;
    EXPECT_LE(ulps(erfc(std::nextafter(x, 0.0)), erfcl(std::nextafter(x, 0.0))), 4.0) << x;
  }
}

TEST(Elementary, ErfcSpecialValues) {
  EXPECT_EQ(erfc(0.0), 1.0);
  EXPECT_EQ(erfc(kInf), 0.0);
  EXPECT_EQ(erfc(-kInf), 2.0);
  EXPECT_EQ(erfc(28.0), 0.0);  // erfc(28) = 6.6e-343, below the smallest subnormal
  EXPECT_GT(erfc(27.0), 0.0);  // erfc(27) = 5.2e-319, a subnormal
  EXPECT_TRUE(std::isnan(erfc(std::nan(""))));
}

}  // namespace
}  // namespace skyweave::math
