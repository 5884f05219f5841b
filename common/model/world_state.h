// The world state: the only thing a slot mutates (docs/model.md). Plain values, so the env's
// state after a slot can be saved and restored (docs/extending.md).
#pragma once

#include <cstdint>
#include <vector>

#include "common/model/formation.h"
#include "common/model/geometry.h"
#include "common/model/scenario.h"

namespace skyweave {

// A UAV's action for one slot: a_i = (a_x, a_y) in [-1, 1]^2, velocity v_max * a (docs/model.md).
struct Action {
  double ax = 0.0;
  double ay = 0.0;
};

struct UavState {
  Vec2 position;
  std::int64_t buffer_bits = 0;  // D_i
  double battery_j = 0.0;        // E_i
  // Set by the env before the step (realtime clock, docs/protocol.md "Clocks"): the UAV's process
  // stopped answering. A lost UAV hovers, senses, sends and receives nothing; its buffer stays
  // aboard (stranded) until it answers again. Never set in lockstep.
  bool lost = false;
  bool alive() const { return battery_j > 0.0; }
  // Takes part in sensing and offloading: alive and answering.
  bool serving() const { return alive() && !lost; }
};

// What happened to one UAV in the slot just stepped; read by rewards, reports and outputs.
struct UavSlotOutcome {
  double speed_mps = 0.0;
  int served_gu = -1;                  // index into Scenario::gus, -1 when none
  std::int64_t sensed_bits = 0;        // s_i
  bool sensing_cut_by_buffer = false;  // outage: the full buffer capped s_i
  std::int64_t sent_bits = 0;          // O_i
  std::int64_t received_bits = 0;      // relayed in from other UAVs
  double link_rate_bps = 0.0;          // rate of its link this slot (0 when idle)
  double energy_j = 0.0;               // e_hat_i consumed
  int safety_violations = 0;           // #{j : |l_i - l_j| < d_min}
  double reward = 0.0;                 // R_i
};

struct WorldState {
  int slot = 0;                                 // the slot about to be stepped, from 0
  std::vector<UavState> uavs;                   // index i-1 for UAV id i
  std::vector<std::int64_t> gu_remaining_bits;  // W_m(t)
  std::int64_t delivered_bits = 0;              // bits that reached the BS
  Formation formation;
  std::vector<UavSlotOutcome> last;  // outcome of the last stepped slot, per UAV
  int completion_slot = -1;          // slot at which all data was delivered, -1 while not

  UavState& uav(int id) { return uavs[id - 1]; }
  const UavState& uav(int id) const { return uavs[id - 1]; }
};

// The state at the start of an episode: UAVs at their start, full batteries, GUs full.
WorldState initial_state(const Scenario& s);

}  // namespace skyweave
