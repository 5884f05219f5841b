#include "common/model/radio.h"

#include <algorithm>
#include <cmath>

#include "common/math/elementary.h"

namespace skyweave {

double NodePositions::distance_sq(int a, int b) const {
  const Vec2 pa = a == kBaseStation ? bs : uav[a - 1];
  const Vec2 pb = b == kBaseStation ? bs : uav[b - 1];
  const double dz = (a == kBaseStation ? bs_height_m : uav_height_m) -
                    (b == kBaseStation ? bs_height_m : uav_height_m);
  const double dx = pa.x - pb.x, dy = pa.y - pb.y;
  return dx * dx + dy * dy + dz * dz;
}

double NodePositions::distance(int a, int b) const { return std::sqrt(distance_sq(a, b)); }

NodePositions node_positions(const Scenario& s, const std::vector<Vec2>& uav_positions) {
  return NodePositions{s.bs.position, s.bs.height_m, s.uavs.altitude_m, uav_positions};
}

namespace {
double path_gain(const Scenario& s, const RadioConstants& rc, double distance_m) {
  return rc.beta0 *
         math::pow(std::max(distance_m, s.radio.near_field_m), -s.radio.path_loss_exponent);
}
// beta0 d^-alpha from the squared distance; the paper's alpha = 2 needs neither sqrt nor pow,
// which is most of the cost of the O(N^2 K) interference sum.
double path_gain_sq(const Scenario& s, const RadioConstants& rc, double distance_sq) {
  const double alpha = s.radio.path_loss_exponent;
  distance_sq = std::max(distance_sq, s.radio.near_field_m * s.radio.near_field_m);
  return alpha == 2.0 ? rc.beta0 / distance_sq : rc.beta0 * math::pow(distance_sq, -0.5 * alpha);
}
}  // namespace

double snr(const Scenario& s, const RadioConstants& rc, double tx_power_w, double distance_m) {
  return tx_power_w * path_gain(s, rc, distance_m) / rc.noise_w;
}

double g2u_rate_bps(const Scenario& s, const RadioConstants& rc, Vec2 uav, Vec2 gu) {
  const double d = distance_3d(uav, s.uavs.altitude_m, gu, 0.0);
  return s.radio.bandwidth_hz * math::log2(1.0 + snr(s, rc, rc.gu_tx_w, d));
}

double single_channel_rate_bps(const Scenario& s, const RadioConstants& rc,
                               const NodePositions& nodes, int sender, int receiver) {
  const double d = nodes.distance(sender, receiver);
  return s.radio.bandwidth_hz * math::log2(1.0 + snr(s, rc, rc.uav_tx_w, d));
}

std::vector<double> link_rates_bps(const Scenario& s, const RadioConstants& rc,
                                   const NodePositions& nodes, const Formation& formation,
                                   const std::vector<bool>& active) {
  const int n = formation.uav_count();
  std::vector<double> rates(n, 0.0);
  for (int i = 1; i <= n; ++i) {
    const Link& li = formation.link(i);
    if (!active[i - 1] || li.channels == 0) continue;
    const int j = li.next_hop;
    const double per_channel_w = rc.uav_tx_w / channel_count(li.channels);
    const double signal = per_channel_w * path_gain_sq(s, rc, nodes.distance_sq(i, j));
    for (int k = 1; k <= s.radio.subchannels; ++k) {
      if (!has_channel(li.channels, k)) continue;
      double interference = 0.0;  // I_{j,i}^k of eq. (2)
      for (int m = 1; m <= n; ++m) {
        const Link& lm = formation.link(m);
        if (m == i || !active[m - 1] || !has_channel(lm.channels, k)) continue;
        interference +=
            rc.uav_tx_w / channel_count(lm.channels) * path_gain_sq(s, rc, nodes.distance_sq(m, j));
      }
      rates[i - 1] += s.radio.bandwidth_hz * math::log2(1.0 + signal / (rc.noise_w + interference));
    }
  }
  return rates;
}

}  // namespace skyweave
