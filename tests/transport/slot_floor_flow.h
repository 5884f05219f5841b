// What the floor's message flow must deliver, in closed form: each slot N observations (one per
// UAV, none to another), N statuses, N actions and one formation (a lockstep slot has no slot
// start), over the 10 warm-up slots and the timed ones.
#pragma once

#include <gtest/gtest.h>

#include "common/transport/dds/slot_floor.h"

namespace skyweave::testing {

inline void expect_flow_of_each_slot(const SlotFloorResult& r, int uavs, int slots) {
  const long stepped = 10 + slots;
  EXPECT_EQ(r.slots, slots);
  EXPECT_EQ(r.observations, uavs * stepped);
  EXPECT_EQ(r.observations_foreign, 0);
  EXPECT_EQ(r.statuses, uavs * stepped);
  EXPECT_EQ(r.actions, uavs * stepped);
  EXPECT_EQ(r.formations, stepped);
  EXPECT_GT(r.slot_us_p50, 0);
  EXPECT_GE(r.slot_us_p99, r.slot_us_p50);
  EXPECT_GT(r.slots_per_s, 0);
}

}  // namespace skyweave::testing
