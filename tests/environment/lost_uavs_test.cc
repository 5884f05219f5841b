// The lost rule (environment/lost_uavs.h): lost for a slot after ceil(lost_ms / slot_ms) missed
// slots in a row, counted in slots; the next action in time ends it; never in lockstep.
#include "environment/lost_uavs.h"

#include <gtest/gtest.h>

namespace skyweave {
namespace {

ClockConfig realtime(double slot_ms, double lost_ms) {
  return {.mode = ClockMode::kRealtime, .slot_ms = slot_ms, .lost_ms = lost_ms};
}

TEST(LostUavs, LostAfterCeilOfLostMsOverSlotMs) {
  EXPECT_EQ(lost_after_slots(realtime(100, 1000)), 10);
  EXPECT_EQ(lost_after_slots(realtime(100, 250)), 3);   // 2.5 slots -> 3
  EXPECT_EQ(lost_after_slots(realtime(100, 100)), 1);   // the first miss
  EXPECT_EQ(lost_after_slots(realtime(0.1, 0.3)), 3);   // 0.3 / 0.1 = 3.0000000000000004
  EXPECT_EQ(lost_after_slots(realtime(50, 1000)), 20);  // 20 slots of 50 ms
  EXPECT_EQ(lost_after_slots(ClockConfig{}), 0);        // lockstep: never
}

TEST(LostUavs, TheKthMissInARowIsTheFirstLostSlotAndAnActionEndsIt) {
  LostUavs lost(realtime(100, 300), 2);  // k = 3
  // UAV 1 misses slots 0..4 and answers at 5; UAV 2 misses every other slot, never 3 in a row.
  const std::vector<bool> expected1{false, false, true, true, true, false};
  for (int t = 0; t < 6; ++t) {
    const std::vector<bool>& now = lost.on_slot({t < 5, t % 2 == 0});
    EXPECT_EQ(now[0], expected1[t]) << "slot " << t;
    EXPECT_FALSE(now[1]) << "slot " << t;
  }
  // A fresh run of misses counts from 1 again.
  EXPECT_FALSE(lost.on_slot({true, false})[0]);
  EXPECT_FALSE(lost.on_slot({true, false})[0]);
  EXPECT_TRUE(lost.on_slot({true, false})[0]);
}

TEST(LostUavs, LockstepNeverMarksAUavLost) {
  LostUavs lost(ClockConfig{}, 1);
  for (int t = 0; t < 50; ++t) EXPECT_FALSE(lost.on_slot({true})[0]);
}

TEST(LostUavs, CountsLostUavSlotsAndTheLargestStrandedTotal) {
  LostUavs lost(realtime(100, 100), 3);  // k = 1: every miss is lost
  WorldState w;
  w.uavs.resize(3);
  w.uavs[0].buffer_bits = 7;
  w.uavs[1].buffer_bits = 30;
  w.uavs[2].buffer_bits = 500;
  lost.on_slot({true, true, false});  // 7 + 30 = 37 aboard lost UAVs
  lost.count_stranded(w);
  lost.on_slot({false, false, true});  // 500
  lost.count_stranded(w);
  lost.on_slot({true, false, false});  // 7
  lost.count_stranded(w);
  EXPECT_EQ(lost.lost_uav_slots(), 4u);  // 2 + 1 + 1
  EXPECT_EQ(lost.stranded_bits_max(), 500);
}

}  // namespace
}  // namespace skyweave
