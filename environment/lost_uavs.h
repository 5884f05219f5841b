// Which UAVs are lost (docs/protocol.md "Clocks"): in realtime a UAV whose action missed the slot
// deadline ceil(clock.lost_ms / clock.slot_ms) times in a row is lost for that slot and every
// further one it misses; the next action that arrives in time ends it. Counted in slots, not in
// wall time, so that the same arrivals mark the same slots. Lockstep waits for every action and
// never marks a UAV lost. Also keeps the run's figures of summary.json: the UAV-slots marked lost
// and the most bits ever aboard lost UAVs at a slot's end (stranded, never destroyed).
#pragma once

#include <cstdint>
#include <vector>

#include "common/io/config.h"
#include "common/model/world_state.h"

namespace skyweave {

// ceil(lost_ms / slot_ms), at least 1; 0 in lockstep (never lost).
int lost_after_slots(const ClockConfig& clock);

class LostUavs {
 public:
  LostUavs(const ClockConfig& clock, int uavs);

  // The slot's arrivals, index i-1: true where UAV i's action missed the deadline. Returns who is
  // lost for this slot.
  const std::vector<bool>& on_slot(const std::vector<bool>& missed);
  // After the slot's step: adds the lost UAVs and the bits aboard them to the figures.
  void count_stranded(const WorldState& w);

  const std::vector<bool>& lost() const { return lost_; }
  std::uint64_t lost_uav_slots() const { return lost_uav_slots_; }
  std::int64_t stranded_bits_max() const { return stranded_bits_max_; }

 private:
  int after_slots_;
  std::vector<int> missed_in_a_row_;  // kept across episodes: a dead process stays dead
  std::vector<bool> lost_;
  std::uint64_t lost_uav_slots_ = 0;
  std::int64_t stranded_bits_max_ = 0;
};

}  // namespace skyweave
