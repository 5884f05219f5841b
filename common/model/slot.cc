#include "common/model/slot.h"

#include <algorithm>

#include "common/model/energy.h"
#include "common/model/fly.h"
#include "common/model/offload.h"
#include "common/model/reward.h"
#include "common/model/sense.h"

namespace skyweave {

void step_slot(const Scenario& s, const RadioConstants& rc, const std::vector<Action>& actions,
               WorldState& w) {
  std::vector<std::int64_t> start_buffers(w.uavs.size());
  for (std::size_t i = 0; i < w.uavs.size(); ++i) start_buffers[i] = w.uavs[i].buffer_bits;
  fly(s, actions, w);
  sense(s, rc, w);
  offload(s, rc, start_buffers, w);
  account_energy(s, rc, w);
  reward(s, w);
  if (w.completion_slot < 0 && all_delivered(w)) w.completion_slot = w.slot;
  ++w.slot;
}

bool all_delivered(const WorldState& w) {
  return std::all_of(w.gu_remaining_bits.begin(), w.gu_remaining_bits.end(),
                     [](std::int64_t b) { return b == 0; }) &&
         std::all_of(w.uavs.begin(), w.uavs.end(),
                     [](const UavState& u) { return u.buffer_bits == 0; });
}

bool episode_over(const Scenario& s, const WorldState& w) {
  return w.slot >= s.episode_slots || w.completion_slot >= 0;
}

}  // namespace skyweave
