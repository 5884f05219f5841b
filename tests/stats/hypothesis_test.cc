#include "common/stats/hypothesis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tests/stats/t_density.h"

namespace skyweave::stats {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(StatsWelch, EqualSizesAndVariancesGiveTwoDf) {
  // a = {0, 2}: mean 1, s^2 = 2; b = {3, 5}: mean 4, s^2 = 2. se^2 = 2/2 + 2/2 = 2,
  // t = -3 / sqrt(2) = -2.1213203; df = 2^2 / (1^2 / 1 + 1^2 / 1) = 2. With the df = 2 CDF
  // F(t) = 1/2 + t / (2 sqrt(2 + t^2)): p = 2 F(-|t|) = 1 - |t| / sqrt(2 + t^2)
  // = 1 - sqrt(4.5 / 6.5) = 1 - 3 / sqrt(13) = 0.1679497.
  // Hedges: s_pooled^2 = (2 + 2) / 2 = 2, d = -3 / sqrt(2); m = 2, J = Gamma(1) / (1 Gamma(1/2))
  // = 1 / sqrt(pi): g = -3 / sqrt(2 pi) = -1.1968268.
  const std::vector<double> a = {0, 2}, b = {3, 5};
  const TestResult r = welch_t_test(a, b);
  EXPECT_NEAR(r.statistic, -3.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(r.df, 2.0, 1e-15);
  EXPECT_NEAR(r.p_value, 1.0 - 3.0 / std::sqrt(13.0), 1e-14);
  EXPECT_NEAR(r.effect_size, -3.0 / std::sqrt(2.0 * kPi), 1e-14);
  EXPECT_EQ(r.effect_name, "hedges_g");
}

TEST(StatsWelch, ZeroVarianceInOneSampleLeavesTheOthersDf) {
  // a = {0, 2}: mean 1, s^2 / n = 1; b = {5, 5, 5}: s^2 = 0. t = (1 - 5) / 1 = -4,
  // df = 1^2 / (1^2 / 1) = 1 (Cauchy): p = 2 (1/2 - atan(4) / pi) = 1 - 2 atan(4) / pi = 0.1559583.
  // Hedges: s_pooled^2 = (1 * 2 + 2 * 0) / 3 = 2/3, d = -4 / sqrt(2/3) = -4.8989795; m = 3,
  // J = Gamma(3/2) / (sqrt(3/2) Gamma(1)) = (sqrt(pi) / 2) / sqrt(3/2) = 0.7236012:
  // g = -4 sqrt(3/2) * sqrt(pi) / (2 sqrt(3/2)) = -2 sqrt(pi) = -3.5449077.
  const std::vector<double> a = {0, 2}, b = {5, 5, 5};
  const TestResult r = welch_t_test(a, b);
  EXPECT_NEAR(r.statistic, -4.0, 1e-15);
  EXPECT_NEAR(r.df, 1.0, 1e-15);
  EXPECT_NEAR(r.p_value, 1.0 - 2.0 * std::atan(4.0) / kPi, 1e-14);
  EXPECT_NEAR(r.effect_size, -2.0 * std::sqrt(kPi), 1e-13);
}

// P(|T_df| >= t) = 1 - 2 int_0^t f (t_density.h).
double two_sided_by_integration(double t, double df) {
  return 1.0 - 2.0 * testing::t_density_integral(t, df);
}

TEST(StatsWelch, UnequalSizesAndVariancesGiveAFractionalDf) {
  // a = {1, 2, 3, 4, 5}: mean 3, s^2 = 10/4 = 2.5, s^2/n = 1/2; b = {2, 4, 6}: mean 4,
  // s^2 = (4 + 0 + 4) / 2 = 4, s^2/n = 4/3. se^2 = 1/2 + 4/3 = 11/6, t = -1 / sqrt(11/6)
  // = -sqrt(6/11) = -0.7385489; df = (11/6)^2 / ((1/2)^2 / 4 + (4/3)^2 / 2)
  // = (121/36) / (1/16 + 8/9) = (121/36) (144/137) = 484/137 = 3.5328467.
  // Hedges: s_pooled^2 = (4 * 2.5 + 2 * 4) / 6 = 3, d = -1 / sqrt(3); m = 6,
  // J = Gamma(3) / (sqrt(3) Gamma(5/2)) = 2 / (sqrt(3) (3/4) sqrt(pi)) = 8 / (3 sqrt(3 pi)):
  // g = -8 / (9 sqrt(pi)) = -0.5015019.
  const std::vector<double> a = {1, 2, 3, 4, 5}, b = {2, 4, 6};
  const TestResult r = welch_t_test(a, b);
  const double t = std::sqrt(6.0 / 11.0), df = 484.0 / 137.0;
  EXPECT_NEAR(r.statistic, -t, 1e-15);
  EXPECT_NEAR(r.df, df, 1e-14);
  EXPECT_NEAR(r.effect_size, -8.0 / (9.0 * std::sqrt(kPi)), 1e-14);
  // p by integrating the density, and between the p of 3 and of 4 df (closed forms: df = 3
  // F(-t) = 1/2 - (theta + sin theta cos theta) / pi, theta = atan(t / sqrt 3); df = 4
  // F(-t) = 1/2 - 3s/4 + s^3/4, s = t / sqrt(4 + t^2)).
  EXPECT_NEAR(r.p_value, two_sided_by_integration(t, df), 1e-12);
  const double theta = std::atan(t / std::sqrt(3.0));
  const double p3 = 1.0 - 2.0 * (theta + std::sin(theta) * std::cos(theta)) / kPi;
  const double s = t / std::sqrt(4.0 + t * t);
  const double p4 = 1.0 - 1.5 * s + 0.5 * s * s * s;
  EXPECT_LT(r.p_value, p3);
  EXPECT_GT(r.p_value, p4);
  // Swapping the samples flips the signs only.
  const TestResult swapped = welch_t_test(b, a);
  EXPECT_NEAR(swapped.statistic, t, 1e-15);
  EXPECT_NEAR(swapped.effect_size, -r.effect_size, 1e-15);
  EXPECT_EQ(swapped.p_value, r.p_value);
  EXPECT_EQ(swapped.df, r.df);
}

TEST(StatsWelch, ConstantSamplesAsDocumented) {
  const std::vector<double> three_a = {3, 3}, three_b = {3, 3, 3}, one = {1, 1}, two = {2, 2, 2};
  const TestResult same = welch_t_test(three_a, three_b);
  EXPECT_EQ(same.statistic, 0.0);
  EXPECT_EQ(same.p_value, 1.0);
  EXPECT_EQ(same.effect_size, 0.0);
  EXPECT_TRUE(std::isnan(same.df));
  const TestResult lower = welch_t_test(one, two);
  EXPECT_EQ(lower.statistic, -INFINITY);
  EXPECT_EQ(lower.p_value, 0.0);
  EXPECT_EQ(lower.effect_size, -INFINITY);
  EXPECT_TRUE(std::isnan(lower.df));
  EXPECT_EQ(welch_t_test(two, one).effect_size, INFINITY);
}

TEST(StatsWelch, FewerThanTwoValuesGiveNaN) {
  const std::vector<double> one = {1}, none, two = {1, 2};
  for (const TestResult& r : {welch_t_test(one, two), welch_t_test(two, none)}) {
    EXPECT_TRUE(std::isnan(r.statistic) && std::isnan(r.df) && std::isnan(r.p_value) &&
                std::isnan(r.effect_size));
  }
}

TEST(StatsMannWhitney, SeparatedSamplesHaveTheSmallestExactP) {
  // U_a = #{a_i > b_j} = 0; of the C(6, 3) = 20 equally likely rank sets of a, one has U = 0
  // and one U = 9: p = 2 / 20 = 0.1. r = 2 * 0 / 9 - 1 = -1.
  const std::vector<double> a = {1, 2, 3}, b = {4, 5, 6};
  const TestResult r = mann_whitney_u(a, b);
  EXPECT_EQ(r.statistic, 0.0);
  EXPECT_NEAR(r.p_value, 0.1, 1e-15);
  EXPECT_EQ(r.effect_size, -1.0);
  EXPECT_EQ(r.effect_name, "rank_biserial");
  EXPECT_TRUE(std::isnan(r.df));
  const TestResult swapped = mann_whitney_u(b, a);
  EXPECT_EQ(swapped.statistic, 9.0);
  EXPECT_NEAR(swapped.p_value, 0.1, 1e-15);
  EXPECT_EQ(swapped.effect_size, 1.0);
}

TEST(StatsMannWhitney, InterleavedSamplesCountedByHand) {
  // a = {1, 3, 5}, b = {2, 4, 6}: U_a = 0 + 1 + 2 = 3. U of 3 against 3 counts the partitions of u
  // into at most 3 parts of at most 3: u = 0..9 -> 1, 1, 2, 3, 3, 3, 3, 2, 1, 1 (sum 20).
  // P(U <= 3) = 7/20, P(U >= 3) = 16/20: p = 2 * 7/20 = 0.7; r = 6/9 - 1 = -1/3.
  const std::vector<double> a = {5, 1, 3}, b = {6, 2, 4};
  const TestResult r = mann_whitney_u(a, b);
  EXPECT_EQ(r.statistic, 3.0);
  EXPECT_NEAR(r.p_value, 0.7, 1e-15);
  EXPECT_NEAR(r.effect_size, -1.0 / 3.0, 1e-15);
}

TEST(StatsMannWhitney, UnequalSizesCountedByHand) {
  // a = {1.5, 4.5}, b = {1, 2, 3, 4}: U_a = 1 + 4 = 5. U of 2 against 4: partitions of u into at
  // most 2 parts of at most 4: u = 0..8 -> 1, 1, 2, 2, 3, 2, 2, 1, 1 (sum 15 = C(6, 2)).
  // P(U >= 5) = (2 + 2 + 1 + 1) / 15 = 6/15, P(U <= 5) = 11/15: p = 12/15 = 0.8;
  // r = 2 * 5 / 8 - 1 = 0.25.
  const std::vector<double> a = {1.5, 4.5}, b = {1, 2, 3, 4};
  const TestResult r = mann_whitney_u(a, b);
  EXPECT_EQ(r.statistic, 5.0);
  EXPECT_NEAR(r.p_value, 0.8, 1e-15);
  EXPECT_EQ(r.effect_size, 0.25);
}

TEST(StatsMannWhitney, ExactUpToFortyValues) {
  // Separated samples: one rank set of C(n_a + n_b, n_a) at each extreme, p = 2 / C(...).
  std::vector<double> low, high;
  for (int i = 0; i < 20; ++i) low.push_back(i), high.push_back(100 + i);
  // C(40, 20) = 137846528820.
  EXPECT_NEAR(mann_whitney_u(high, low).p_value, 2.0 / 137846528820.0, 1e-25);
  // 5 against 15: C(20, 5) = 15504.
  const std::vector<double> five(high.begin(), high.begin() + 5),
      fifteen(low.begin(), low.begin() + 15);
  const TestResult r = mann_whitney_u(five, fifteen);
  EXPECT_EQ(r.statistic, 75.0);
  EXPECT_NEAR(r.p_value, 2.0 / 15504.0, 1e-18);
  EXPECT_EQ(r.effect_size, 1.0);
}

TEST(StatsMannWhitney, BeyondFortyValuesTheNormalApproximation) {
  // 21 values above 20: U_a = 420, mu = 420 / 2 = 210, sigma^2 = 420 * (41 + 1) / 12 = 1470 (no
  // ties), z = (|420 - 210| - 0.5) / sqrt(1470) = 209.5 / 38.340579 = 5.4642, p = 2 (1 - Phi(z))
  // = erfc(z / sqrt 2).
  std::vector<double> a, b;
  for (int i = 0; i < 21; ++i) a.push_back(100 + i);
  for (int i = 0; i < 20; ++i) b.push_back(i);
  const TestResult r = mann_whitney_u(a, b);
  EXPECT_EQ(r.statistic, 420.0);
  const double z = 209.5 / std::sqrt(1470.0);
  EXPECT_NEAR(r.p_value, std::erfc(z / std::sqrt(2.0)), 1e-20);
  EXPECT_EQ(r.effect_size, 1.0);
}

TEST(StatsMannWhitney, TiesTakeTheCorrectedNormalApproximation) {
  // a = {1, 2, 2, 3}, b = {2, 3, 3, 4}. Pooled and sorted: 1a 2a 2a 2b 3a 3b 3b 4b; midranks
  // 1 -> 1, the 2s -> (2 + 3 + 4) / 3 = 3, the 3s -> (5 + 6 + 7) / 3 = 6, 4 -> 8. R_a = 1 + 3 + 3
  // + 6 = 13, U_a = 13 - 4 * 5 / 2 = 3 (pairwise: 0 + 0.5 + 0.5 + 2). mu = 16 / 2 = 8; ties
  // 3^3 - 3 twice = 48, N = 8: sigma^2 = 16/12 (9 - 48 / 56) = (4/3)(57/7) = 76/7;
  // z = (|3 - 8| - 0.5) / sqrt(76/7) = 4.5 / 3.2950181 = 1.3656982, p = erfc(z / sqrt 2) =
  // 0.172034; r = 2 * 3 / 16 - 1 = -0.625.
  const std::vector<double> a = {1, 2, 2, 3}, b = {2, 3, 3, 4};
  const TestResult r = mann_whitney_u(a, b);
  EXPECT_EQ(r.statistic, 3.0);
  const double z = 4.5 / std::sqrt(76.0 / 7.0);
  EXPECT_NEAR(r.p_value, std::erfc(z / std::sqrt(2.0)), 1e-15);
  EXPECT_NEAR(r.p_value, 0.172034, 1e-6);
  EXPECT_EQ(r.effect_size, -0.625);
}

TEST(StatsMannWhitney, DegenerateSamplesAsDocumented) {
  // Every value the same: U = n_a n_b / 2 = 3, sigma = 0, p = 1, r = 0.
  const std::vector<double> twos = {2, 2}, more_twos = {2, 2, 2};
  const TestResult flat = mann_whitney_u(twos, more_twos);
  EXPECT_EQ(flat.statistic, 3.0);
  EXPECT_EQ(flat.p_value, 1.0);
  EXPECT_EQ(flat.effect_size, 0.0);
  // |U - mu| below the continuity correction: z = 0, p = 1. a = {1, 2}, b = {1, 2}: U = 2 = mu.
  const std::vector<double> a = {1, 2}, b = {2, 1};
  EXPECT_EQ(mann_whitney_u(a, b).p_value, 1.0);
  // One value against one: U = 1 of 1 rank set in 2, p = min(1, 2 * 1) = 1.
  const std::vector<double> one = {1}, other = {0};
  const TestResult single = mann_whitney_u(one, other);
  EXPECT_EQ(single.statistic, 1.0);
  EXPECT_EQ(single.p_value, 1.0);
  EXPECT_EQ(single.effect_size, 1.0);
  const std::vector<double> none;
  const TestResult empty = mann_whitney_u(none, one);
  EXPECT_TRUE(std::isnan(empty.statistic) && std::isnan(empty.p_value) &&
              std::isnan(empty.effect_size));
}

}  // namespace
}  // namespace skyweave::stats
