#include "common/model/sense.h"

#include <algorithm>
#include <cmath>

#include "common/model/radio.h"

namespace skyweave {

bool in_coverage(const Scenario& s, const RadioConstants& rc, Vec2 uav, Vec2 gu) {
  // Squared distances first: this runs for every (UAV, GU) pair of every slot.
  const Vec2 d = uav - gu;
  const double horizontal_sq = d.x * d.x + d.y * d.y;
  if (horizontal_sq > s.coverage.radius_m * s.coverage.radius_m) return false;
  const double distance = std::sqrt(horizontal_sq + s.uavs.altitude_m * s.uavs.altitude_m);
  return snr(s, rc, rc.gu_tx_w, distance) >= rc.min_g2u_snr;
}

std::int64_t covered_gu_bits(const Scenario& s, const RadioConstants& rc, const WorldState& w,
                             Vec2 uav) {
  std::int64_t sum = 0;
  for (std::size_t m = 0; m < s.gus.size(); ++m) {
    if (w.gu_remaining_bits[m] > 0 && in_coverage(s, rc, uav, s.gus[m].position)) {
      sum += w.gu_remaining_bits[m];
    }
  }
  return sum;
}

namespace {

struct Pick {
  int gu = -1;
  double rate_bps = 0.0;
};

// The strongest covered GU with data: the highest G2U rate (equal GU powers, so the nearest);
// ties go to the lower GU index.
Pick strongest_gu(const Scenario& s, const RadioConstants& rc, const WorldState& w, Vec2 uav) {
  Pick best;
  for (std::size_t m = 0; m < s.gus.size(); ++m) {
    if (w.gu_remaining_bits[m] <= 0 || !in_coverage(s, rc, uav, s.gus[m].position)) continue;
    const double rate = g2u_rate_bps(s, rc, uav, s.gus[m].position);
    if (rate > best.rate_bps) best = {static_cast<int>(m), rate};
  }
  return best;
}

}  // namespace

void sense(const Scenario& s, const RadioConstants& rc, WorldState& w) {
  const std::size_t n = w.uavs.size();
  std::vector<Pick> picks(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (w.uavs[i].serving()) picks[i] = strongest_gu(s, rc, w, w.uavs[i].position);
  }
  for (std::size_t i = 0; i < n; ++i) {
    UavSlotOutcome& out = w.last[i];
    out.served_gu = -1;
    out.sensed_bits = 0;
    out.sensing_cut_by_buffer = false;
    const Pick& p = picks[i];
    if (p.gu < 0) continue;
    bool wins = true;  // one UAV per GU: the higher rate, then the lower id
    for (std::size_t j = 0; j < n && wins; ++j) {
      if (j == i || picks[j].gu != p.gu) continue;
      wins = p.rate_bps > picks[j].rate_bps || (p.rate_bps == picks[j].rate_bps && i < j);
    }
    if (!wins) continue;
    UavState& u = w.uavs[i];
    const auto link_bits = static_cast<std::int64_t>(std::floor(s.slot.sense_s * p.rate_bps));
    const std::int64_t free_bits = s.uavs.buffer_bits - u.buffer_bits;
    const std::int64_t bits = std::min({link_bits, w.gu_remaining_bits[p.gu], free_bits});
    out.served_gu = p.gu;
    out.sensed_bits = bits;
    out.sensing_cut_by_buffer = free_bits < std::min(link_bits, w.gu_remaining_bits[p.gu]);
    u.buffer_bits += bits;
    w.gu_remaining_bits[p.gu] -= bits;
  }
}

}  // namespace skyweave
