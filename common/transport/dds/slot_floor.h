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
// their slot and UAV id (and, in the training flow, vectors of the run's sizes); no model, no
// validation, no metrics. What the swarm costs above this is the project's; this is what the
// protocol costs on the machine. Topics skyweave/bench/floor/*.
//
// Two ways to run it: all N + 2 participants in this process (measure_slot_floor; intraprocess
// delivery off, as in the ping-pong, so every sample goes through the transport of
// `dds.transport`), or one participant per process as in a swarm (run_slot_floor_role in each,
// launcher/slot_floor_processes.h), which adds what a swarm pays for its process boundaries: a
// wake-up of another process for every hop, and N + 2 address spaces on the cores, with Fast DDS's
// same-process delivery on as there (a UAV's own proposals take it). measure_slot_floor is not
// thread-safe with other Fast DDS users in the process (see ScopedIntraprocessOff).
#pragma once

#include <string>
#include <vector>

#include "common/io/config.h"

namespace skyweave {

// The training flow of BO-MADDPG on top of the scripted one (docs/protocol.md, one lockstep
// slot): UAV i also sends the BS its experience of the slot before (from slot 1 on), before its
// status, and its peers a proposal after it, and acts once it holds every peer's proposal of the
// slot; at a sync point (a slot t with t % sync_every == 0, slot 0 included) it proposes only once
// it holds the policy tagged t, which the BS sends each UAV into its partition once it holds
// every UAV's experience of slot t - 1 (slot 0's at once). Samples of the run's sizes: o_i of
// obs_dim floats in the observation, the proposal and the experience (twice, with act_dim floats
// of action), actor_floats + critic_floats in a policy. Off: the scripted flow alone.
struct SlotFloorFlow {
  bool training = false;
  int sync_every = 10;
  int obs_dim = 0;
  int act_dim = 2;
  int actor_floats = 0;
  int critic_floats = 0;
};

// Samples taken, all slots: what the flow must deliver is known in closed form (the test).
struct SlotFloorTaken {
  long observations = 0;          // by the UAVs, each its own only
  long observations_foreign = 0;  // by a UAV, addressed to another (the partitions keep it 0)
  long statuses = 0;              // by the BS
  long actions = 0;               // by the env
  long formations = 0;            // by the env
  long experiences = 0;           // by the BS (training flow)
  long proposals = 0;             // by the UAVs, their peers' (training flow)
  long policies = 0;              // by the UAVs, each its own (training flow)

  SlotFloorTaken& operator+=(const SlotFloorTaken& o) {
    observations += o.observations;
    observations_foreign += o.observations_foreign;
    statuses += o.statuses;
    actions += o.actions;
    formations += o.formations;
    experiences += o.experiences;
    proposals += o.proposals;
    policies += o.policies;
    return *this;
  }
};

struct SlotFloorResult : SlotFloorTaken {
  double slot_us_p50 = 0;
  double slot_us_p99 = 0;
  double slots_per_s = 0;  // over the timed slots
  int slots = 0;           // timed slots (10 more are stepped first, as warm-up)
  // CPU time of every thread of the participants' processes over the timed slots, a slot.
  double cpu_us_per_slot = 0;
};

// Throws std::invalid_argument for uavs < 1, slots < 1 or a training flow with sync_every < 1 or a
// negative size, std::runtime_error if the participants do not match within 60 s or a slot takes
// longer than 5 s.
SlotFloorResult measure_slot_floor(const DdsConfig& dds, int uavs, int slots,
                                   const SlotFloorFlow& flow = {});

// What one participant of the floor took (its SlotFloorTaken), the CPU time its
// process spent from its first sample of the first timed slot to its last answer (the env: the
// timed slots) and, for the env, the time of every slot stepped (warm-up included) and the timed
// slots' wall time.
struct SlotFloorShare : SlotFloorTaken {
  double cpu_s = 0;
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
                                   int slots, const SlotFloorFlow& flow = {});

// The participants' shares summed (their CPU times too), the slot times taken from the env's (the
// one with took_us).
// Throws std::invalid_argument if no share has the slots' times.
SlotFloorResult combine_slot_floor(const std::vector<SlotFloorShare>& shares, int slots);

}  // namespace skyweave
