#include "common/model/reward.h"

#include "common/model/energy.h"

namespace skyweave {

void reward(const Scenario& s, WorldState& w) {
  constexpr double kMbit = 1e6;
  const double energy_scale = propulsion_power_w(s.propulsion, 0.0) * s.slot.total_s();
  const std::size_t n = w.uavs.size();
  const double d_min_sq = s.safety.d_min_m * s.safety.d_min_m;
  for (std::size_t i = 0; i < n; ++i) {
    int close = 0;
    for (std::size_t j = 0; j < n; ++j) {
      // Equal altitude: the horizontal distance is the 3-D distance. Squared, to spare the
      // O(N^2) square roots.
      const Vec2 d = w.uavs[i].position - w.uavs[j].position;
      if (j != i && d.x * d.x + d.y * d.y < d_min_sq) ++close;
    }
    UavSlotOutcome& out = w.last[i];
    const bool counted = s.reward.transmission == RewardWeights::Transmission::kHop ||
                         w.formation.next_hop(static_cast<int>(i) + 1) == kBaseStation;
    out.safety_violations = close;
    out.reward = s.reward.g1 * (-out.energy_j / energy_scale) +
                 s.reward.g2 * (counted ? static_cast<double>(out.sent_bits) / kMbit : 0.0) +
                 s.reward.g3 * (static_cast<double>(out.sensed_bits) / kMbit) -
                 s.safety.penalty * close;
  }
}

}  // namespace skyweave
