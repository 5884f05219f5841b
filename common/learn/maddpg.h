// Centralized MADDPG (Lowe et al. 2017; paper section IV-B, eq. 15-18; docs/learning.md):
// per agent i an actor pi_i(o_i) -> a_i (tanh) and a critic Q_i(o_1..o_N, a_1..a_N) (linear),
// their target copies, and Adam for each. One update(batch) is, for every agent, one critic TD
// step (eq. 17) and one actor step (eq. 18), then soft updates of all targets.
//
// Config keys (learn.*; defaults docs/model.md): actor_lr 1e-3, critic_lr 1e-4, gamma 0.95,
// tau 0.01, batch 256, actor_hidden / critic_hidden {64, 64}, replay_capacity 1e6,
// warmup (0 = batch), noise_sigma 0.1, epsilon 0.1, actor_reg 0.
//
// Efficiency (the update is the BS's hot loop): the target actions a'_j = pi'_j(o'_j) are computed
// once per update and shared by all N critics' TD targets; the joint critic inputs are built once
// and only agent i's action rows are swapped for the actor step; all buffers are members sized at
// construction, so an update with the configured batch size allocates nothing.
//
// Threads (learn.threads): after the shared target actions, agent i's critic step, actor step and
// soft updates touch only agent i's networks, so they run on a pool of `threads` workers, each
// with workspaces of its own. Every agent's arithmetic is the same whichever worker runs it and
// nothing is reduced across threads: the result is bit-identical for any thread count.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/learn/adam.h"
#include "common/learn/maddpg_grad.h"
#include "common/learn/mlp.h"
#include "common/learn/replay.h"
#include "common/learn/worker_pool.h"
#include "common/util/rng.h"

namespace skyweave::learn {

struct MaddpgConfig {
  int agents = 3;
  int obs_dim = 13;  // 9 + 2 (N - 1), docs/learning.md
  int act_dim = 2;
  std::vector<int> actor_hidden{64, 64};
  std::vector<int> critic_hidden{64, 64};
  double actor_lr = 1e-3;
  double critic_lr = 1e-4;
  double gamma = 0.95;
  double tau = 0.01;
  int batch = 256;
  std::size_t replay_capacity = 1'000'000;
  std::size_t warmup = 0;  // transitions before the first update; 0 means `batch`
  double noise_sigma = 0.1;
  double epsilon = 0.1;
  // Weight c of the actor's pre-activation penalty c mean z^2 (maddpg_grad.h); 0 = none.
  double actor_reg = 0.0;
  // Worker threads of update(), the caller included (learn.threads); 1 = the calling thread only.
  // More threads than 3 x agents (the tasks of one update) have nothing to do.
  int threads = 1;

  std::size_t warmup_transitions() const { return warmup > 0 ? warmup : std::size_t(batch); }
  int critic_input_dim() const { return agents * (obs_dim + act_dim); }
  // Layer widths {in, hidden..., out} of an actor and of a critic.
  std::vector<int> actor_sizes() const;
  std::vector<int> critic_sizes() const;
  ReplayShape replay_shape() const { return {agents, obs_dim, act_dim}; }
};

struct MaddpgAgent {
  Mlp actor;
  Mlp critic;
  Mlp target_actor;
  Mlp target_critic;
  Adam actor_opt;
  Adam critic_opt;
};

class Maddpg {
 public:
  // Xavier-initializes, per agent in order, the actor then the critic from init_rng; the targets
  // start as copies.
  Maddpg(MaddpgConfig config, Rng& init_rng);

  void update(const ReplayBatch& batch);

  // Batch-1 actor inference pi_i(o_i), noise-free. The result stays valid until the next act().
  const Eigen::VectorXf& act(int i, const Eigen::Ref<const Eigen::VectorXf>& obs);

  // Floating-point operations of one update(): 2 x the multiply-adds of every matrix product in
  // its forward and backward passes (bias adds and activations not counted).
  double update_flops() const;

  const MaddpgConfig& config() const { return config_; }
  int agents() const { return config_.agents; }
  MaddpgAgent& agent(int i) { return agents_[i]; }
  const MaddpgAgent& agent(int i) const { return agents_[i]; }
  // Losses of the last update, per agent: TD loss (eq. 17) and -mean Q (eq. 18).
  const std::vector<float>& critic_loss() const { return critic_loss_; }
  const std::vector<float>& actor_loss() const { return actor_loss_; }

 private:
  // The scratch of one worker thread, sized for config_.batch; reused by the agents it runs.
  struct Worker {
    Mlp::Workspace actor_ws;
    Mlp::Workspace critic_ws;
    GradScratch<float> scratch;
    Eigen::MatrixXf policy_input;  // [o; a] with agent i's rows replaced by pi_i(o_i)
    Eigen::MatrixXf y;             // 1 x B TD targets
    Eigen::VectorXf actor_grad;
    Eigen::VectorXf critic_grad;
    std::uint64_t policy_input_update = 0;  // the update whose [o; a] policy_input holds
  };
  // Completion flags of one update's tasks, for the tasks that depend on them. Copying makes
  // fresh flags: they only mean something during an update.
  struct Progress {
    explicit Progress(int agents = 0)
        : agents(agents), critic_done(std::make_unique<std::atomic<std::uint32_t>[]>(agents)) {}
    Progress(const Progress& other) : Progress(other.agents) {}
    Progress& operator=(const Progress& other) {
      if (this != &other) *this = Progress(other.agents);
      return *this;
    }
    Progress(Progress&& other) noexcept
        : agents(other.agents), critic_done(std::move(other.critic_done)) {}
    Progress& operator=(Progress&& other) noexcept {
      agents = other.agents;
      critic_done = std::move(other.critic_done);
      return *this;
    }

    int agents;
    std::atomic<std::uint32_t> targets_done{0};                 // target actions written
    std::unique_ptr<std::atomic<std::uint32_t>[]> critic_done;  // 1 once critic i stepped
  };

  void resize_buffers(int batch);
  void run_task(const ReplayBatch& batch, int task, Worker& worker);

  MaddpgConfig config_;
  std::vector<MaddpgAgent> agents_;
  std::vector<Worker> workers_;  // one per thread of pool_
  WorkerPool pool_;
  Progress progress_;
  std::uint64_t updates_ = 0;
  Mlp::Workspace act_ws_;
  Eigen::MatrixXf critic_input_;       // [o; a] from the batch
  Eigen::MatrixXf next_critic_input_;  // [o'; a'], a'_j = pi'_j(o'_j)
  Eigen::VectorXf action_;
  std::vector<float> critic_loss_;
  std::vector<float> actor_loss_;
};

}  // namespace skyweave::learn
