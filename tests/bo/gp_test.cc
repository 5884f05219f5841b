#include "common/bo/gp.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skyweave::bo {
namespace {

// X = {(0,0), (1,0)}, y = {1, -1}, ls = 1, s^2 = 1e-6.
// K + s^2 I = [[1 + s^2, k], [k, 1 + s^2]] with k = exp(-1/2) = 0.6065307,
// (K + s^2 I)^-1 = 1/det [[1 + s^2, -k], [-k, 1 + s^2]], det = (1 + s^2)^2 - k^2.
class GpTwoPoints : public ::testing::Test {
 protected:
  GpTwoPoints() : gp_(GpParams{1.0, kNoise}, x(), y()) {}
  static Points x() {
    Points p(2, 2);
    p << 0.0, 0.0, 1.0, 0.0;
    return p;
  }
  static Eigen::VectorXd y() { return Eigen::Vector2d(1.0, -1.0); }

  // mean = k*^T K^-1 y and var = 1 - k*^T K^-1 k*, the 2x2 inverse written out.
  static void closed_form(double k1, double k2, double* mean, double* var) {
    const double a = 1.0 + kNoise, k = std::exp(-0.5), det = a * a - k * k;
    const double inv11 = a / det, inv12 = -k / det;
    const double w1 = inv11 * 1.0 + inv12 * -1.0, w2 = inv12 * 1.0 + inv11 * -1.0;  // K^-1 y
    *mean = k1 * w1 + k2 * w2;
    const double u1 = inv11 * k1 + inv12 * k2, u2 = inv12 * k1 + inv11 * k2;  // K^-1 k*
    *var = 1.0 - (k1 * u1 + k2 * u2);
  }

  static constexpr double kNoise = 1e-6;
  GaussianProcess gp_;
};

TEST_F(GpTwoPoints, MeanAndVarianceAtZeroOneEqualClosedForm) {
  // x* = (0, 1): k* = (exp(-1/2), exp(-1)) = (k, k^2). With s^2 -> 0, K^-1 y = (1, -1)/(1 - k),
  // so mean = (k - k^2)/(1 - k) = k = 0.6065307; K^-1 k* = (k, 0), so var = 1 - k^2 = 0.6321206.
  double mean = 0.0, var = 0.0;
  closed_form(std::exp(-0.5), std::exp(-1.0), &mean, &var);
  const Prediction p = gp_.predict(Eigen::Vector2d(0.0, 1.0));
  EXPECT_NEAR(p.mean, mean, 1e-12);
  EXPECT_NEAR(p.var, var, 1e-12);
  EXPECT_NEAR(p.mean, 0.6065307, 1e-5);  // s^2 = 1e-6 moves these by about 1e-6
  EXPECT_NEAR(p.var, 0.6321206, 1e-5);
}

TEST_F(GpTwoPoints, MeanAndVarianceOffAxisEqualClosedForm) {
  // x* = (0.25, 0.5): |x* - x1|^2 = 0.3125, |x* - x2|^2 = 0.8125,
  // k* = (exp(-0.15625), exp(-0.40625)) = (0.8553453, 0.6661436);
  // K^-1 y = (1, -1)/(1 - k + s^2) = (2.541488, -2.541488), mean = 2.541488 * 0.1892017 = 0.480854;
  // K^-1 k* = 1/det ((1 + s^2) k1 - k k2, (1 + s^2) k2 - k k1) = (0.713959, 0.233105),
  // var = 1 - (0.8553453 * 0.713959 + 0.6661436 * 0.233105) = 1 - 0.765963 = 0.234037.
  double mean = 0.0, var = 0.0;
  closed_form(std::exp(-0.15625), std::exp(-0.40625), &mean, &var);
  const Prediction p = gp_.predict(Eigen::Vector2d(0.25, 0.5));
  EXPECT_NEAR(p.mean, mean, 1e-12);
  EXPECT_NEAR(p.var, var, 1e-12);
  EXPECT_NEAR(p.mean, 0.480854, 1e-6);
  EXPECT_NEAR(p.var, 0.234037, 1e-6);
}

TEST_F(GpTwoPoints, InterpolatesTrainingPointsWithTinyVariance) {
  const Prediction p = gp_.predict(Eigen::Vector2d(1.0, 0.0));
  EXPECT_NEAR(p.mean, -1.0, 1e-5);
  EXPECT_NEAR(p.var, 0.0, 1e-5);
  EXPECT_EQ(gp_.best_y(), 1.0);
}

TEST_F(GpTwoPoints, BatchEqualsSinglePoint) {
  Points q(3, 2);
  q << 0.0, 1.0, 0.25, 0.5, -2.0, 3.0;
  const auto batch = gp_.predict_batch(q);
  for (int i = 0; i < 3; ++i) {
    const Prediction p = gp_.predict(q.row(i).transpose());
    EXPECT_NEAR(batch.mean(i), p.mean, 1e-14);
    EXPECT_NEAR(batch.var(i), p.var, 1e-14);
  }
}

TEST(Gp, EmptyProcessIsThePrior) {
  const GaussianProcess gp;
  const Prediction p = gp.predict(Eigen::Vector2d(0.3, -0.2));
  EXPECT_EQ(p.mean, 0.0);
  EXPECT_EQ(p.var, 1.0);
}

TEST(Gp, LengthScaleEntersTheKernel) {
  // k((0,0), (1,0)) = exp(-1 / (2 * 0.5^2)) = exp(-2).
  const GaussianProcess gp(GpParams{0.5, 1e-6});
  EXPECT_NEAR(gp.kernel(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)), std::exp(-2.0), 1e-15);
}

}  // namespace
}  // namespace skyweave::bo
