#include "common/learn/maddpg.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>

#include "tests/learn/meet_task.h"

namespace skyweave::learn {
namespace {

using testing::MeetTrainer;

bool same_bits(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

TEST(Maddpg, LearnsToMeetForThreeSeeds) {
  // Budget: 200 episodes = 169 updates of batch 32 after a 32-transition warm-up.
  // Margin: the evaluation return (mean -distance, about -1.04 for a still policy) must rise by
  // at least 0.4, i.e. the agents close about 40% of the average gap. Measured: seed 1 -1.045 ->
  // -0.492, seed 2 -0.980 -> -0.385, seed 3 -0.996 -> -0.362 (seeds 4, 5: +0.55, +0.72).
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    MeetTrainer trainer(seed);
    const double before = trainer.evaluate();
    for (int e = 0; e < 200; ++e) trainer.train_step();
    const double after = trainer.evaluate();
    EXPECT_GT(after - before, 0.4) << "seed " << seed << ": " << before << " -> " << after;
    RecordProperty("seed_" + std::to_string(seed),
                   std::to_string(before) + " -> " + std::to_string(after));
  }
}

TEST(Maddpg, SameSeedGivesBitIdenticalWeights) {
  MeetTrainer a(7), b(7), c(8);
  for (int e = 0; e < 100; ++e) {
    a.train_step();
    b.train_step();
    c.train_step();
  }
  for (int i = 0; i < 2; ++i) {
    const MaddpgAgent &x = a.maddpg().agent(i), &y = b.maddpg().agent(i);
    EXPECT_TRUE(same_bits(x.actor.params(), y.actor.params()));
    EXPECT_TRUE(same_bits(x.critic.params(), y.critic.params()));
    EXPECT_TRUE(same_bits(x.target_actor.params(), y.target_actor.params()));
    EXPECT_TRUE(same_bits(x.target_critic.params(), y.target_critic.params()));
    EXPECT_FALSE(same_bits(x.actor.params(), c.maddpg().agent(i).actor.params()));
  }
}

TEST(Maddpg, UpdateMovesTargetsByTau) {
  // After one update with tau = 0.01, target = 0.99 target0 + 0.01 online1 where target0 was
  // the initial online network.
  MeetTrainer t(4);
  const Eigen::VectorXf actor0 = t.maddpg().agent(0).actor.params();
  for (int e = 0; e < 32; ++e) t.train_step();  // the 32nd episode triggers the first update
  const MaddpgAgent& a = t.maddpg().agent(0);
  const Eigen::VectorXf expected = 0.01f * a.actor.params() + 0.99f * actor0;
  EXPECT_LT((a.target_actor.params() - expected).cwiseAbs().maxCoeff(), 1e-6f);
  EXPECT_FALSE(same_bits(a.actor.params(), actor0));
}

TEST(Maddpg, FlopCountOfOneUpdate) {
  // N = 3, obs 13, act 2, hidden 64, B = 256; actor {13,64,64,2}, critic {45,64,64,1}.
  // Multiply-adds per sample: actor forward FA = 832 + 4096 + 128 = 5056, critic forward
  // FC = 2880 + 4096 + 64 = 7040; critic backward with dW: 7040 + (4096 + 64) = 11200; critic
  // backward to a_i only: 4096 + 64 + 64 * 2 = 4288; actor backward with dW: 5056 + 4224 = 9280.
  // Per agent: 3 FC + 11200 + FA + 4288 + 9280 = 50944; plus the shared N FA = 15168.
  // FLOPs = 2 * 256 * (15168 + 3 * 50944) = 86016000.
  MaddpgConfig c;
  Rng rng(1);
  Maddpg m(c, rng);
  EXPECT_EQ(m.update_flops(), 86016000.0);
}

TEST(Maddpg, ActIsTheActorsTanhOutput) {
  MeetTrainer t(5);
  Eigen::VectorXf o(4);
  o << 0.1f, -0.2f, 0.3f, 0.4f;
  const Eigen::VectorXf a = t.maddpg().act(1, o);
  auto ws = t.maddpg().agent(1).actor.make_workspace(1);
  EXPECT_TRUE(same_bits(a, t.maddpg().agent(1).actor.forward(o, ws)));
  EXPECT_LE(a.cwiseAbs().maxCoeff(), 1.0f);
}

TEST(Maddpg, ExplorationStaysInTheBoxAndIsReproducible) {
  Rng r1(3), r2(3);
  for (int k = 0; k < 1000; ++k) {
    Eigen::VectorXf a1 = Eigen::VectorXf::Constant(2, 0.95f), a2 = a1;
    explore(r1, a1, 0.1, 0.1);
    explore(r2, a2, 0.1, 0.1);
    EXPECT_LE(a1.cwiseAbs().maxCoeff(), 1.0f);
    EXPECT_TRUE(same_bits(a1, a2));
  }
}

}  // namespace
}  // namespace skyweave::learn
