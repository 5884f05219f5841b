#include "common/model/offload.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/model/radio.h"

namespace skyweave {
namespace {

// Hops from each UAV to the BS; the formation is cycle-free (checked whenever it changes).
std::vector<int> depths(const Formation& f) {
  std::vector<int> depth(f.uav_count(), 0);
  for (int i = 1; i <= f.uav_count(); ++i) {
    for (int node = f.next_hop(i); node != kBaseStation; node = f.next_hop(node)) ++depth[i - 1];
  }
  return depth;
}

}  // namespace

void offload(const Scenario& s, const RadioConstants& rc,
             const std::vector<std::int64_t>& start_buffers, WorldState& w) {
  const Formation& f = w.formation;
  const int n = f.uav_count();
  std::vector<bool> active(n);
  std::vector<Vec2> positions(n);
  for (int i = 1; i <= n; ++i) {
    const int j = f.next_hop(i);
    // A lost relay's process is gone: it takes nothing in, so its children keep their data.
    const bool receiver_up = j == kBaseStation || w.uav(j).serving();
    active[i - 1] =
        w.uav(i).serving() && receiver_up && start_buffers[i - 1] > 0 && f.link(i).channels != 0;
    positions[i - 1] = w.uav(i).position;
  }
  const std::vector<double> rates = link_rates_bps(s, rc, node_positions(s, positions), f, active);

  // Receivers before their senders (by depth, then id), so a relay's free space already counts
  // what it sends on this slot.
  const std::vector<int> depth = depths(f);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 1);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return depth[a - 1] < depth[b - 1]; });

  for (auto& out : w.last) out.sent_bits = out.received_bits = 0, out.link_rate_bps = 0.0;
  for (int i : order) {
    if (!active[i - 1]) continue;
    UavSlotOutcome& out = w.last[i - 1];
    out.link_rate_bps = rates[i - 1];
    const auto link_bits = static_cast<std::int64_t>(std::floor(s.slot.offload_s * rates[i - 1]));
    std::int64_t bits = std::min(link_bits, start_buffers[i - 1]);
    const int j = f.next_hop(i);
    if (j != kBaseStation) bits = std::min(bits, s.uavs.buffer_bits - w.uav(j).buffer_bits);
    if (bits <= 0) continue;
    w.uav(i).buffer_bits -= bits;
    out.sent_bits = bits;
    if (j == kBaseStation) {
      w.delivered_bits += bits;
    } else {
      w.uav(j).buffer_bits += bits;
      w.last[j - 1].received_bits += bits;
    }
  }
}

}  // namespace skyweave
