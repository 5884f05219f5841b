// The MADDPG update loop (eq. 15-18, see maddpg.h).
#include "common/learn/maddpg.h"

#include <stdexcept>
#include <string>

#include "common/learn/soft_update.h"

namespace skyweave::learn {
namespace {

std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> sizes{in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  return sizes;
}

}  // namespace

Maddpg::Maddpg(MaddpgConfig config, Rng& init_rng) : config_(std::move(config)) {
  const MaddpgConfig& c = config_;
  if (c.agents <= 0 || c.obs_dim <= 0 || c.act_dim <= 0 || c.batch <= 0) {
    throw std::invalid_argument("Maddpg: agents, obs_dim, act_dim and batch must be > 0 (got " +
                                std::to_string(c.agents) + ", " + std::to_string(c.obs_dim) + ", " +
                                std::to_string(c.act_dim) + ", " + std::to_string(c.batch) + ")");
  }
  for (int i = 0; i < c.agents; ++i) {
    Mlp actor(layer_sizes(c.obs_dim, c.actor_hidden, c.act_dim), Output::kTanh);
    Mlp critic(layer_sizes(c.critic_input_dim(), c.critic_hidden, 1), Output::kLinear);
    actor.init_xavier(init_rng);
    critic.init_xavier(init_rng);
    Adam actor_opt(actor.num_params(), AdamConfig{.lr = c.actor_lr});
    Adam critic_opt(critic.num_params(), AdamConfig{.lr = c.critic_lr});
    agents_.push_back(MaddpgAgent{actor, critic, actor, critic, actor_opt, critic_opt});
  }
  const MaddpgAgent& a0 = agents_.front();
  actor_ws_ = a0.actor.make_workspace(c.batch);
  critic_ws_ = a0.critic.make_workspace(c.batch);
  act_ws_ = a0.actor.make_workspace(1);
  actor_grad_.resize(a0.actor.num_params());
  critic_grad_.resize(a0.critic.num_params());
  critic_loss_.assign(c.agents, 0.0f);
  actor_loss_.assign(c.agents, 0.0f);
  resize_buffers(c.batch);
}

void Maddpg::resize_buffers(int batch) {
  const int cd = config_.critic_input_dim();
  critic_input_.resize(cd, batch);
  next_critic_input_.resize(cd, batch);
  policy_input_.resize(cd, batch);
  y_.resize(1, batch);
  scratch_.dq.resize(1, batch);
}

void Maddpg::update(const ReplayBatch& batch) {
  const int n = config_.agents, od = config_.obs_dim, ad = config_.act_dim;
  const int no = n * od;
  if (batch.obs.rows() != no || batch.act.rows() != n * ad || batch.reward.rows() != n) {
    throw std::invalid_argument("Maddpg::update: the batch's shape does not match the agents");
  }
  if (batch.size() != critic_input_.cols()) resize_buffers(batch.size());

  critic_input_.topRows(no) = batch.obs;
  critic_input_.bottomRows(n * ad) = batch.act;
  next_critic_input_.topRows(no) = batch.next_obs;
  // The target actions, once for all N TD targets.
  for (int j = 0; j < n; ++j) {
    next_critic_input_.middleRows(no + j * ad, ad) =
        agents_[j].target_actor.forward(batch.next_obs.middleRows(j * od, od), actor_ws_);
  }
  policy_input_ = critic_input_;

  const float gamma = static_cast<float>(config_.gamma);
  for (int i = 0; i < n; ++i) {
    MaddpgAgent& agent = agents_[i];
    // Eq. 17: critic TD step.
    const auto& q_next = agent.target_critic.forward(next_critic_input_, critic_ws_);
    td_target(batch.reward.row(i), batch.done, q_next, gamma, y_);
    critic_loss_[i] = critic_td_gradient(agent.critic, critic_input_, y_, critic_ws_, scratch_,
                                         critic_grad_.data());
    agent.critic_opt.step(agent.critic.params(), critic_grad_.data());
    // Eq. 18: actor step through the just-updated critic.
    const int row = no + i * ad;
    actor_loss_[i] =
        actor_gradient(agent.actor, agent.critic, batch.obs.middleRows(i * od, od), policy_input_,
                       row, actor_ws_, critic_ws_, scratch_, actor_grad_.data());
    agent.actor_opt.step(agent.actor.params(), actor_grad_.data());
    // The next agent's actor step sees agent i's replayed action again, as in MADDPG.
    policy_input_.middleRows(row, ad) = batch.act.middleRows(i * ad, ad);
  }
  for (MaddpgAgent& agent : agents_) {
    soft_update(agent.target_actor.params(), agent.actor.params(), config_.tau);
    soft_update(agent.target_critic.params(), agent.critic.params(), config_.tau);
  }
}

const Eigen::VectorXf& Maddpg::act(int i, const Eigen::Ref<const Eigen::VectorXf>& obs) {
  const Eigen::Map<const Eigen::MatrixXf> column(obs.data(), obs.size(), 1);
  action_ = agents_.at(i).actor.forward(column, act_ws_);
  return action_;
}

double Maddpg::update_flops() const {
  const MaddpgAgent& a = agents_.front();
  const int b = config_.batch;
  const double target_actors = config_.agents * a.actor.forward_macs(b);
  const double per_agent = a.target_critic.forward_macs(b)                      // Q'_i
                           + a.critic.forward_macs(b)                           // TD forward
                           + a.critic.backward_macs(b, true, 0)                 // dL/dw_i
                           + a.actor.forward_macs(b)                            // pi_i(o_i)
                           + a.critic.forward_macs(b)                           // Q_i(o, pi)
                           + a.critic.backward_macs(b, false, config_.act_dim)  // dQ/da_i
                           + a.actor.backward_macs(b, true, 0);                 // dJ/dtheta_i
  return 2.0 * (target_actors + config_.agents * per_agent);
}

}  // namespace skyweave::learn
