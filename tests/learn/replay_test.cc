#include "common/learn/replay.h"

#include <gtest/gtest.h>

#include <vector>

namespace skyweave::learn {
namespace {

using V = Eigen::VectorXf;

V v1(float a) { return V::Constant(1, a); }

// One agent, obs 1, act 1: transition k has o = k, a = 10 k, r = 100 k, o' = k + 0.5,
// done = k odd, so a sampled column shows which transition it came from and that its fields
// belong together.
void add_transition(ReplayBuffer& replay, int k) {
  replay.add(v1(k), v1(10.0f * k), v1(100.0f * k), v1(k + 0.5f), k % 2 == 1);
}

TEST(Replay, WrapsAtCapacityOverwritingTheOldest) {
  ReplayBuffer replay({1, 1, 1}, 3);
  for (int k = 0; k < 5; ++k) add_transition(replay, k);
  // Slots: 0 <- t0, 1 <- t1, 2 <- t2, then t3 -> slot 0, t4 -> slot 1; the next goes to slot 2.
  EXPECT_EQ(replay.size(), 3u);
  EXPECT_EQ(replay.head(), 2u);
  const int rd = replay.shape().record_dim();  // 1 + 1 + 1 + 1 + 1 = 5
  ASSERT_EQ(rd, 5);
  EXPECT_EQ(replay.data()[0 * rd], 3.0f);
  EXPECT_EQ(replay.data()[1 * rd], 4.0f);
  EXPECT_EQ(replay.data()[2 * rd], 2.0f);
  Rng rng(1);
  ReplayBatch batch = replay.make_batch(50);
  replay.sample(rng, batch);
  for (int c = 0; c < 50; ++c) {
    const float k = batch.obs(0, c);
    EXPECT_TRUE(k == 2 || k == 3 || k == 4) << k;
    EXPECT_EQ(batch.act(0, c), 10 * k);
    EXPECT_EQ(batch.reward(0, c), 100 * k);
    EXPECT_EQ(batch.next_obs(0, c), k + 0.5f);
    EXPECT_EQ(batch.done(0, c), static_cast<int>(k) % 2 == 1 ? 1.0f : 0.0f);
  }
}

TEST(Replay, JointFieldsOfSeveralAgentsLandInTheirRows) {
  ReplayBuffer replay({2, 3, 2}, 4);
  V obs(6), act(4), rew(2), next(6);
  obs << 1, 2, 3, 4, 5, 6;
  act << 7, 8, 9, 10;
  rew << 11, 12;
  next << 13, 14, 15, 16, 17, 18;
  replay.add(obs, act, rew, next, true);
  Rng rng(2);
  ReplayBatch b = replay.make_batch(2);
  replay.sample(rng, b);
  EXPECT_EQ(V(b.obs.col(1)), obs);
  EXPECT_EQ(V(b.act.col(1)), act);
  EXPECT_EQ(V(b.reward.col(1)), rew);
  EXPECT_EQ(V(b.next_obs.col(1)), next);
  EXPECT_EQ(b.done(0, 1), 1.0f);
}

TEST(Replay, SamplesUniformly) {
  // 10 transitions, 100 batches of 100 draws: each is expected 1000 times. The chi-square
  // statistic with 9 degrees of freedom exceeds 27.88 with probability 0.001.
  ReplayBuffer replay({1, 1, 1}, 10);
  for (int k = 0; k < 10; ++k) add_transition(replay, k);
  Rng rng(42);
  ReplayBatch batch = replay.make_batch(100);
  std::vector<int> count(10, 0);
  for (int b = 0; b < 100; ++b) {
    replay.sample(rng, batch);
    for (int c = 0; c < 100; ++c) ++count[static_cast<int>(batch.obs(0, c))];
  }
  double chi2 = 0;
  for (int n : count) chi2 += (n - 1000.0) * (n - 1000.0) / 1000.0;
  EXPECT_LT(chi2, 27.88);
}

TEST(Replay, RejectsWrongShapes) {
  ReplayBuffer replay({2, 3, 2}, 4);
  EXPECT_THROW(replay.add(V(5), V(4), V(2), V(6), false), std::invalid_argument);
  EXPECT_THROW(replay.restore(1, 0, std::vector<float>(3)), std::invalid_argument);
}

}  // namespace
}  // namespace skyweave::learn
