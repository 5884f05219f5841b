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

}  // namespace
}  // namespace skyweave::learn
