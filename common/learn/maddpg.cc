// The MADDPG update loop (eq. 15-18, see maddpg.h). One update is 3 N tasks on the worker pool,
// claimed in this order: the N target actions a'_j; the N critic TD steps, each waiting for all
// target actions; the N actor steps with agent i's soft updates, each waiting for critic i.
// Splitting an agent into its critic and its actor step (about equal in cost) lets two threads
// share 3 agents evenly: c0 c2 a1 | c1 a0 a2.
#include "common/learn/maddpg.h"

#include <algorithm>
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

std::vector<int> MaddpgConfig::actor_sizes() const {
  return layer_sizes(obs_dim, actor_hidden, act_dim);
}
std::vector<int> MaddpgConfig::critic_sizes() const {
  return layer_sizes(critic_input_dim(), critic_hidden, 1);
}

Maddpg::Maddpg(MaddpgConfig config, Rng& init_rng) : config_(std::move(config)) {
  const MaddpgConfig& c = config_;
  if (c.threads < 1) {
    throw std::invalid_argument("Maddpg: threads must be >= 1 (got " + std::to_string(c.threads) +
                                ")");
  }
  if (c.agents <= 0 || c.obs_dim <= 0 || c.act_dim <= 0 || c.batch <= 0) {
    throw std::invalid_argument("Maddpg: agents, obs_dim, act_dim and batch must be > 0 (got " +
                                std::to_string(c.agents) + ", " + std::to_string(c.obs_dim) + ", " +
                                std::to_string(c.act_dim) + ", " + std::to_string(c.batch) + ")");
  }
  for (int i = 0; i < c.agents; ++i) {
    Mlp actor(c.actor_sizes(), Output::kTanh);
    Mlp critic(c.critic_sizes(), Output::kLinear);
    actor.init_xavier(init_rng);
    critic.init_xavier(init_rng);
    Adam actor_opt(actor.num_params(), AdamConfig{.lr = c.actor_lr});
    Adam critic_opt(critic.num_params(), AdamConfig{.lr = c.critic_lr});
    agents_.push_back(MaddpgAgent{actor, critic, actor, critic, actor_opt, critic_opt});
  }
  const MaddpgAgent& a0 = agents_.front();
  // One update has 3 N tasks (maddpg.cc, run_task): more workers would only spin.
  const int threads = std::min(c.threads, 3 * c.agents);
  if (threads > 1) Eigen::initParallel();
  workers_.resize(threads);
  for (Worker& w : workers_) {
    w.actor_ws = a0.actor.make_workspace(c.batch);
    w.critic_ws = a0.critic.make_workspace(c.batch);
    w.actor_grad.resize(a0.actor.num_params());
    w.critic_grad.resize(a0.critic.num_params());
  }
  pool_ = WorkerPool(threads);
  progress_ = Progress(c.agents);
  act_ws_ = a0.actor.make_workspace(1);
  critic_loss_.assign(c.agents, 0.0f);
  actor_loss_.assign(c.agents, 0.0f);
  resize_buffers(c.batch);
}

void Maddpg::resize_buffers(int batch) {
  const int cd = config_.critic_input_dim();
  critic_input_.resize(cd, batch);
  next_critic_input_.resize(cd, batch);
  for (Worker& w : workers_) {
    w.policy_input.resize(cd, batch);
    w.policy_input_update = 0;
    w.y.resize(1, batch);
    w.scratch.dq.resize(1, batch);
  }
}

void Maddpg::update(const ReplayBatch& batch) {
  const int n = config_.agents, od = config_.obs_dim, ad = config_.act_dim;
  const int no = n * od;
  if (batch.obs.rows() != no || batch.act.rows() != n * ad || batch.reward.rows() != n) {
    throw std::invalid_argument("Maddpg::update: the batch's shape does not match the agents");
  }
  if (batch.size() != critic_input_.cols()) resize_buffers(batch.size());

  ++updates_;
  critic_input_.topRows(no) = batch.obs;
  critic_input_.bottomRows(n * ad) = batch.act;
  next_critic_input_.topRows(no) = batch.next_obs;
  progress_.targets_done.store(0, std::memory_order_relaxed);
  for (int i = 0; i < n; ++i) progress_.critic_done[i].store(0, std::memory_order_relaxed);
  auto task = [&](int t, int worker) { run_task(batch, t, workers_[worker]); };
  pool_.run(3 * n, task);
}

void Maddpg::run_task(const ReplayBatch& batch, int task, Worker& w) {
  const int n = config_.agents, od = config_.obs_dim, ad = config_.act_dim;
  const int no = n * od;
  // Marks a task done on every way out, so that a throwing task cannot leave its dependents
  // waiting (the pool rethrows the exception).
  struct Done {
    std::atomic<std::uint32_t>& flag;
    std::uint32_t when;  // notify once the flag reaches this
    ~Done() {
      if (flag.fetch_add(1, std::memory_order_acq_rel) + 1 == when) flag.notify_all();
    }
  };
  if (task < n) {
    // The target action a'_j, once for all N TD targets.
    const int j = task;
    const Done done{progress_.targets_done, static_cast<std::uint32_t>(n)};
    next_critic_input_.middleRows(no + j * ad, ad) =
        agents_[j].target_actor.forward(batch.next_obs.middleRows(j * od, od), w.actor_ws);
    return;
  }
  if (task < 2 * n) {
    // Eq. 17: critic TD step.
    const int i = task - n;
    MaddpgAgent& agent = agents_[i];
    const Done done{progress_.critic_done[i], 1};
    wait_until(progress_.targets_done, static_cast<std::uint32_t>(n));
    const auto& q_next = agent.target_critic.forward(next_critic_input_, w.critic_ws);
    td_target(batch.reward.row(i), batch.done, q_next, static_cast<float>(config_.gamma), w.y);
    critic_loss_[i] = critic_td_gradient(agent.critic, critic_input_, w.y, w.critic_ws, w.scratch,
                                         w.critic_grad.data());
    agent.critic_opt.step(agent.critic.params(), w.critic_grad.data());
    return;
  }
  // Eq. 18: actor step through the just-updated critic, then the soft target updates.
  const int i = task - 2 * n;
  MaddpgAgent& agent = agents_[i];
  wait_until(progress_.critic_done[i], 1);
  if (w.policy_input_update != updates_) {
    w.policy_input = critic_input_;
    w.policy_input_update = updates_;
  }
  const int row = no + i * ad;
  actor_loss_[i] = actor_gradient(agent.actor, agent.critic, batch.obs.middleRows(i * od, od),
                                  w.policy_input, row, w.actor_ws, w.critic_ws, w.scratch,
                                  w.actor_grad.data(), static_cast<float>(config_.actor_reg));
  agent.actor_opt.step(agent.actor.params(), w.actor_grad.data());
  // The next actor step on this worker sees agent i's replayed action again, as in MADDPG.
  w.policy_input.middleRows(row, ad) = batch.act.middleRows(i * ad, ad);
  soft_update(agent.target_actor.params(), agent.actor.params(), config_.tau);
  soft_update(agent.target_critic.params(), agent.critic.params(), config_.tau);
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
