#include "common/protocol/learning.h"

#include <algorithm>

#include "common/model/observation.h"

namespace skyweave {

int action_dim(const Config& c) {
  return c.learn.algo == Algo::kJoint ? 2 + c.scenario.uavs.count + 1 : 2;
}

bool uavs_arbitrate(const Config& c) { return c.learn.algo == Algo::kBoMaddpg; }

learn::MaddpgConfig maddpg_config(const Config& c) {
  learn::MaddpgConfig m;
  m.agents = c.scenario.uavs.count;
  m.obs_dim = observation_dim(m.agents);
  m.act_dim = action_dim(c);
  m.actor_hidden = c.learn.actor_hidden;
  m.critic_hidden = c.learn.critic_hidden;
  m.actor_lr = c.learn.actor_lr;
  m.critic_lr = c.learn.critic_lr;
  m.gamma = c.learn.gamma;
  m.tau = c.learn.tau;
  m.batch = c.learn.batch;
  m.replay_capacity = static_cast<std::size_t>(c.learn.replay_capacity);
  m.warmup = static_cast<std::size_t>(c.learn.warmup);
  m.noise_sigma = c.learn.noise_sigma;
  m.epsilon = c.learn.epsilon;
  m.actor_reg = c.learn.actor_reg;
  m.threads = c.learn.threads;
  return m;
}

bo::BoSettings bo_settings(const Config& c) {
  bo::BoSettings b;
  b.window = c.bo.window;
  b.gp.length_scale = c.bo.length_scale;
  b.gp.noise = c.bo.noise;
  b.optimizer.algorithm = c.bo.optimizer;
  b.optimizer.max_evaluations = c.bo.max_evaluations;
  b.optimizer.random_starts = c.bo.random_starts;
  b.optimizer.xtol = c.bo.xtol;
  b.optimizer.xi = c.bo.xi;
  return b;
}

int joint_hop(std::span<const float> action, int self) {
  int best = -1;
  for (int node = 0; 2 + node < static_cast<int>(action.size()); ++node) {
    if (node == self) continue;
    if (best < 0 || action[2 + node] > action[2 + best]) best = node;
  }
  return std::max(best, 0);
}

}  // namespace skyweave
