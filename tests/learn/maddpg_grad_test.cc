// Finite-difference checks (double) of the critic's TD gradient (eq. 17) and of the
// actor-through-critic policy gradient (eq. 18), on the functions the training loop calls.
#include "common/learn/maddpg_grad.h"

#include <gtest/gtest.h>

#include "tests/learn/grad_check.h"

namespace skyweave::learn {
namespace {

using testing::numeric_gradient;
using testing::relative_error;
using MlpD = MlpT<double>;

constexpr int kAgents = 2, kObs = 3, kAct = 2, kBatch = 6;
constexpr int kCriticIn = kAgents * (kObs + kAct);

Eigen::MatrixXd random_matrix(Rng& rng, int rows, int cols) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = rng.uniform(-1.0, 1.0);
  return m;
}

MlpD random_net(Rng& rng, std::vector<int> sizes, Output out) {
  MlpD net(std::move(sizes), out);
  net.init_xavier(rng);
  net.params() += 0.1 * random_matrix(rng, net.num_params(), 1);
  return net;
}

TEST(MaddpgGrad, CriticTdGradientMatchesFiniteDifferences) {
  Rng rng(5);
  const MlpD target_actor = random_net(rng, {kObs, 7, 7, kAct}, Output::kTanh);
  const MlpD target_critic = random_net(rng, {kCriticIn, 8, 8, 1}, Output::kLinear);
  MlpD critic = random_net(rng, {kCriticIn, 8, 8, 1}, Output::kLinear);
  const Eigen::MatrixXd input = random_matrix(rng, kCriticIn, kBatch);
  Eigen::MatrixXd next_input = random_matrix(rng, kCriticIn, kBatch);
  const Eigen::MatrixXd reward = random_matrix(rng, 1, kBatch);
  Eigen::MatrixXd done = Eigen::MatrixXd::Zero(1, kBatch);
  done(0, 2) = 1.0;  // one terminal transition: y = r there

  // y = r + 0.95 (1 - done) Q'(o', pi'(o'_1), pi'(o'_2)), constant in the critic's parameters.
  auto actor_ws = target_actor.make_workspace(kBatch);
  for (int j = 0; j < kAgents; ++j) {
    next_input.middleRows(kAgents * kObs + j * kAct, kAct) =
        target_actor.forward(next_input.middleRows(j * kObs, kObs), actor_ws);
  }
  auto critic_ws = critic.make_workspace(kBatch);
  Eigen::MatrixXd y(1, kBatch);
  td_target(reward, done, target_critic.forward(next_input, critic_ws), 0.95, y);
  EXPECT_EQ(y(0, 2), reward(0, 2));

  GradScratch<double> scratch;
  Eigen::VectorXd grad(critic.num_params());
  const double loss = critic_td_gradient(critic, input, y, critic_ws, scratch, grad.data());
  auto td_loss = [&] {
    MlpD::Workspace ws = critic.make_workspace(kBatch);
    return (y - critic.forward(input, ws)).squaredNorm() / kBatch;
  };
  EXPECT_NEAR(loss, td_loss(), 1e-15);
  EXPECT_LT(relative_error(grad, numeric_gradient(critic.params(), td_loss)), 1e-6);
}

TEST(MaddpgGrad, ActorThroughCriticGradientMatchesFiniteDifferences) {
  for (int agent = 0; agent < kAgents; ++agent) {
    Rng rng(9 + agent);
    MlpD actor = random_net(rng, {kObs, 7, 7, kAct}, Output::kTanh);
    const MlpD critic = random_net(rng, {kCriticIn, 8, 8, 1}, Output::kLinear);
    const Eigen::MatrixXd replayed = random_matrix(rng, kCriticIn, kBatch);  // [o; a]
    const Eigen::MatrixXd obs_i = replayed.middleRows(agent * kObs, kObs);
    const int row = kAgents * kObs + agent * kAct;

    Eigen::MatrixXd input = replayed;
    auto actor_ws = actor.make_workspace(kBatch);
    auto critic_ws = critic.make_workspace(kBatch);
    GradScratch<double> scratch;
    Eigen::VectorXd grad(actor.num_params());
    const double loss =
        actor_gradient(actor, critic, obs_i, input, row, actor_ws, critic_ws, scratch, grad.data());
    // Only agent i's action rows were replaced.
    EXPECT_EQ(input.topRows(row), replayed.topRows(row));
    EXPECT_EQ(input.bottomRows(kCriticIn - row - kAct),
              replayed.bottomRows(kCriticIn - row - kAct));

    // -J(theta_i) = -mean Q_i(o, a_1..pi_i(o_i)..a_N), evaluated from scratch.
    auto neg_j = [&] {
      MlpD::Workspace aws = actor.make_workspace(kBatch), cws = critic.make_workspace(kBatch);
      Eigen::MatrixXd x = replayed;
      x.middleRows(row, kAct) = actor.forward(obs_i, aws);
      return -critic.forward(x, cws).mean();
    };
    EXPECT_NEAR(loss, neg_j(), 1e-15);
    EXPECT_LT(relative_error(grad, numeric_gradient(actor.params(), neg_j)), 1e-6)
        << "agent " << agent;
  }
}

// Hand-worked: one agent, o = 0.5, an actor with no hidden layer, a = tanh(z), z = 2 o + 0 = 1,
// and a linear critic Q = 0.3 o + 1.0 a. With c = 0.1 and B = act_dim = 1:
//   L = -Q + c z^2 = -(0.15 + tanh 1) + 0.1 = -0.811594,
//   dL/dz = -(1 - tanh^2 1) + 2 c z = -0.419974 + 0.2 = -0.219974,
//   dL/dw = dL/dz o = -0.109987, dL/db = dL/dz = -0.219974 (without the penalty: -0.209987 and
//   -0.419974).
TEST(MaddpgGrad, ActorPreActivationPenaltyByHand) {
  MlpD actor({1, 1}, Output::kTanh);
  actor.params() << 2.0, 0.0;  // W, b
  MlpD critic({2, 1}, Output::kLinear);
  critic.params() << 0.3, 1.0, 0.0;  // W = (0.3 for o, 1.0 for a), b
  const Eigen::MatrixXd obs = Eigen::MatrixXd::Constant(1, 1, 0.5);
  auto actor_ws = actor.make_workspace(1);
  auto critic_ws = critic.make_workspace(1);
  GradScratch<double> scratch;
  Eigen::VectorXd grad(actor.num_params());
  const double t = 0.7615941559557649;  // tanh 1
  for (const double c : {0.0, 0.1}) {
    Eigen::MatrixXd input(2, 1);
    input << 0.5, 0.0;
    const double loss =
        actor_gradient(actor, critic, obs, input, 1, actor_ws, critic_ws, scratch, grad.data(), c);
    const double dz = -(1.0 - t * t) + 2.0 * c * 1.0;
    EXPECT_NEAR(loss, -(0.15 + t) + c, 1e-12) << c;
    EXPECT_NEAR(grad(0), dz * 0.5, 1e-12) << c;
    EXPECT_NEAR(grad(1), dz, 1e-12) << c;
  }
  EXPECT_NEAR(grad(0), -0.109987, 1e-6);
  EXPECT_NEAR(grad(1), -0.219974, 1e-6);
}

TEST(MaddpgGrad, ActorGradientWithPenaltyMatchesFiniteDifferences) {
  constexpr double kReg = 0.05;
  Rng rng(21);
  MlpD actor = random_net(rng, {kObs, 7, 7, kAct}, Output::kTanh);
  actor.params() *= 3.0;  // outputs near saturation, where the penalty matters
  const MlpD critic = random_net(rng, {kCriticIn, 8, 8, 1}, Output::kLinear);
  const Eigen::MatrixXd replayed = random_matrix(rng, kCriticIn, kBatch);
  const Eigen::MatrixXd obs_i = replayed.middleRows(0, kObs);
  const int row = kAgents * kObs;
  Eigen::MatrixXd input = replayed;
  auto actor_ws = actor.make_workspace(kBatch);
  auto critic_ws = critic.make_workspace(kBatch);
  GradScratch<double> scratch;
  Eigen::VectorXd grad(actor.num_params());
  const double loss = actor_gradient(actor, critic, obs_i, input, row, actor_ws, critic_ws, scratch,
                                     grad.data(), kReg);
  auto objective = [&] {
    MlpD::Workspace aws = actor.make_workspace(kBatch), cws = critic.make_workspace(kBatch);
    Eigen::MatrixXd x = replayed;
    x.middleRows(row, kAct) = actor.forward(obs_i, aws);
    // z from the same weights with a linear output.
    MlpD linear(actor.sizes(), Output::kLinear);
    linear.params() = actor.params();
    MlpD::Workspace lws = linear.make_workspace(kBatch);
    const Eigen::MatrixXd z = linear.forward(obs_i, lws);
    return -critic.forward(x, cws).mean() + kReg * z.squaredNorm() / (kBatch * kAct);
  };
  EXPECT_NEAR(loss, objective(), 1e-9);
  EXPECT_LT(relative_error(grad, numeric_gradient(actor.params(), objective)), 1e-6);
}

}  // namespace
}  // namespace skyweave::learn
