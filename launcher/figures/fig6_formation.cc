// Fig. 6 of the paper: the network formation along the UAVs' trajectories under EDA-NF (which
// UAVs send to the BS, which through a relay) and the UAVs' buffers, from the last evaluation
// episode of each variant's first finished seed. The per-seed table measures what the paper
// describes: how much of the time the UAVs relay, how often Phi changes, the largest buffer, and
// how far apart the UAVs finish (the paper: "all UAVs complete the data offloading at the same
// time"), as the spread of the slots at which each UAV's buffer was last non-empty.
#include <algorithm>

#include "launcher/figures/figures.h"
#include "launcher/figures/run_data.h"

namespace skyweave {

FigureOutput fig6_formation(const FigureInput& in) {
  FigureOutput out;
  TableWriter paths({"variant", "seed", "uav", "slot", "x", "y", "next_hop", "buffer_bits"});
  TableWriter metrics({"variant", "seed", "u2u_fraction", "next_hop_changes", "max_buffer_bits",
                       "last_busy_slot_min", "last_busy_slot_max"});
  for (const std::string& v : in.variants) {
    const auto runs = in.of(v);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const EpisodeTrace trace = final_episode(runs[k].dir);
      std::vector<int> hop(trace.uavs + 1, -1), last_busy(trace.uavs + 1, -1);
      double u2u = 0, max_buffer = 0;
      long long changes = 0;
      for (const UavSlot& s : trace.rows) {
        u2u += s.next_hop != 0;
        if (hop[s.uav] >= 0 && hop[s.uav] != s.next_hop) ++changes;
        hop[s.uav] = s.next_hop;
        max_buffer = std::max(max_buffer, s.buffer_bits);
        if (s.buffer_bits > 0) last_busy[s.uav] = s.slot;
        if (k == 0) {
          paths.add({v, cell(static_cast<long long>(runs[k].seed)), cell(s.uav), cell(s.slot),
                     cell(s.x), cell(s.y), cell(s.next_hop), cell(s.buffer_bits)});
        }
      }
      const auto [lo, hi] = std::minmax_element(last_busy.begin() + 1, last_busy.end());
      metrics.add({v, cell(static_cast<long long>(runs[k].seed)),
                   cell(u2u / static_cast<double>(trace.rows.size())), cell(changes),
                   cell(max_buffer), cell(*lo), cell(*hi)});
    }
  }
  paths.write(in.tables / "fig6_paths.csv");
  metrics.write(in.tables / "fig6_metrics.csv");
  out.tables = {"fig6_paths.csv", "fig6_metrics.csv"};
  return out;
}

}  // namespace skyweave
