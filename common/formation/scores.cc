#include "common/formation/scores.h"

#include "common/model/radio.h"

namespace skyweave {

double direct_offload_delay_s(const Scenario& s, const UavStatus& u) {
  if (!u.alive || u.buffer_bits <= 0) return 0.0;
  // Only UAV u and the BS matter for o_{u,0}: a one-UAV node set keeps the id mapping trivial.
  const NodePositions nodes = node_positions(s, {u.position});
  const double rate = single_channel_rate_bps(s, radio_constants(s), nodes, 1, kBaseStation);
  return static_cast<double>(u.buffer_bits) / rate;
}

std::vector<double> load_balance_coefficients(const Scenario& s,
                                              const std::vector<UavStatus>& status) {
  const int n = static_cast<int>(status.size());
  std::vector<double> delay(n);
  for (int i = 0; i < n; ++i) delay[i] = direct_offload_delay_s(s, status[i]);
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) {
    // Summed afresh per i (not total - delay[i]) so b_i is exactly the formula, bit for bit.
    double others = 0.0;
    for (int j = 0; j < n; ++j) {
      if (j != i) others += delay[j];
    }
    b[i] = delay[i] - (n > 1 ? others / (n - 1) : 0.0);
  }
  return b;
}

std::vector<double> formation_costs(const Scenario& s, const std::vector<UavStatus>& status) {
  std::vector<double> c;
  c.reserve(status.size());
  for (const UavStatus& u : status) {
    c.push_back(u.energy_j + s.formation.lambda * static_cast<double>(u.buffer_bits) +
                static_cast<double>(u.covered_gu_bits));
  }
  return c;
}

FormationScores formation_scores(const Scenario& s, const std::vector<UavStatus>& status) {
  return FormationScores{formation_costs(s, status), load_balance_coefficients(s, status)};
}

}  // namespace skyweave
