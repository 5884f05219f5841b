#include "common/stats/summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace skyweave::stats {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(StatsSummary, MeanAndVarianceOfOneToFive) {
  // mean 15 / 5 = 3; squared deviations 4 + 1 + 0 + 1 + 4 = 10 over n - 1 = 4: 2.5.
  const std::vector<double> x = {1, 2, 3, 4, 5};
  EXPECT_EQ(mean(x), 3.0);
  EXPECT_EQ(sample_variance(x), 2.5);
}

TEST(StatsSummary, VarianceSurvivesALargeOffset) {
  // 1e9 + {1, 2, 3}: deviations -1, 0, 1, variance 2 / 2 = 1. Sum of squares minus n mean^2 would
  // subtract numbers of 3e18, whose rounding (~500) swamps the answer.
  const std::vector<double> x = {1e9 + 1, 1e9 + 2, 1e9 + 3};
  EXPECT_EQ(sample_variance(x), 1.0);
  const std::vector<double> same = {0.1, 0.1, 0.1, 0.1};
  EXPECT_EQ(sample_variance(same), 0.0);
}

TEST(StatsSummary, IntervalOfOneToFive) {
  // s / sqrt(n) = sqrt(2.5 / 5) = sqrt(0.5); t_0.975,4 from the df = 4 closed form CDF
  // F = 1/2 + 3s/4 - s^3/4, s = t / sqrt(4 + t^2): s^3 - 3s + 0.95 * 2 = 0, with s = 2 cos(theta)
  // cos(3 theta) = -0.95, s = 2 cos((acos(-0.95) + 4 pi) / 3) = 0.81131, t = 2s / sqrt(1 - s^2)
  // = 2.7764451: half width = 2.7764451 * 0.7071068 = 1.9632432.
  const double s = 2.0 * std::cos((std::acos(-0.95) + 4.0 * kPi) / 3.0);
  const double t = 2.0 * s / std::sqrt(1.0 - s * s);
  const double half = t * std::sqrt(0.5);
  EXPECT_NEAR(half, 1.9632432, 1e-7);
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const Interval i = t_interval(x);
  EXPECT_EQ(i.n, 5);
  EXPECT_EQ(i.mean, 3.0);
  EXPECT_NEAR(i.half_width, half, 1e-12);
  EXPECT_NEAR(i.low, 3.0 - half, 1e-12);
  EXPECT_NEAR(i.high, 3.0 + half, 1e-12);
}

TEST(StatsSummary, IntervalOfTwoPointsIsCauchyWide) {
  // {0, 2}: mean 1, s^2 = (1 + 1) / 1 = 2, s / sqrt(2) = 1, df = 1 (Cauchy): t_p = tan(pi (p -
  // 1/2)).
  const std::vector<double> x = {0, 2};
  EXPECT_NEAR(t_interval(x).half_width, std::tan(0.475 * kPi), 1e-11);      // 12.7062047
  EXPECT_NEAR(t_interval(x, 0.9).half_width, std::tan(0.45 * kPi), 1e-12);  // 6.3137515
  EXPECT_NEAR(t_interval(x, 0.5).half_width, std::tan(0.25 * kPi), 1e-14);  // 1
}

TEST(StatsSummary, DegenerateSamplesAsDocumented) {
  const std::vector<double> none;
  const Interval empty = t_interval(none);
  EXPECT_EQ(empty.n, 0);
  EXPECT_TRUE(std::isnan(empty.mean) && std::isnan(empty.low) && std::isnan(empty.high) &&
              std::isnan(empty.half_width));
  EXPECT_TRUE(std::isnan(mean(none)));
  EXPECT_TRUE(std::isnan(sample_variance(none)));

  const std::vector<double> one = {4.5};
  const Interval single = t_interval(one);
  EXPECT_EQ(single.n, 1);
  EXPECT_EQ(single.mean, 4.5);
  EXPECT_EQ(single.low, 4.5);
  EXPECT_EQ(single.high, 4.5);
  EXPECT_TRUE(std::isnan(single.half_width));
  EXPECT_TRUE(std::isnan(sample_variance(one)));

  // n >= 2 equal values: a spread of 0 measured, not unknown.
  const std::vector<double> equal = {4.5, 4.5, 4.5};
  const Interval flat = t_interval(equal);
  EXPECT_EQ(flat.half_width, 0.0);
  EXPECT_EQ(flat.low, 4.5);
  EXPECT_EQ(flat.high, 4.5);

  const std::vector<double> x = {1, 2, 3};
  for (double confidence : {0.0, 1.0, -0.5, 1.5}) {
    const Interval bad = t_interval(x, confidence);
    EXPECT_EQ(bad.mean, 2.0) << confidence;
    EXPECT_TRUE(std::isnan(bad.half_width) && std::isnan(bad.low) && std::isnan(bad.high))
        << confidence;
  }
}

}  // namespace
}  // namespace skyweave::stats
