#include "common/stats/student_t.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/stats/t_density.h"

namespace skyweave::stats {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kZ975 = 1.959963984540054;  // the normal quantile of 0.975 (tables)

// Closed-form CDFs, each the integral of the density from 0 plus 1/2:
// df = 1, Cauchy: f = 1 / (pi (1 + t^2)), F = 1/2 + atan(t) / pi.
double cdf_df1(double t) { return 0.5 + std::atan(t) / kPi; }
// df = 2: f = (2 + t^2)^(-3/2), F = 1/2 + t / (2 sqrt(2 + t^2)).
double cdf_df2(double t) { return 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)); }
// df = 3: f = 2 / (pi sqrt 3) (1 + t^2/3)^-2; with t = sqrt(3) tan(theta), dt = sqrt(3) sec^2,
// (1 + tan^2)^-2 = cos^4: F = 1/2 + (2 / pi) int cos^2 = 1/2 + (theta + sin theta cos theta) / pi.
double cdf_df3(double t) {
  const double theta = std::atan(t / std::sqrt(3.0));
  return 0.5 + (theta + std::sin(theta) * std::cos(theta)) / kPi;
}
// df = 4: f = (3/8) (1 + t^2/4)^(-5/2) = 12 (4 + t^2)^(-5/2). With s = t / sqrt(4 + t^2),
// ds/dt = 4 (4 + t^2)^(-3/2) and 1 - s^2 = 4 / (4 + t^2), so
// d/dt (3s/4 - s^3/4) = (3/4)(1 - s^2) ds/dt = 12 (4 + t^2)^(-5/2) = f: F = 1/2 + 3s/4 - s^3/4.
double cdf_df4(double t) {
  const double s = t / std::sqrt(4.0 + t * t);
  return 0.5 + 0.75 * s - 0.25 * s * s * s;
}

// P(T <= t) for t >= 0 by integrating the density (t_density.h).
double cdf_by_integration(double t, double df) { return 0.5 + testing::t_density_integral(t, df); }

TEST(StatsStudentT, CdfOfOneToFourDfIsTheClosedForm) {
  for (double t : {-40.0, -5.0, -2.0, -0.3, 0.0, 0.3, 1.0, 2.5, 12.0}) {
    EXPECT_NEAR(student_t_cdf(t, 1.0), cdf_df1(t), 1e-15) << t;
    EXPECT_NEAR(student_t_cdf(t, 2.0), cdf_df2(t), 1e-15) << t;
    EXPECT_NEAR(student_t_cdf(t, 3.0), cdf_df3(t), 1e-15) << t;
    EXPECT_NEAR(student_t_cdf(t, 4.0), cdf_df4(t), 1e-15) << t;
  }
}

TEST(StatsStudentT, CdfKeepsTheLowerTailRelativelyAccurate) {
  // Cauchy: F(-t) = 1/2 - atan(t) / pi = atan(1/t) / pi, with no cancellation.
  for (double t : {30.0, 1e4, 1e8}) {
    const double tail = std::atan(1.0 / t) / kPi;
    EXPECT_NEAR(student_t_cdf(-t, 1.0), tail, 1e-13 * tail) << t;
  }
  // df = 2, R = sqrt(2 + t^2): F(-t) = 1/2 - t / (2R) = (R - t) / (2R), and R - t = 2 / (R + t)
  // (as R^2 - t^2 = 2): F(-t) = 1 / (R (R + t)).
  for (double t : {10.0, 1e3, 1e6}) {
    const double root = std::sqrt(2.0 + t * t);
    const double tail = 1.0 / (root * (root + t));
    EXPECT_NEAR(student_t_cdf(-t, 2.0), tail, 1e-13 * tail) << t;
  }
}

TEST(StatsStudentT, CdfOfFractionalDfMatchesTheIntegratedDensity) {
  for (double df : {0.7, 3.5328467153284673, 9.25, 17.6}) {
    for (double t : {0.2, 0.738, 2.0, 4.5}) {
      const double integrated = cdf_by_integration(t, df);
      EXPECT_NEAR(student_t_cdf(t, df), integrated, 1e-12) << "df " << df << " t " << t;
      EXPECT_NEAR(student_t_cdf(-t, df), 1.0 - integrated, 1e-12) << "df " << df << " t " << t;
    }
  }
}

TEST(StatsStudentT, CdfOfLargeDfApproachesTheNormal) {
  // The density: (1 + t^2/df)^(-(df + 1)/2) = e^(-t^2/2) (1 + (t^4 - 2t^2) / (4 df) + O(df^-2))
  // and Gamma((df + 1)/2) / (sqrt(df pi) Gamma(df/2)) = (1 - 1/(4 df) + O(df^-2)) / sqrt(2 pi),
  // so f = phi(t) (1 + (t^4 - 2t^2 - 1) / (4 df)). As d/dt [-phi(t) (t^3 + t)]
  // = phi(t) (t^4 - 2t^2 - 1): F_df(t) = Phi(t) - phi(t) (t^3 + t) / (4 df) + O(df^-2), the
  // df^-2 term ~1e-15 at df = 1e7.
  const double df = 1e7;
  for (double t : {-3.0, -1.96, -0.5, 0.5, 1.96}) {
    const double phi = std::exp(-0.5 * t * t) / std::sqrt(2.0 * kPi);
    const double normal = 0.5 * std::erfc(-t / std::sqrt(2.0));
    EXPECT_NEAR(student_t_cdf(t, df), normal - phi * (t * t * t + t) / (4.0 * df), 1e-14) << t;
  }
  EXPECT_NEAR(student_t_cdf(1.5, INFINITY), 0.5 * std::erfc(-1.5 / std::sqrt(2.0)), 1e-16);
}

TEST(StatsStudentT, QuantileOfOneTwoAndFourDfIsTheClosedForm) {
  for (double p : {0.005, 0.025, 0.1, 0.3, 0.6, 0.9, 0.975, 0.995}) {
    // df = 1: t = tan(pi (p - 1/2)).
    const double t1 = std::tan(kPi * (p - 0.5));
    EXPECT_NEAR(student_t_quantile(p, 1.0), t1, 1e-12 * std::max(1.0, std::abs(t1))) << p;
    // df = 2: w = 2p - 1 = t / sqrt(2 + t^2), so t^2 (1 - w^2) = 2 w^2: t = w sqrt(2 / (1 - w^2)).
    const double w = 2.0 * p - 1.0;
    const double t2 = w * std::sqrt(2.0 / (1.0 - w * w));
    EXPECT_NEAR(student_t_quantile(p, 2.0), t2, 1e-12 * std::max(1.0, std::abs(t2))) << p;
    // df = 4: 3s/4 - s^3/4 = w/2, i.e. s^3 - 3s + 2w = 0; s = 2 cos(theta) turns it into
    // 2 cos(3 theta) = -2w, and the root in (-1, 1) is theta = (acos(-w) + 4 pi) / 3; then
    // t = 2s / sqrt(1 - s^2) (from s = t / sqrt(4 + t^2)).
    const double s = 2.0 * std::cos((std::acos(-w) + 4.0 * kPi) / 3.0);
    const double t4 = 2.0 * s / std::sqrt(1.0 - s * s);
    EXPECT_NEAR(student_t_quantile(p, 4.0), t4, 1e-12 * std::max(1.0, std::abs(t4))) << p;
  }
  // Far in the tail, in forms without cancellation: tan(pi (p - 1/2)) = -1 / tan(pi p), and
  // 1 - w^2 = 4 p (1 - p), so t = (2p - 1) / sqrt(2 p (1 - p)).
  for (double p : {1e-9, 1e-30}) {
    const double t1 = -1.0 / std::tan(kPi * p);
    EXPECT_NEAR(student_t_quantile(p, 1.0), t1, 1e-12 * std::abs(t1)) << p;
    const double t2 = (2.0 * p - 1.0) / std::sqrt(2.0 * p * (1.0 - p));
    EXPECT_NEAR(student_t_quantile(p, 2.0), t2, 1e-12 * std::abs(t2)) << p;
  }
  // The table values: tan(0.475 pi) = 12.7062047, 0.95 sqrt(2 / 0.0975) = 4.30265273,
  // t_0.975,4 = 2.7764451.
  EXPECT_NEAR(student_t_quantile(0.975, 1.0), 12.7062047, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 2.0), 4.30265273, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 4.0), 2.7764451, 1e-7);
}

TEST(StatsStudentT, QuantileOfThreeDfSolvesTheClosedFormCdf) {
  for (double p : {1e-6, 0.025, 0.4, 0.975, 0.999}) {
    EXPECT_NEAR(cdf_df3(student_t_quantile(p, 3.0)), p, 1e-14) << p;
  }
}

TEST(StatsStudentT, QuantileOfFractionalDfInvertsTheCdf) {
  for (double df : {0.5, 1.5, 3.7, 9.25, 17.6, 250.0}) {
    for (double p : {1e-8, 0.01, 0.025, 0.2, 0.5, 0.8, 0.975, 0.999}) {
      const double t = student_t_quantile(p, df);
      EXPECT_NEAR(student_t_cdf(t, df), p, 1e-14 * std::min(1.0, 100.0 * p)) << df << " " << p;
    }
  }
  // Heavier tails for fewer df: the 0.975 quantile of df 3.7 lies between those of 3 and 4.
  EXPECT_GT(student_t_quantile(0.975, 3.7), student_t_quantile(0.975, 4.0));
  EXPECT_LT(student_t_quantile(0.975, 3.7), student_t_quantile(0.975, 3.0));
}

TEST(StatsStudentT, QuantileOfLargeDfFollowsTheCornishFisherSeries) {
  // t_p = z + g1/df + g2/df^2 + g3/df^3 + ... (Fisher 1925), g1 = (z^3 + z) / 4,
  // g2 = (5z^5 + 16z^3 + 3z) / 96, g3 = (3z^7 + 19z^5 + 17z^3 - 15z) / 384; the df^-4 term is
  // below 2e-16 from df = 1e4.
  const double z = kZ975;
  const double g1 = (std::pow(z, 3) + z) / 4.0;
  const double g2 = (5.0 * std::pow(z, 5) + 16.0 * std::pow(z, 3) + 3.0 * z) / 96.0;
  const double g3 =
      (3.0 * std::pow(z, 7) + 19.0 * std::pow(z, 5) + 17.0 * std::pow(z, 3) - 15.0 * z) / 384.0;
  for (double df : {1e4, 1e6, 1e8, 1e11}) {
    const double series = z + g1 / df + g2 / (df * df) + g3 / (df * df * df);
    EXPECT_NEAR(student_t_quantile(0.975, df), series, 1e-13) << df;
  }
  EXPECT_NEAR(student_t_quantile(0.975, INFINITY), z, 1e-15);
}

TEST(StatsStudentT, EdgesAndDomain) {
  EXPECT_EQ(student_t_cdf(0.0, 3.3), 0.5);
  EXPECT_EQ(student_t_cdf(-INFINITY, 3.3), 0.0);
  EXPECT_EQ(student_t_cdf(INFINITY, 3.3), 1.0);
  EXPECT_EQ(student_t_quantile(0.5, 3.3), 0.0);
  EXPECT_EQ(student_t_quantile(0.0, 3.3), -INFINITY);
  EXPECT_EQ(student_t_quantile(1.0, 3.3), INFINITY);
  EXPECT_TRUE(std::isnan(student_t_cdf(1.0, 0.0)));
  EXPECT_TRUE(std::isnan(student_t_cdf(1.0, -2.0)));
  EXPECT_TRUE(std::isnan(student_t_cdf(NAN, 2.0)));
  EXPECT_TRUE(std::isnan(student_t_cdf(1.0, NAN)));
  EXPECT_TRUE(std::isnan(student_t_quantile(0.9, 0.0)));
  EXPECT_TRUE(std::isnan(student_t_quantile(1.2, 2.0)));
  EXPECT_TRUE(std::isnan(student_t_quantile(NAN, 2.0)));
}

}  // namespace
}  // namespace skyweave::stats
