// learn.threads: the MADDPG update spread over worker threads must give exactly the numbers of
// the serial update (maddpg.h), and the pool under it must run every task once (worker_pool.h).
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "common/learn/maddpg.h"
#include "common/learn/replay.h"
#include "common/learn/worker_pool.h"
#include "common/util/rng.h"

namespace skyweave::learn {
namespace {

bool same_bits(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

MaddpgConfig small_config(int agents, int threads) {
  MaddpgConfig c;
  c.agents = agents;
  c.obs_dim = 9 + 2 * (agents - 1);
  c.actor_hidden = c.critic_hidden = {32, 32};
  c.batch = 64;
  c.threads = threads;
  return c;
}

// Random transitions; one in 20 terminal, so the (1 - done) factor of eq. 17 is exercised.
ReplayBuffer random_replay(const MaddpgConfig& c, Rng& rng) {
  ReplayBuffer replay(c.replay_shape(), 512);
  const int no = c.agents * c.obs_dim, na = c.agents * c.act_dim;
  Eigen::VectorXf o(no), a(na), r(c.agents), o2(no);
  for (int t = 0; t < 512; ++t) {
    for (Eigen::VectorXf* v : {&o, &a, &r, &o2}) {
      for (Eigen::Index k = 0; k < v->size(); ++k) (*v)[k] = static_cast<float>(rng.uniform(-1, 1));
    }
    replay.add(o, a, r, o2, t % 20 == 19);
  }
  return replay;
}

void expect_same_state(const Maddpg& x, const Maddpg& y, int threads) {
  for (int i = 0; i < x.agents(); ++i) {
    const MaddpgAgent &a = x.agent(i), &b = y.agent(i);
    EXPECT_TRUE(same_bits(a.actor.params(), b.actor.params()))
        << threads << " threads, agent " << i;
    EXPECT_TRUE(same_bits(a.critic.params(), b.critic.params())) << threads << " threads, " << i;
    EXPECT_TRUE(same_bits(a.target_actor.params(), b.target_actor.params())) << threads;
    EXPECT_TRUE(same_bits(a.target_critic.params(), b.target_critic.params())) << threads;
    EXPECT_TRUE(same_bits(a.actor_opt.m(), b.actor_opt.m())) << threads;
    EXPECT_TRUE(same_bits(a.critic_opt.v(), b.critic_opt.v())) << threads;
    EXPECT_EQ(x.critic_loss()[i], y.critic_loss()[i]) << threads;
    EXPECT_EQ(x.actor_loss()[i], y.actor_loss()[i]) << threads;
  }
}

TEST(MaddpgThreads, TwoAndThreeThreadsGiveTheBitsOfOne) {
  // N = 3 and N = 4 (an odd and an even split of the 3 N tasks), 8 updates on the same batches.
  for (int agents : {3, 4}) {
    Rng data_rng(11);
    const ReplayBuffer replay = random_replay(small_config(agents, 1), data_rng);
    std::vector<Maddpg> nets;
    for (int threads : {1, 2, 3}) {
      Rng init(5);  // the same initial weights for every thread count
      nets.emplace_back(small_config(agents, threads), init);
    }
    ReplayBatch batch = replay.make_batch(64);
    for (int u = 0; u < 8; ++u) {
      replay.sample(data_rng, batch);
      for (Maddpg& m : nets) m.update(batch);
    }
    // The updates moved the weights: the comparison is not between untouched networks.
    Rng init(5);
    const Maddpg fresh(small_config(agents, 1), init);
    EXPECT_FALSE(same_bits(nets[0].agent(0).actor.params(), fresh.agent(0).actor.params()));
    expect_same_state(nets[0], nets[1], 2);
    expect_same_state(nets[0], nets[2], 3);
  }
}

TEST(MaddpgThreads, ACopyTrainsOnItsOwnThreads) {
  // A copy gets a pool of its own: both train on, and stay equal to each other.
  Rng data_rng(12);
  const ReplayBuffer replay = random_replay(small_config(3, 2), data_rng);
  Rng init(6);
  Maddpg a(small_config(3, 2), init);
  ReplayBatch batch = replay.make_batch(64);
  replay.sample(data_rng, batch);
  a.update(batch);
  Maddpg b = a;
  for (int u = 0; u < 3; ++u) {
    replay.sample(data_rng, batch);
    a.update(batch);
    b.update(batch);
  }
  expect_same_state(a, b, 2);
}

TEST(MaddpgThreads, ZeroThreadsIsRejected) {
  Rng init(1);
  EXPECT_THROW(Maddpg(small_config(3, 0), init), std::invalid_argument);
}

TEST(WorkerPool, RunsEveryTaskOnceAndATaskMayWaitForAnEarlierOne) {
  // Task t > 0 waits for task t - 1: the claim order makes this safe on any number of threads.
  for (int threads : {1, 2, 3, 5}) {
    WorkerPool pool(threads);
    for (int job = 0; job < 50; ++job) {
      constexpr int kTasks = 17;
      std::vector<std::atomic<std::uint32_t>> finished(kTasks);
      std::vector<int> runs(kTasks, 0), order(kTasks, -1);
      std::atomic<int> next_slot{0};
      auto task = [&](int t, int worker) {
        ASSERT_GE(worker, 0);
        ASSERT_LT(worker, threads);
        if (t > 0) wait_until(finished[t - 1], 1);
        ++runs[t];
        order[t] = next_slot.fetch_add(1);
        finished[t].store(1, std::memory_order_release);
        finished[t].notify_all();
      };
      pool.run(kTasks, task);
      for (int t = 0; t < kTasks; ++t) {
        EXPECT_EQ(runs[t], 1) << threads << " threads, task " << t;
        EXPECT_EQ(order[t], t) << threads << " threads";
      }
    }
  }
}

TEST(WorkerPool, RethrowsATasksExceptionAfterTheOthersRan) {
  WorkerPool pool(2);
  std::atomic<int> ran{0};
  auto task = [&](int t, int) {
    ran.fetch_add(1);
    if (t == 3) throw std::runtime_error("task 3");
  };
  EXPECT_THROW(pool.run(8, task), std::runtime_error);
  EXPECT_EQ(ran.load(), 8);
  // The pool stays usable.
  ran = 0;
  auto quiet = [&](int, int) { ran.fetch_add(1); };
  pool.run(5, quiet);
  EXPECT_EQ(ran.load(), 5);
}

}  // namespace
}  // namespace skyweave::learn
