// Stage 3 of the slot (docs/model.md, paper eq. 2, 3, 6, 7): every UAV sends over the link of
// the formation in force at the rate of eq. (3) with the interference of eq. (2) from the other
// transmitters on the same sub-channel that have data to send. Offloaded bits
// o_ij = min(t_o rate, D_i(t), free space at j) (a choice, docs/model.md: no bit is dropped in
// flight; the BS has unbounded space), with the start-of-slot buffer D_i(t) of eq. (7): a relay
// forwards next slot what it received this slot. A dead or lost UAV neither sends nor receives:
// its own data and that of the UAVs that relay through it stay aboard. Keys `slot.offload_s`,
// `radio.*`, `uavs.tx_power_dbm`.
#pragma once

#include <cstdint>
#include <vector>

#include "common/model/scenario.h"
#include "common/model/world_state.h"

namespace skyweave {

// `start_buffers`: D_i(t) before this slot's sensing, index i-1.
void offload(const Scenario& s, const RadioConstants& rc,
             const std::vector<std::int64_t>& start_buffers, WorldState& w);

}  // namespace skyweave
