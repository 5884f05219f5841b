#include "common/formation/buffer.h"

#include <cstdint>

#include "common/formation/channel_allocator.h"
#include "common/formation/decision.h"
#include "common/formation/scores.h"
#include "common/model/radio.h"

namespace skyweave {

FormationDecision BufferFormation::decide(const Scenario& s, const std::vector<UavStatus>& status,
                                          const Formation& current) const {
  const int n = static_cast<int>(status.size());
  const std::int64_t threshold = s.formation.buffer_threshold_bits;
  const NodePositions nodes = node_positions(s, status_positions(status));
  Formation hops(n);
  for (int i = 1; i <= n; ++i) {
    if (!status[i - 1].alive || status[i - 1].buffer_bits <= threshold) continue;
    int best = kBaseStation;
    double best_d = s.formation.d_k;  // strict: only d_ij < d_k qualifies
    for (int j = 1; j <= n; ++j) {
      if (j == i || status[j - 1].buffer_bits >= threshold) continue;
      if (!nearer_the_bs(nodes, j, i)) continue;
      const double d = nodes.distance(i, j);
      if (d < best_d && can_relay(status, hops, i, j)) {  // strict: ties keep the lower id
        best_d = d;
        best = j;
      }
    }
    hops.link(i).next_hop = best;
  }
  return decide_with_hops(s, status, current, hops, formation_scores(s, status));
}

std::unique_ptr<FormationStrategy> make_buffer_strategy() {
  return std::make_unique<BufferFormation>();
}

}  // namespace skyweave
