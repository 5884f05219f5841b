#include "common/stats/special.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skyweave::stats {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(StatsSpecial, LogGammaOfAnIntegerIsTheLogOfAFactorial) {
  // Gamma(n) = (n - 1)!, as the running sum of log k (its own rounding stays below 1e-13).
  double log_factorial = 0.0;  // log (n - 1)!
  for (int n = 1; n <= 200; ++n) {
    EXPECT_NEAR(log_gamma(n), log_factorial, 1e-13 * std::max(1.0, log_factorial)) << n;
    log_factorial += std::log(n);
  }
}

TEST(StatsSpecial, LogGammaOfHalfIntegersAndSmallArguments) {
  // Gamma(1/2) = sqrt(pi), Gamma(x + 1) = x Gamma(x): Gamma(3.5) = 2.5 * 1.5 * 0.5 sqrt(pi).
  EXPECT_NEAR(log_gamma(0.5), 0.5 * std::log(kPi), 4e-15);
  EXPECT_NEAR(log_gamma(3.5), std::log(1.875 * std::sqrt(kPi)), 4e-15);
  double gamma_half_integer = std::sqrt(kPi);  // Gamma(k + 1/2)
  for (int k = 1; k <= 30; ++k) {
    gamma_half_integer *= k - 0.5;
    EXPECT_NEAR(log_gamma(k + 0.5), std::log(gamma_half_integer),
                1e-14 * std::max(1.0, std::log(gamma_half_integer)))
        << k;
  }
  // Gamma(x) = 1/x - gamma_Euler + O(x): log Gamma(x) = -log x - gamma_Euler x + O(x^2).
  const double x = 1e-8;
  EXPECT_NEAR(log_gamma(x), -std::log(x) - 0.57721566490153286 * x, 1e-15);
}

TEST(StatsSpecial, LogGammaOfALargeArgumentFollowsStirling) {
  // log Gamma(x) = (x - 1/2) log x - x + log sqrt(2 pi) + 1/(12x) - 1/(360x^3) + ...
  for (double x : {1e3, 1e6, 1e9}) {
    const double stirling = (x - 0.5) * std::log(x) - x + 0.5 * std::log(2.0 * kPi) +
                            1.0 / (12.0 * x) - 1.0 / (360.0 * x * x * x);
    EXPECT_NEAR(log_gamma(x), stirling, 1e-15 * stirling) << x;
  }
}

TEST(StatsSpecial, LogBetaHasTheClosedFormsOfSmallIntegerArguments) {
  // B(a, b) = Gamma(a) Gamma(b) / Gamma(a + b): B(2, 3) = 1! 2! / 4! = 1/12, B(a, 1) = 1/a,
  // B(a, 2) = 1 / (a (a + 1)), B(a, 3) = 2 / (a (a + 1) (a + 2)), B(1/2, 1/2) = pi.
  EXPECT_NEAR(log_beta(2.0, 3.0), -std::log(12.0), 1e-14);
  EXPECT_NEAR(log_beta(0.5, 0.5), std::log(kPi), 1e-14);
  EXPECT_EQ(log_beta(2.0, 7.5), log_beta(7.5, 2.0));
  // On both sides of the switch to Stirling's series at 100.
  for (double a : {7.3, 99.0, 100.0, 250.5, 1e6, 1e9}) {
    EXPECT_NEAR(log_beta(a, 1.0), -std::log(a), 1e-13) << a;
    EXPECT_NEAR(log_beta(a, 2.0), -std::log(a) - std::log(a + 1.0), 1e-13) << a;
    EXPECT_NEAR(log_beta(3.0, a),
                std::log(2.0) - std::log(a) - std::log(a + 1.0) - std::log(a + 2.0), 1e-13)
        << a;
  }
}

TEST(StatsSpecial, LogBetaOfAHalfFollowsTheGammaRatioSeries) {
  // B(a, 1/2) = sqrt(pi) Gamma(a) / Gamma(a + 1/2), and for large a
  //   Gamma(a + 1/2) / Gamma(a)
  //     = sqrt(a) (1 - 1/(8a) + 1/(128a^2) + 5/(1024a^3) - 21/(32768a^4) + ...),
  // the a^-5 term below 1e-20 for a >= 5e3.
  for (double a : {5e3, 5e5, 5e7}) {
    const double ratio =
        std::sqrt(a) * (1.0 - 1.0 / (8.0 * a) + 1.0 / (128.0 * a * a) + 5.0 / (1024.0 * a * a * a) -
                        21.0 / (32768.0 * a * a * a * a));
    EXPECT_NEAR(log_beta(a, 0.5), 0.5 * std::log(kPi) - std::log(ratio), 1e-13) << a;
  }
}

TEST(StatsSpecial, IncompleteBetaHasItsClosedForms) {
  for (double x : {0.05, 0.3, 0.5, 0.77, 0.999}) {
    // I_x(1, 1) = x, I_x(a, 1) = x^a, I_x(1, b) = 1 - (1 - x)^b.
    EXPECT_NEAR(regularized_incomplete_beta(x, 1.0, 1.0), x, 1e-14) << x;
    EXPECT_NEAR(regularized_incomplete_beta(x, 2.5, 1.0), std::pow(x, 2.5), 1e-14) << x;
    EXPECT_NEAR(regularized_incomplete_beta(x, 40.0, 1.0), std::pow(x, 40.0), 1e-14) << x;
    EXPECT_NEAR(regularized_incomplete_beta(x, 1.0, 3.5), 1.0 - std::pow(1.0 - x, 3.5), 1e-14) << x;
    EXPECT_NEAR(regularized_incomplete_beta(x, 1.0, 0.3), 1.0 - std::pow(1.0 - x, 0.3), 1e-14) << x;
    // I_x(2, 2) = int_0^x 6 s (1 - s) ds = 3x^2 - 2x^3.
    EXPECT_NEAR(regularized_incomplete_beta(x, 2.0, 2.0), 3.0 * x * x - 2.0 * x * x * x, 1e-14)
        << x;
    // I_x(1/2, 1/2) = (2 / pi) asin(sqrt(x)), the arcsine distribution.
    EXPECT_NEAR(regularized_incomplete_beta(x, 0.5, 0.5), 2.0 / kPi * std::asin(std::sqrt(x)),
                1e-14)
        << x;
    // I_x(a, b) = 1 - I_{1-x}(b, a).
    EXPECT_NEAR(regularized_incomplete_beta(x, 2.3, 4.7),
                1.0 - regularized_incomplete_beta(1.0 - x, 4.7, 2.3), 1e-14)
        << x;
  }
  // Symmetric parameters put half the mass below 1/2.
  EXPECT_NEAR(regularized_incomplete_beta(0.5, 7.3, 7.3), 0.5, 1e-14);
  EXPECT_NEAR(regularized_incomplete_beta(0.5, 500.0, 500.0), 0.5, 1e-14);
}

// P(Bin(n, x) >= k), the pmf by its ratio recurrence from P(0) = (1 - x)^n.
double binomial_upper_tail(int n, double x, int k) {
  double pmf = std::pow(1.0 - x, n), tail = 0.0;
  for (int i = 0; i <= n; ++i) {
    if (i >= k) tail += pmf;
    pmf *= (n - i) / (i + 1.0) * x / (1.0 - x);
  }
  return tail;
}

TEST(StatsSpecial, IncompleteBetaOfIntegersIsABinomialTail) {
  // For integer a, b: I_x(a, b) = P(Bin(a + b - 1, x) >= a) (the a-th smallest of a + b - 1
  // uniforms is Beta(a, b) and is below x when at least a of them are).
  EXPECT_NEAR(regularized_incomplete_beta(0.4, 30.0, 21.0), binomial_upper_tail(50, 0.4, 30),
              1e-13);
  EXPECT_NEAR(regularized_incomplete_beta(0.52, 200.0, 180.0), binomial_upper_tail(379, 0.52, 200),
              1e-12);
  // Deep in a tail: relative accuracy.
  const double tail = binomial_upper_tail(60, 0.1, 40);
  EXPECT_NEAR(regularized_incomplete_beta(0.1, 40.0, 21.0), tail, 1e-12 * tail);
}

TEST(StatsSpecial, IncompleteBetaOfALargeParameterNearTheSwitchPoint) {
  // I_x(a, 2) = P(Bin(a + 1, x) >= a) = x^(a + 1) + (a + 1) x^a y = x^a (1 + a y), y = 1 - x.
  // For a = 5e6 the fraction is used up to y = 3 / (a + 4) = 6e-7, where 1 + d1 = ~2 / a: the
  // plain fraction kept ~1e-10 there. y is handed over as it is (x = 1 - y is rounded). The
  // logarithms that make up x^a y^b / B(a, b) are of size ~30 here: 3e-14 is their rounding.
  const double a = 5e6;
  for (double y : {2e-7, 5.9e-7, 6.1e-7, 2e-6, 1e-5}) {
    const double expected = std::exp(a * std::log1p(-y)) * (1.0 + a * y);
    EXPECT_NEAR(regularized_incomplete_beta(1.0 - y, y, a, 2.0), expected, 3e-14 * expected) << y;
  }
}

TEST(StatsSpecial, IncompleteBetaAtTheEndsAndOutsideTheDomain) {
  EXPECT_EQ(regularized_incomplete_beta(0.0, 2.0, 3.0), 0.0);
  EXPECT_EQ(regularized_incomplete_beta(1.0, 2.0, 3.0), 1.0);
  EXPECT_EQ(regularized_incomplete_beta(1.0, 0.0, 2.0, 3.0), 1.0);
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(-0.1, 2.0, 3.0)));
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(1.1, 2.0, 3.0)));
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(0.5, 0.0, 3.0)));
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(0.5, 2.0, -1.0)));
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(NAN, 2.0, 3.0)));
  EXPECT_TRUE(std::isnan(log_gamma(0.0)));
  EXPECT_TRUE(std::isnan(log_gamma(-2.5)));
  EXPECT_TRUE(std::isnan(log_beta(0.0, 1.0)));
}

// Phi(-x) for large x by the asymptotic series of the Mills ratio, 20 terms.
double mills_tail(double x) {
  double sum = 0.0, term = 1.0;
  for (int k = 0; k <= 20; ++k) {
    sum += term;
    term *= -(2.0 * k + 1.0) / (x * x);
  }
  return std::exp(-0.5 * x * x) / std::sqrt(2.0 * kPi) / x * sum;
}

TEST(StatsSpecial, NormalCdfMatchesTablesAndTheMillsRatioSeries) {
  EXPECT_EQ(normal_cdf(0.0), 0.5);
  // Phi(1) = 0.8413447460685429 and z_0.975 = 1.959963984540054 (tables).
  EXPECT_NEAR(normal_cdf(-1.0), 1.0 - 0.8413447460685429, 1e-16);
  EXPECT_NEAR(normal_cdf(1.959963984540054), 0.975, 1e-16);
  // Phi(-x) = phi(x) / x sum_k (-1)^k (2k - 1)!! / x^2k (the Mills ratio's asymptotic series;
  // at x = 10 its terms fall to ~1e-17 by k = 20). The rounding of z / sqrt 2 alone moves
  // erfc by ~z^2 1e-16 relative.
  EXPECT_NEAR(normal_cdf(-10.0), mills_tail(10.0), 2e-14 * mills_tail(10.0));
}

TEST(StatsSpecial, NormalQuantileInvertsTheTables) {
  // z_0.975 = 1.959963984540054, z_0.995 = 2.5758293035489004, z_0.9 = 1.2815515655446004.
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-15);
  EXPECT_NEAR(normal_quantile(0.025), -1.959963984540054, 1e-15);
  EXPECT_NEAR(normal_quantile(0.995), 2.5758293035489004, 1e-15);
  EXPECT_NEAR(normal_quantile(0.9), 1.2815515655446004, 1e-15);
  // Near 1/2, Phi(z) = 1/2 + z / sqrt(2 pi) + O(z^3); dp: about 1e-12, with 0.5 + dp exact.
  const double dp = (0.5 + 1e-12) - 0.5;
  EXPECT_NEAR(normal_quantile(0.5 + dp), dp * std::sqrt(2.0 * kPi), 1e-15);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
}

TEST(StatsSpecial, NormalQuantileFarInTheTail) {
  // Phi(-z) by the Mills ratio series at the returned z is the asked-for 1e-300, to what the
  // tail of erfc gives (~z^2 1e-16; d log Phi / dz = z there, so z itself is within 1e-14).
  const double z = -normal_quantile(1e-300);
  EXPECT_NEAR(mills_tail(z), 1e-300, 1e-12 * 1e-300);
}

TEST(StatsSpecial, NormalQuantileAtTheEndsAndOutside) {
  EXPECT_EQ(normal_quantile(0.0), -INFINITY);
  EXPECT_EQ(normal_quantile(1.0), INFINITY);
  EXPECT_TRUE(std::isnan(normal_quantile(-0.1)));
  EXPECT_TRUE(std::isnan(normal_quantile(1.1)));
  EXPECT_TRUE(std::isnan(normal_quantile(NAN)));
}

}  // namespace
}  // namespace skyweave::stats
