#include "launcher/figures/learning_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace skyweave {
namespace {

// Evaluations after every 5 episodes with rewards 1, 2, ..., 10.
std::vector<Point> rising() {
  std::vector<Point> p;
  for (int k = 1; k <= 10; ++k) p.push_back({5.0 * k, static_cast<double>(k)});
  return p;
}

TEST(LearningMetrics, FinalRewardIsTheMeanOfTheLastFifthOfTheEvaluations) {
  // 20 % of 10 evaluations = the last 2: (9 + 10) / 2.
  EXPECT_DOUBLE_EQ(final_reward(rising()), 9.5);
  // Fewer than 5 evaluations: the last one alone.
  const std::vector<Point> three{{1, 4}, {2, 6}, {3, 7}};
  EXPECT_DOUBLE_EQ(final_reward(three), 7.0);
  EXPECT_TRUE(std::isnan(final_reward({})));
}

TEST(LearningMetrics, ConvergenceIsTheFirstEpisodeNinetyPercentOfTheWayToTheFinalReward) {
  // start 1, final 9.5: target 1 + 0.9 x 8.5 = 8.65, first reached by 9 at episode 45.
  EXPECT_DOUBLE_EQ(convergence_episode(rising()), 45.0);
  // A falling curve: start 10, final (2 + 1) / 2 = 1.5, target 10 - 0.9 x 8.5 = 2.35, first
  // reached (from above) by 2 at episode 9.
  std::vector<Point> falling;
  for (int k = 10; k >= 1; --k) falling.push_back({11.0 - k, static_cast<double>(k)});
  EXPECT_DOUBLE_EQ(convergence_episode(falling), 9.0);
}

TEST(LearningMetrics, LateVarianceIsTheSampleVarianceOfTheLastThird) {
  // 9 episodes, the last third = the rewards 2, 4, 6: mean 4, ((-2)^2 + 0 + 2^2) / 2 = 4.
  std::vector<Point> t;
  for (double r : {100.0, -50.0, 7.0, 1.0, 0.0, 3.0, 2.0, 4.0, 6.0}) {
    t.push_back({static_cast<double>(t.size()), r});
  }
  EXPECT_DOUBLE_EQ(late_variance(t), 4.0);
}

TEST(LearningMetrics, SlidingVarianceCoversEveryFullWindow) {
  // Rewards 1, 3, 7 with a window of 2: var{1, 3} = 2 at episode 1, var{3, 7} = 8 at episode 2.
  const std::vector<Point> t{{0, 1}, {1, 3}, {2, 7}};
  const auto v = sliding_variance(t, 2);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_DOUBLE_EQ(v[0].x, 1.0);
  EXPECT_DOUBLE_EQ(v[0].y, 2.0);
  EXPECT_DOUBLE_EQ(v[1].x, 2.0);
  EXPECT_DOUBLE_EQ(v[1].y, 8.0);
}

TEST(LearningMetrics, RemainingDataCountsOnlyWhatReachesTheBs) {
  // Workload 100 bit. Slot 0: UAV 1 sends 10 to the BS, UAV 2 sends 20 to UAV 1 (a relay hop,
  // not yet at the BS); slot 1: UAV 1 sends 30 to the BS. Remaining 90, 60, then 60 to slot 3.
  EpisodeTrace trace;
  trace.uavs = 2;
  trace.slots = 2;
  UavSlot a, b;
  a.uav = 1, a.next_hop = 0, a.sent_bits = 10;
  b.uav = 2, b.next_hop = 1, b.sent_bits = 20;
  trace.rows = {a, b};
  a.slot = b.slot = 1;
  a.sent_bits = 30, b.sent_bits = 0;
  trace.rows.push_back(a);
  trace.rows.push_back(b);
  EXPECT_EQ(remaining_per_slot(trace, 100, 4), (std::vector<double>{90, 60, 60, 60}));
}

TEST(LearningMetrics, CompletionIsTheFirstSlotWithNothingLeft) {
  EXPECT_EQ(completion_slot({90, 30, 0, 0}), 2);
  EXPECT_EQ(completion_slot({90, 30, 1}), std::nullopt);  // one bit left is not complete
  EXPECT_EQ(completion_slot({}), std::nullopt);
}

}  // namespace
}  // namespace skyweave
