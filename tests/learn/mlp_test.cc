#include "common/learn/mlp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/learn/grad_check.h"

namespace skyweave::learn {
namespace {

using testing::numeric_gradient;
using testing::relative_error;
using MlpD = MlpT<double>;

Eigen::MatrixXd random_matrix(Rng& rng, int rows, int cols) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = rng.uniform(-1.0, 1.0);
  return m;
}

TEST(Mlp, XavierUniformWithinGlorotBoundsAndBiasesZero) {
  Rng rng(7);
  Mlp mlp({64, 32, 2}, Output::kTanh);
  mlp.init_xavier(rng);
  // r = sqrt(6 / (64 + 32)) = 0.25 for layer 0; sqrt(6 / 34) = 0.420084 for layer 1.
  const double r[2] = {0.25, std::sqrt(6.0 / 34.0)};
  for (int l = 0; l < 2; ++l) {
    const auto w = mlp.weight(l);
    EXPECT_LE(w.cwiseAbs().maxCoeff(), r[l]);
    EXPECT_GT(w.cwiseAbs().maxCoeff(), 0.95 * r[l]);  // the whole range is used
    EXPECT_EQ(mlp.bias(l).cwiseAbs().maxCoeff(), 0.0f);
  }
  // U(-r, r) has variance r^2 / 3 = 0.0208333 for layer 0 (2048 draws: within 10%).
  const auto w0 = mlp.weight(0);
  const double mean = w0.mean();
  const double var = (w0.array() - mean).square().mean();
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(var, 0.25 * 0.25 / 3.0, 0.1 * 0.25 * 0.25 / 3.0);
}

TEST(Mlp, ForwardOfAHandSetNetwork) {
  // W0 = [1 -1; 2 0.5], b0 = (0.5, -3), x = (2, 1): z0 = (1.5, 1.5), ReLU keeps both.
  // W1 = [1 -2], b1 = 0.25: z1 = 1.5 - 3 + 0.25 = -1.25; tanh(-1.25) = -0.848283639957513.
  MlpD mlp({2, 2, 1}, Output::kTanh);
  mlp.weight(0) << 1, -1, 2, 0.5;
  mlp.bias(0) << 0.5, -3;
  mlp.weight(1) << 1, -2;
  mlp.bias(1) << 0.25;
  auto ws = mlp.make_workspace(2);
  Eigen::MatrixXd x(2, 2);
  x << 2, 0,  // second sample (0, 0): z0 = (0.5, -3) -> (0.5, 0); z1 = 0.75
      1, 0;
  const auto& y = mlp.forward(x, ws);
  EXPECT_NEAR(y(0, 0), -0.848283639957513, 1e-15);
  EXPECT_NEAR(y(0, 1), std::tanh(0.75), 1e-15);
}

// L = sum(C .* y) for a fixed random C, so dL/dy = C.
void expect_gradients_match(const std::vector<int>& sizes, Output output) {
  Rng rng(11);
  MlpD mlp(sizes, output);
  mlp.init_xavier(rng);
  mlp.params() += 0.1 * random_matrix(rng, mlp.num_params(), 1);  // nonzero biases too
  const int batch = 5;
  Eigen::MatrixXd x = random_matrix(rng, sizes.front(), batch);
  const Eigen::MatrixXd c = random_matrix(rng, sizes.back(), batch);
  auto ws = mlp.make_workspace(batch);
  auto loss = [&] { return mlp.forward(x, ws).cwiseProduct(c).sum(); };

  loss();
  Eigen::VectorXd grad(mlp.num_params());
  mlp.backward(x, c, ws, grad.data(), InputRows{0, sizes.front()});
  const Eigen::MatrixXd input_grad = ws.input_grad;

  const Eigen::VectorXd numeric = numeric_gradient(mlp.params(), loss);
  EXPECT_LT(relative_error(grad, numeric), 1e-6);
  Eigen::VectorXd xv = x.reshaped();
  const Eigen::VectorXd numeric_x = numeric_gradient(xv, [&] {
    x = xv.reshaped(x.rows(), x.cols());
    return loss();
  });
  EXPECT_LT(relative_error(input_grad.reshaped(), numeric_x), 1e-6);
}

TEST(Mlp, GradientOfLinearTanhLayerMatchesFiniteDifferences) {
  expect_gradients_match({4, 3}, Output::kTanh);
}

TEST(Mlp, GradientOfLinearOutputLayerMatchesFiniteDifferences) {
  expect_gradients_match({4, 3}, Output::kLinear);
}

TEST(Mlp, GradientThroughLinearReluLayersMatchesFiniteDifferences) {
  expect_gradients_match({3, 6, 5, 2}, Output::kLinear);
  expect_gradients_match({3, 6, 5, 2}, Output::kTanh);
}

TEST(Mlp, InputGradientOfARowRangeEqualsThoseRowsOfTheFullOne) {
  Rng rng(3);
  MlpD mlp({6, 4, 1}, Output::kLinear);
  mlp.init_xavier(rng);
  const Eigen::MatrixXd x = random_matrix(rng, 6, 3);
  const Eigen::MatrixXd dy = random_matrix(rng, 1, 3);
  auto ws = mlp.make_workspace(3);
  mlp.forward(x, ws);
  mlp.backward(x, dy, ws, nullptr, InputRows{0, 6});
  const Eigen::MatrixXd full = ws.input_grad;
  mlp.backward(x, dy, ws, nullptr, InputRows{4, 2});
  EXPECT_EQ(ws.input_grad, full.middleRows(4, 2));
}

TEST(Mlp, FlopCountOfForwardAndBackward) {
  // {10, 64, 64, 2} at B = 256: forward (640 + 4096 + 128) * 256 = 1245184 multiply-adds;
  // backward with dW: the same again, plus dx of layers 1, 2 (4096 + 128) * 256 = 1081344.
  Mlp mlp({10, 64, 64, 2}, Output::kTanh);
  EXPECT_EQ(mlp.forward_macs(256), 1245184.0);
  EXPECT_EQ(mlp.backward_macs(256, true, 0), 1245184.0 + 1081344.0);
  EXPECT_EQ(mlp.backward_macs(256, false, 2), 1081344.0 + 64 * 2 * 256);
}

}  // namespace
}  // namespace skyweave::learn
