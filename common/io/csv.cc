#include "common/io/csv.h"

#include <fmt/format.h>

#include <iterator>

namespace skyweave {

std::string episodes_csv_header(int uav_count) {
  std::string h = "episode,reward_total";
  for (int i = 1; i <= uav_count; ++i) h += fmt::format(",reward_uav{}", i);
  h +=
      ",sensed_bits,delivered_bits,remaining_bits,energy_j,completion_slot,max_buffer_bits,"
      "formation_changes,outage_slots\n";
  return h;
}

void append_episode_row(const EpisodeStats& e, std::string& out) {
  auto it = std::back_inserter(out);
  fmt::format_to(it, "{},{:.6f}", e.episode, e.reward_total());
  for (double r : e.reward_uav) fmt::format_to(it, ",{:.6f}", r);
  fmt::format_to(it, ",{},{},{},{:.3f},", e.sensed_bits, e.delivered_bits, e.remaining_bits,
                 e.energy_j);
  if (e.completion_slot >= 0) fmt::format_to(it, "{}", e.completion_slot);
  fmt::format_to(it, ",{},{},{}\n", e.max_buffer_bits, e.formation_changes, e.outage_slots);
}

std::string slots_csv_header() {
  return "episode,slot,uav,x,y,buffer_bits,energy_j,battery_j,sensed_bits,sent_bits,next_hop,"
         "channels,reward,cost_c,balance_b,action_src\n";
}

void append_slot_rows(int episode, const WorldState& w, const FormationScores& scores,
                      const std::vector<const char*>& action_src, std::string& out) {
  auto it = std::back_inserter(out);
  for (std::size_t i = 0; i < w.uavs.size(); ++i) {
    const int id = static_cast<int>(i) + 1;
    const UavState& u = w.uavs[i];
    const UavSlotOutcome& o = w.last[i];
    const Link& link = w.formation.link(id);
    const double cost = i < scores.cost.size() ? scores.cost[i] : 0.0;
    const double balance = i < scores.balance.size() ? scores.balance[i] : 0.0;
    fmt::format_to(it, "{},{},{},{:.3f},{:.3f},{},{:.3f},{:.3f},{},{},{},{},{:.6f},{:.6g},{:.6g},{}\n",
                   episode, w.slot - 1, id, u.position.x, u.position.y, u.buffer_bits, o.energy_j,
                   u.battery_j, o.sensed_bits, o.sent_bits, link.next_hop,
                   format_channels(link.channels), o.reward, cost, balance, action_src[i]);
  }
}

}  // namespace skyweave
