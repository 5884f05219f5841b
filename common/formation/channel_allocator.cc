#include "common/formation/channel_allocator.h"

#include <algorithm>
#include <cassert>
#include <limits>

#include "common/model/radio.h"

namespace skyweave {
namespace {

bool has_data(const UavStatus& u) { return u.alive && u.buffer_bits > 0; }

// Step 1's order: UAVs with data before idle ones, then cost descending, then id ascending.
// Dead UAVs are left out. The comparator is a strict total order, so the result does not depend
// on the sort algorithm.
std::vector<int> assignment_order(const std::vector<UavStatus>& status,
                                  const std::vector<double>& cost) {
  std::vector<int> order;
  for (const UavStatus& u : status) {
    if (u.alive) order.push_back(u.id);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const bool da = has_data(status[a - 1]), db = has_data(status[b - 1]);
    if (da != db) return da;
    if (cost[a - 1] != cost[b - 1]) return cost[a - 1] > cost[b - 1];
    return a < b;
  });
  return order;
}

}  // namespace

std::vector<Vec2> status_positions(const std::vector<UavStatus>& status) {
  std::vector<Vec2> p;
  p.reserve(status.size());
  for (const UavStatus& u : status) p.push_back(u.position);
  return p;
}

Formation assign_channels(const Scenario& s, const std::vector<UavStatus>& status,
                          const std::vector<double>& cost, const Formation& hops) {
  const int n = hops.uav_count();
  const int subchannels = s.radio.subchannels;
  assert(static_cast<int>(status.size()) == n && static_cast<int>(cost.size()) == n);
  for (int i = 1; i <= n; ++i) assert(status[i - 1].id == i);

  const RadioConstants rc = radio_constants(s);
  const NodePositions nodes = node_positions(s, status_positions(status));
  Formation out = hops;
  for (int i = 1; i <= n; ++i) out.link(i).channels = 0;
  // busy[node]: sub-channels on which the node (0 = BS) already transmits or receives (eq. 1).
  std::vector<ChannelMask> busy(n + 1, 0);
  auto take = [&](int i, int k) {
    out.link(i).channels |= channel_bit(k);
    busy[i] |= channel_bit(k);
    busy[out.next_hop(i)] |= channel_bit(k);
  };

  // Step 1. SINR in units of the noise: snr_signal / (1 + sum of the interferers' snr at j).
  for (const int i : assignment_order(status, cost)) {
    const int j = out.next_hop(i);
    const double signal = snr(s, rc, rc.uav_tx_w, nodes.distance(i, j));
    int best_k = 0;
    double best_sinr = -1.0;
    for (int k = 1; k <= subchannels; ++k) {
      if (has_channel(busy[i] | busy[j], k)) continue;
      double interference = 0.0;
      for (int m = 1; m <= n; ++m) {
        const ChannelMask cm = out.link(m).channels;
        if (m == i || !has_channel(cm, k)) continue;
        interference += snr(s, rc, rc.uav_tx_w / channel_count(cm), nodes.distance(m, j));
      }
      const double sinr = signal / (1.0 + interference);
      if (sinr > best_sinr) {  // strict: ties keep the lower channel
        best_sinr = sinr;
        best_k = k;
      }
    }
    if (best_k != 0) take(i, best_k);
  }

  // Step 2. Rates are recomputed after every grant: the grant changes the winner's power split.
  std::vector<bool> active(n);
  for (int i = 1; i <= n; ++i) active[i - 1] = has_data(status[i - 1]);
  ChannelMask used = 0;
  for (int i = 1; i <= n; ++i) used |= out.link(i).channels;
  for (int k = 1; k <= subchannels; ++k) {
    if (has_channel(used, k)) continue;
    const std::vector<double> rates = link_rates_bps(s, rc, nodes, out, active);
    int best_i = 0;
    double best_backlog_s = -1.0;
    for (int i = 1; i <= n; ++i) {
      if (!active[i - 1] || has_channel(busy[i] | busy[out.next_hop(i)], k)) continue;
      const double backlog_s = rates[i - 1] > 0.0
                                   ? static_cast<double>(status[i - 1].buffer_bits) / rates[i - 1]
                                   : std::numeric_limits<double>::infinity();
      if (backlog_s > best_backlog_s) {  // strict: ties keep the lower id
        best_backlog_s = backlog_s;
        best_i = i;
      }
    }
    if (best_i != 0) take(best_i, k);
  }
  return out;
}

}  // namespace skyweave
