#include "common/model/scenario.h"

#include <cmath>

#include "common/math/elementary.h"

namespace skyweave {

double dbm_to_watt(double dbm) { return math::pow(10.0, dbm / 10.0) * 1e-3; }

RadioConstants radio_constants(const Scenario& s) {
  constexpr double kSpeedOfLight = 299'792'458.0;
  const double wavelength_term = kSpeedOfLight / (4.0 * M_PI * s.radio.carrier_hz);
  return RadioConstants{
      .beta0 = wavelength_term * wavelength_term,
      .noise_w = dbm_to_watt(s.radio.noise_dbm),
      .uav_tx_w = dbm_to_watt(s.uavs.tx_power_dbm),
      .gu_tx_w = dbm_to_watt(s.radio.gu_tx_power_dbm),
      .min_g2u_snr = math::pow(10.0, s.coverage.min_snr_db / 10.0),
  };
}

}  // namespace skyweave
