// The DDS floor of a lockstep slot: docs/protocol.md's message flow of one slot over raw Fast DDS,
// with nothing else, for `skyweave bench slot-floor` and `skyweave bench swarm`.
//
// Participants env, bs and uav 1..N with this project's QoS and partitions. Per slot: the env
// writes one observation per UAV, each into its UAV's partition (a lockstep slot has no slot
// start: the env role sends it only in realtime and at the run's end); UAV i answers its
// observation with a status (to the BS) and an action (to the env), both from its own partition
// ("from uav i", read with the pattern "from uav *"); the BS answers the N-th status with a
// formation (to the env); the env starts the next slot once it holds N actions and the formation.
// Every answer is written on the Fast DDS listener thread that took the sample; samples carry only
// their slot and UAV id; no model, no validation, no metrics. What the swarm costs above this is
// the project's; this is what the protocol costs on the machine. Topics skyweave/bench/floor/*.
//
// Two ways to run it: all N + 2 participants in this process (measure_slot_floor; intraprocess
// delivery off, as in the ping-pong, so every sample goes through the transport of
// `dds.transport`), or one participant per process as in a swarm (run_slot_floor_role in each,
// launcher/slot_floor_processes.h), which adds what a swarm pays for its process boundaries: a
// wake-up of another process for every hop, and N + 2 address spaces on the cores. Neither is
// thread-safe with other Fast DDS users in the process (see ScopedIntraprocessOff).
#pragma once

#include <string>
#include <vector>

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
  long statuses = 0;              // by the BS
  long actions = 0;               // by the env
  long formations = 0;            // by the env
};

// Throws std::invalid_argument for uavs < 1 or slots < 1, std::runtime_error if the participants
// do not match within 60 s or a slot takes longer than 5 s.
SlotFloorResult measure_slot_floor(const DdsConfig& dds, int uavs, int slots);

// What one participant of the floor took (its counters of SlotFloorResult) and, for the env, the
// time of every slot stepped (warm-up included) and the timed slots' wall time.
struct SlotFloorShare {
  long observations = 0, observations_foreign = 0, statuses = 0, actions = 0, formations = 0;
  std::vector<double> took_us;
  double timed_s = 0;
};

// `role` ("env", "bs" or "uav I", 1 <= I <= uavs) as the one participant of this process (under
// dds.discovery hubs with the participant id and peers a swarm's topology gives it): waits
// until its own endpoints have matched (60 s), then runs its part of every slot; the BS and the
// UAVs return once they have taken the last slot's samples and their answers are acknowledged.
// Throws std::invalid_argument for a bad role, uavs or slots, std::runtime_error if it does not
// match within 60 s or nothing arrives for 60 s (the env: a slot takes longer than 5 s).
SlotFloorShare run_slot_floor_role(const DdsConfig& dds, const std::string& role, int uavs,
                                   int slots);

// The participants' shares summed, the slot times taken from the env's (the one with took_us).
// Throws std::invalid_argument if no share has the slots' times.
SlotFloorResult combine_slot_floor(const std::vector<SlotFloorShare>& shares, int slots);

}  // namespace skyweave
