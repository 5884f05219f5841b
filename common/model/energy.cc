#include "common/model/energy.h"

#include <algorithm>
#include <cmath>

namespace skyweave {

double propulsion_power_w(const Propulsion& p, double v) {
  const double v2 = v * v;
  const double v0_2 = p.hover_induced_velocity_mps * p.hover_induced_velocity_mps;
  const double blade = p.blade_profile_w * (1.0 + 3.0 * v2 / (p.tip_speed_mps * p.tip_speed_mps));
  const double induced =
      p.induced_w * std::sqrt(std::sqrt(1.0 + v2 * v2 / (4.0 * v0_2 * v0_2)) - v2 / (2.0 * v0_2));
  const double parasite = 0.5 * p.fuselage_drag_ratio * p.air_density_kgpm3 * p.rotor_solidity *
                          p.rotor_disc_area_m2 * v2 * v;
  return blade + induced + parasite;
}

double slot_energy_j(const Scenario& s, const RadioConstants& rc, double speed_mps,
                     bool sent_bits) {
  const double hover_w = propulsion_power_w(s.propulsion, 0.0);
  double e = propulsion_power_w(s.propulsion, speed_mps) * s.slot.fly_s +
             hover_w * (s.slot.sense_s + s.slot.offload_s);
  if (sent_bits) e += rc.uav_tx_w * s.slot.offload_s;
  return e;
}

void account_energy(const Scenario& s, const RadioConstants& rc, WorldState& w) {
  for (std::size_t i = 0; i < w.uavs.size(); ++i) {
    UavState& u = w.uavs[i];
    UavSlotOutcome& out = w.last[i];
    if (!u.alive()) {
      out.energy_j = 0.0;
      continue;
    }
    const double e = slot_energy_j(s, rc, out.speed_mps, out.sent_bits > 0);
    out.energy_j = std::min(e, u.battery_j);
    u.battery_j -= out.energy_j;
  }
}

}  // namespace skyweave
