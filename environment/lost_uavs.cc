#include "environment/lost_uavs.h"

#include <algorithm>
#include <cmath>

namespace skyweave {

int lost_after_slots(const ClockConfig& clock) {
  if (clock.mode != ClockMode::kRealtime) return 0;
  // The relative margin keeps a ratio such as 0.3 / 0.1 = 3.0000000000000004 at 3 slots.
  const double slots = std::ceil(clock.lost_ms / clock.slot_ms * (1.0 - 1e-12));
  return std::max(1, static_cast<int>(slots));
}

LostUavs::LostUavs(const ClockConfig& clock, int uavs)
    : after_slots_(lost_after_slots(clock)), missed_in_a_row_(uavs, 0), lost_(uavs, false) {}

const std::vector<bool>& LostUavs::on_slot(const std::vector<bool>& missed) {
  for (std::size_t i = 0; i < lost_.size(); ++i) {
    missed_in_a_row_[i] = missed[i] ? missed_in_a_row_[i] + 1 : 0;
    lost_[i] = after_slots_ > 0 && missed_in_a_row_[i] >= after_slots_;
  }
  return lost_;
}

void LostUavs::count_stranded(const WorldState& w) {
  std::int64_t stranded = 0;
  for (std::size_t i = 0; i < lost_.size(); ++i) {
    if (!lost_[i]) continue;
    ++lost_uav_slots_;
    stranded += w.uavs[i].buffer_bits;
  }
  stranded_bits_max_ = std::max(stranded_bits_max_, stranded);
}

}  // namespace skyweave
