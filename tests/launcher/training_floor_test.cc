// The training flow's sizes from a configuration, worked by hand: o_i = 9 + 2 (N - 1) floats, an
// actor o_i -> 64 -> 64 -> 2 and a critic N (o_i + 2) -> 64 -> 64 -> 1 (weights and biases of
// each layer).
#include "launcher/training_floor.h"

#include <gtest/gtest.h>

#include "common/io/config.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

TEST(TrainingFloor, HasTheSizesOfTheConfigurationsBoMaddpgRun) {
  // N = 3: o_i 13; actor 13*64+64 + 64*64+64 + 64*2+2 = 896 + 4160 + 130; critic input 3 * 15 = 45:
  // 45*64+64 + 4160 + 64+1 = 2944 + 4160 + 65.
  const SlotFloorFlow three = training_flow(load_config(testing::kPaper), 3);
  EXPECT_TRUE(three.training);
  EXPECT_EQ(three.sync_every, 10);
  EXPECT_EQ(three.obs_dim, 13);
  EXPECT_EQ(three.act_dim, 2);
  EXPECT_EQ(three.actor_floats, 5186);
  EXPECT_EQ(three.critic_floats, 7169);
  // N = 5 whatever uavs.count says, another sync period, a layered run's file: o_i 17; actor
  // 17*64+64 + 4160 + 130; critic input 5 * 19 = 95: 95*64+64 + 4160 + 65.
  const SlotFloorFlow five = training_flow(
      load_config(testing::kPaper, {"learn.algo=layered", "learn.sync_every=5", "uavs.count=2"}),
      5);
  EXPECT_EQ(five.sync_every, 5);
  EXPECT_EQ(five.obs_dim, 17);
  EXPECT_EQ(five.act_dim, 2);
  EXPECT_EQ(five.actor_floats, 5442);
  EXPECT_EQ(five.critic_floats, 10369);
}

}  // namespace
}  // namespace skyweave
