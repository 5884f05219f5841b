// The BS's shared-memory segment (shm_segment.h) from the size of its policy broadcast, and that
// size from the networks' shapes, counted here by hand.
#include "bs_agent/shm_segment.h"

#include <gtest/gtest.h>

#include "bs_agent/bs_role.h"
#include "common/io/config.h"

namespace skyweave {
namespace {

TEST(ShmSegment, TwoBroadcastsAndHalfAMebibyteRoundedUpToWholeMebibytes) {
  EXPECT_EQ(shm_segment_kb_for(0), 0);  // nothing to broadcast: Fast DDS's own
  // 2 x 1356 B + 512 KiB: under 1 MiB.
  EXPECT_EQ(shm_segment_kb_for(1356), 1024);
  // 2 x 262,144 + 524,288 = 1,048,576: exactly 1 MiB.
  EXPECT_EQ(shm_segment_kb_for(262144), 1024);
  EXPECT_EQ(shm_segment_kb_for(262145), 2048);
  // N = 8, paper sizes: 8 policies of 92 KB = 736,000 B; 1,996,288 B -> 2 MiB.
  EXPECT_EQ(shm_segment_kb_for(736000), 2048);
  // N = 64: 64 x 2,313,856 B = 148 MB; 2 x that is above the 256 MiB cap.
  EXPECT_EQ(shm_segment_kb_for(64 * std::size_t{2313856}), 256 * 1024);
}

TEST(ShmSegment, ThePolicyBroadcastCountsEveryUavsActorAndCritic) {
  // N = 2: obs_dim 9 + 2 = 11, act_dim 2; hidden [8]. Actor 11 x 8 + 8 + 8 x 2 + 2 = 114
  // weights; BO-MADDPG's critic copy Q(o_1, o_2, a_1, a_2): 26 x 8 + 8 + 8 x 1 + 1 = 225. Each
  // network as floats has a 6-float header (format, number of sizes, the 3 sizes, output kind:
  // serialize.h mlp_to_floats).
  const std::string shapes =
      "uavs:\n  count: 2\nlearn:\n  actor_hidden: [8]\n  critic_hidden: [8]\n  algo: ";
  const Config layered = parse_config(shapes + "layered\n", "layered.yaml");
  const Config bo_maddpg = parse_config(shapes + "bo_maddpg\n", "bo_maddpg.yaml");
  const Config none = parse_config("uavs:\n  count: 2\n", "none.yaml");
  EXPECT_EQ(BsRole(layered, "r").policy_broadcast_bytes(), 2u * (114 + 6) * 4);
  EXPECT_EQ(BsRole(bo_maddpg, "r").policy_broadcast_bytes(), 2u * (114 + 6 + 225 + 6) * 4);
  EXPECT_EQ(BsRole(none, "r").policy_broadcast_bytes(), 0u);
}

}  // namespace
}  // namespace skyweave
