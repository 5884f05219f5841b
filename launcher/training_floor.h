// The training flow of a slot floor (common/transport/dds/slot_floor.h) with a configuration's
// sizes: what a BO-MADDPG run of `uavs` UAVs sends each slot and at each sync point.
#pragma once

#include "common/io/config.h"
#include "common/transport/dds/slot_floor.h"

namespace skyweave {

// learn.sync_every; o_i of the paper's observation for `uavs` UAVs; a two-float action; a policy
// of one actor and one critic of learn.actor_hidden / learn.critic_hidden, as the BS sends a
// BO-MADDPG UAV (whatever learn.algo the configuration names).
SlotFloorFlow training_flow(const Config& config, int uavs);

}  // namespace skyweave
