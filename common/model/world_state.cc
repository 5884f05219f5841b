#include "common/model/world_state.h"

namespace skyweave {

WorldState initial_state(const Scenario& s) {
  WorldState w;
  w.uavs.resize(s.uavs.count);
  for (int i = 0; i < s.uavs.count; ++i) {
    w.uavs[i].position = s.uavs.start[i];
    w.uavs[i].battery_j = s.uavs.battery_j;
  }
  w.gu_remaining_bits.reserve(s.gus.size());
  for (const auto& gu : s.gus) w.gu_remaining_bits.push_back(gu.data_bits);
  w.formation = Formation(s.uavs.count);
  w.last.resize(s.uavs.count);
  return w;
}

}  // namespace skyweave
