// What the floor's message flow must deliver, in closed form: each slot N observations (one per
// UAV, none to another), N statuses, N actions and one formation (a lockstep slot has no slot
// start), over the 10 warm-up slots and the timed ones; the training flow adds each slot's N(N-1)
// proposals taken by peers, N experiences of every slot but the last, and N policies at each sync
// point.
#pragma once

#include <gtest/gtest.h>

#include "common/transport/dds/slot_floor.h"

namespace skyweave::testing {

inline void expect_scripted_part(const SlotFloorResult& r, int uavs, int slots) {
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
  EXPECT_GT(r.cpu_us_per_slot, 0);
}

inline void expect_flow_of_each_slot(const SlotFloorResult& r, int uavs, int slots) {
  expect_scripted_part(r, uavs, slots);
  EXPECT_EQ(r.experiences, 0);
  EXPECT_EQ(r.proposals, 0);
  EXPECT_EQ(r.policies, 0);
}

// `sync_points`: the slots t < 10 + slots with t % sync_every == 0, counted by the caller.
inline void expect_training_flow_of_each_slot(const SlotFloorResult& r, int uavs, int slots,
                                              long sync_points) {
  expect_scripted_part(r, uavs, slots);
  const long stepped = 10 + slots;
  EXPECT_EQ(r.experiences, uavs * (stepped - 1));
  EXPECT_EQ(r.proposals, uavs * (uavs - 1) * stepped);
  EXPECT_EQ(r.policies, uavs * sync_points);
}

}  // namespace skyweave::testing
