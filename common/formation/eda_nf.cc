#include "common/formation/eda_nf.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/formation/channel_allocator.h"
#include "common/formation/decision.h"
#include "common/formation/scores.h"
#include "common/model/radio.h"

namespace skyweave {
namespace {

// `ids` sorted by cost (descending or ascending), ties lower id first.
void sort_by_cost(std::vector<int>& ids, const std::vector<double>& cost, bool descending) {
  std::sort(ids.begin(), ids.end(), [&](int a, int b) {
    if (cost[a - 1] != cost[b - 1]) {
      return descending ? cost[a - 1] > cost[b - 1] : cost[a - 1] < cost[b - 1];
    }
    return a < b;
  });
}

}  // namespace

bool eda_nf_must_reform(const Scenario& s, const std::vector<UavStatus>& status,
                        const Formation& current, const std::vector<double>& balance) {
  const int n = static_cast<int>(status.size());
  if (current.version == 0 || current.uav_count() != n) return true;
  // Defensive: a formation handed over from elsewhere (another K, another strategy) is not kept
  // unless it is valid here.
  if (current.check(s.radio.subchannels).has_value()) return true;
  const NodePositions nodes = node_positions(s, status_positions(status));
  for (int i = 1; i <= n; ++i) {
    const UavStatus& u = status[i - 1];
    const Link& l = current.link(i);
    if (u.alive && std::abs(balance[i - 1]) > s.formation.b_o) return true;
    if (!u.alive && (l.next_hop != kBaseStation || l.channels != 0)) return true;
    if (l.next_hop == kBaseStation) continue;
    if (!status[l.next_hop - 1].alive) return true;
    if (nodes.distance(i, l.next_hop) >= s.formation.d_k) return true;
  }
  return false;
}

FormationDecision EdaNf::decide(const Scenario& s, const std::vector<UavStatus>& status,
                                const Formation& current) const {
  FormationScores scores = formation_scores(s, status);
  if (!eda_nf_must_reform(s, status, current, scores.balance)) {
    if (s.formation.hold == FormationParams::Hold::kHops)
      return decide_with_hops(s, status, current, current, std::move(scores));
    return keep_formation(s, current, std::move(scores));
  }
  const int n = static_cast<int>(status.size());
  std::vector<int> g1, g2;
  for (const UavStatus& u : status) {
    if (!u.alive) continue;
    (scores.balance[u.id - 1] > s.formation.b_o ? g1 : g2).push_back(u.id);
  }
  sort_by_cost(g1, scores.cost, /*descending=*/true);
  sort_by_cost(g2, scores.cost, /*descending=*/false);

  const RadioConstants rc = radio_constants(s);
  const NodePositions nodes = node_positions(s, status_positions(status));
  Formation hops(n);  // line 1 of Algorithm 1: everyone to the BS
  std::vector<bool> in_g2(n + 1, false);
  for (const int j : g2) in_g2[j] = true;
  for (const int i : g1) {
    for (const int j : g2) {
      if (!in_g2[j] || nodes.distance(i, j) >= s.formation.d_k) continue;
      if (single_channel_rate_bps(s, rc, nodes, i, j) < s.formation.r_min) continue;
      // j is in G2, so its hop is the BS and i -> j cannot close a cycle; checked all the same.
      if (!can_relay(status, hops, i, j) || !relay_allowed(s, nodes, i, j)) continue;
      hops.link(i).next_hop = j;
      in_g2[j] = false;
      break;
    }
  }
  return decide_with_hops(s, status, current, hops, std::move(scores));
}

std::unique_ptr<FormationStrategy> make_eda_nf_strategy() { return std::make_unique<EdaNf>(); }

}  // namespace skyweave
