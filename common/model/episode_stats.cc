#include "common/model/episode_stats.h"

#include <algorithm>
#include <numeric>

namespace skyweave {

double EpisodeStats::reward_total() const {
  return std::accumulate(reward_uav.begin(), reward_uav.end(), 0.0);
}

EpisodeStats begin_episode(int episode, int uav_count) {
  EpisodeStats e;
  e.episode = episode;
  e.reward_uav.assign(uav_count, 0.0);
  return e;
}

void record_slot(const WorldState& w, bool formation_changed, EpisodeStats& e) {
  for (std::size_t i = 0; i < w.uavs.size(); ++i) {
    const UavSlotOutcome& out = w.last[i];
    e.reward_uav[i] += out.reward;
    e.sensed_bits += out.sensed_bits;
    e.energy_j += out.energy_j;
    e.max_buffer_bits = std::max(e.max_buffer_bits, w.uavs[i].buffer_bits);
    if (out.sensing_cut_by_buffer) ++e.outage_slots;
  }
  if (formation_changed) ++e.formation_changes;
  ++e.slots;
}

void finish_episode(const WorldState& w, EpisodeStats& e) {
  e.delivered_bits = w.delivered_bits;
  e.remaining_bits = 0;
  for (std::int64_t b : w.gu_remaining_bits) e.remaining_bits += b;
  for (const auto& u : w.uavs) e.remaining_bits += u.buffer_bits;
  e.completion_slot = w.completion_slot;
}

}  // namespace skyweave
