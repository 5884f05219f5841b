#include "common/formation/dynamic_nf.h"

#include <utility>

#include "common/formation/channel_allocator.h"
#include "common/formation/decision.h"
#include "common/formation/scores.h"
#include "common/model/radio.h"

namespace skyweave {

FormationDecision DynamicNf::decide(const Scenario& s, const std::vector<UavStatus>& status,
                                    const Formation& current) const {
  const int n = static_cast<int>(status.size());
  FormationScores scores = formation_scores(s, status);
  const std::vector<double>& c = scores.cost;
  const NodePositions nodes = node_positions(s, status_positions(status));
  Formation hops(n);
  for (int i = 1; i <= n; ++i) {
    if (!status[i - 1].alive) continue;
    int best = kBaseStation;
    for (int j = 1; j <= n; ++j) {
      if (j == i || nodes.distance(i, j) >= s.formation.d_k) continue;
      if (!can_relay(status, hops, i, j) || !relay_allowed(s, nodes, i, j)) continue;
      if (best == kBaseStation || c[j - 1] < c[best - 1]) best = j;  // ties keep the lower id
    }
    if (best != kBaseStation && c[i - 1] > c[best - 1] * (1.0 + s.formation.dynamic_margin)) {
      hops.link(i).next_hop = best;
    }
  }
  return decide_with_hops(s, status, current, hops, std::move(scores));
}

std::unique_ptr<FormationStrategy> make_dynamic_nf_strategy() {
  return std::make_unique<DynamicNf>();
}

}  // namespace skyweave
