// The DDS floor of a lockstep slot: docs/protocol.md's message flow of one slot over raw Fast DDS,
// with nothing else, for `skyweave bench slot-floor` and `skyweave bench swarm`.
//
// Participants env, bs and uav 1..N in this process (intraprocess delivery off, as in the
// ping-pong: every sample goes through the transport of `dds.transport`), with this project's QoS
// and partitions. Per slot: the env writes one observation per UAV, each into its UAV's partition,
// then skyweave/slot (read by the BS and every UAV), in the env role's order; UAV i answers its
// observation with a status (to the BS) and an action (to the env), both from its own partition
// ("from uav i", read with the pattern "from uav *"); the BS answers the N-th status
// with a formation (to the env); the env starts the next slot once it holds N actions and the
// formation. Every answer is written on the Fast DDS listener thread that took the sample; samples
// carry only their slot and UAV id; no model, no validation, no metrics. What the swarm costs above
// this is the project's; this is what the protocol costs on the machine. Topics
// skyweave/bench/floor/*. Not thread-safe with other Fast DDS users in the process (see
// ScopedIntraprocessOff).
#pragma once

#include "common/io/config.h"

namespace skyweave {

struct SlotFloorResult {
  double slot_us_p50 = 0;
  double slot_us_p99 = 0;
  double slots_per_s = 0;  // over the timed slots
  int slots = 0;           // timed slots (10 more are stepped first, as warm-up)
  // Samples taken, all slots: what the flow must deliver is known in closed form (the test).
  long observations = 0;          // by the UAVs, each its own only
  long observations_foreign = 0;  // by a UAV, addressed to another (the partitions keep it 0)
  long slot_starts = 0;           // by the UAVs and the BS
  long statuses = 0;              // by the BS
  long actions = 0;               // by the env
  long formations = 0;            // by the env
};

// Throws std::invalid_argument for uavs < 1 or slots < 1, std::runtime_error if the participants
// do not match within 60 s or a slot takes longer than 5 s.
SlotFloorResult measure_slot_floor(const DdsConfig& dds, int uavs, int slots);

}  // namespace skyweave
