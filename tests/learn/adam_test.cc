#include "common/learn/adam.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/learn/soft_update.h"

namespace skyweave::learn {
namespace {

TEST(Adam, FirstStepOnAQuadraticIsLrTimesSignOfGradient) {
  // f(x) = (x - 3)^2 at x = 0: g = -6.
  // m = (1 - 0.9) g = -0.6, v = (1 - 0.999) g^2 = 0.036; mhat = -6, vhat = 36;
  // x1 = 0 - 1e-3 * (-6) / (6 + 1e-8) = 1e-3 * (1 - 1.6667e-9).
  AdamT<double> adam(1, AdamConfig{.lr = 1e-3});
  Eigen::VectorXd x(1), g(1);
  x << 0.0;
  g << 2 * (x[0] - 3);
  adam.step(x, g);
  EXPECT_EQ(adam.t(), 1u);
  EXPECT_NEAR(adam.m()[0], -0.6, 1e-15);
  EXPECT_NEAR(adam.v()[0], 0.036, 1e-15);
  EXPECT_NEAR(x[0], 1e-3 * 6.0 / (6.0 + 1e-8), 1e-18);
}

TEST(Adam, SecondStepFollowsTheBiasCorrectedMoments) {
  // After step 1, x1 = 6e-3 / (6 + 1e-8); g2 = 2 (x1 - 3).
  // m2 = 0.9 (-0.6) + 0.1 g2, v2 = 0.999 (0.036) + 0.001 g2^2,
  // x2 = x1 - 1e-3 (m2 / 0.19) / (sqrt(v2 / 0.001999) + 1e-8).
  AdamT<double> adam(1, AdamConfig{.lr = 1e-3});
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1), g(1);
  for (int k = 0; k < 2; ++k) {
    g << 2 * (x[0] - 3);
    adam.step(x, g);
  }
  const double x1 = 6e-3 / (6 + 1e-8), g2 = 2 * (x1 - 3);
  const double m2 = 0.9 * -0.6 + 0.1 * g2, v2 = 0.999 * 0.036 + 0.001 * g2 * g2;
  EXPECT_NEAR(x[0], x1 - 1e-3 * (m2 / 0.19) / (std::sqrt(v2 / (1 - 0.999 * 0.999)) + 1e-8), 1e-17);
}

TEST(Adam, FloatOptimizerConvergesOnAQuadratic) {
  Adam adam(2, AdamConfig{.lr = 0.05});
  Eigen::VectorXf x(2), target(2);
  x << 0, 0;
  target << 3, -1;
  for (int k = 0; k < 2000; ++k) adam.step(x, Eigen::VectorXf(2 * (x - target)));
  EXPECT_NEAR(x[0], 3.0f, 1e-3);
  EXPECT_NEAR(x[1], -1.0f, 1e-3);
}

TEST(LearnSoftUpdate, MovesTargetByTauTowardsOnline) {
  // 0.01 * 1 + 0.99 * 0 = 0.01; 0.01 * 20 + 0.99 * 10 = 10.1; tau = 1 copies.
  Eigen::VectorXd target(2), online(2);
  target << 0, 10;
  online << 1, 20;
  soft_update(target, online, 0.01);
  EXPECT_NEAR(target[0], 0.01, 1e-15);
  EXPECT_NEAR(target[1], 10.1, 1e-14);
  soft_update(target, online, 1.0);
  EXPECT_EQ(target, online);
}

}  // namespace
}  // namespace skyweave::learn
