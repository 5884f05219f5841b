#include "common/model/radio.h"

#include <gtest/gtest.h>

#include "tests/model/test_scene.h"

namespace skyweave {
namespace {

using testing::shannon_bps;
using testing::watt;

TEST(Radio, ReferenceGainAt2GHz) {
  // beta0 = (c / (4 pi f_c))^2 = (0.0119283)^2 = 1.42285e-4, about -38.47 dB.
  EXPECT_NEAR(radio_constants(Scenario{}).beta0, 1.42285e-4, 1e-8);
  EXPECT_NEAR(10.0 * std::log10(radio_constants(Scenario{}).beta0), -38.468, 0.001);
}

TEST(Radio, G2uRateAtThreeDistances) {
  Scenario s;
  const RadioConstants rc = radio_constants(s);
  // UAV at H = 100 m above (0, 0). d^2 = 100^2 + h^2 for horizontal offsets h = 0, 100, 200.
  // h = 0: SNR = 0.199526 * 1.42285e-4 / (1e4 * 1e-12) = 2839.0, rate = 11.4717 Mbit/s.
  EXPECT_NEAR(g2u_rate_bps(s, rc, {0, 0}, {0, 0}), 11.4717e6, 1e2);
  EXPECT_NEAR(g2u_rate_bps(s, rc, {0, 0}, {0, 0}), shannon_bps(watt(23), 1e4), 1e-3);
  EXPECT_NEAR(g2u_rate_bps(s, rc, {0, 0}, {100, 0}), shannon_bps(watt(23), 2e4), 1e-3);
  EXPECT_NEAR(g2u_rate_bps(s, rc, {0, 0}, {120, 160}), shannon_bps(watt(23), 5e4), 1e-3);
}

TEST(Radio, U2bRateOnOneChannelAtThreeDistances) {
  Scenario s;
  const RadioConstants rc = radio_constants(s);
  // BS at (1000, 1000), antenna 25 m; UAVs at 100 m: vertical gap 75 m.
  const NodePositions nodes = node_positions(s, {{1000, 1000}, {1000, 0}, {0, 0}});
  // d^2 = 75^2 = 5625: SNR = 0.199526*1.42285e-4/(5625e-12) = 5047.2, rate = 12.3015 Mbit/s.
  EXPECT_NEAR(single_channel_rate_bps(s, rc, nodes, 1, 0), 12.3015e6, 1e2);
  EXPECT_NEAR(single_channel_rate_bps(s, rc, nodes, 1, 0), shannon_bps(watt(23), 5625), 1e-3);
  EXPECT_NEAR(single_channel_rate_bps(s, rc, nodes, 2, 0), shannon_bps(watt(23), 1e6 + 5625), 1e-3);
  EXPECT_NEAR(single_channel_rate_bps(s, rc, nodes, 3, 0), shannon_bps(watt(23), 2e6 + 5625), 1e-3);
}

TEST(Radio, SinrWithOneCoChannelInterferer) {
  Scenario s;
  s.uavs.count = 3;
  const RadioConstants rc = radio_constants(s);
  // UAV 1 at (1000, 0) -> BS on channel 1; UAV 2 at (0, 1000) -> UAV 3 at (0, 800) on channel 1
  // (no node on two links of channel 1, so eq. (1) holds), UAV 3 -> BS on channel 2.
  const NodePositions nodes = node_positions(s, {{1000, 0}, {0, 1000}, {0, 800}});
  Formation f(3);
  f.link(1) = {kBaseStation, channel_bit(1)};
  f.link(2) = {3, channel_bit(1)};
  f.link(3) = {kBaseStation, channel_bit(2)};
  ASSERT_FALSE(f.check(3).has_value());
  const std::vector<double> rates = link_rates_bps(s, rc, nodes, f, {true, true, true});

  const double p = watt(23), noise = watt(-90), b0 = testing::beta0_2ghz();
  // Link 1 -> BS: signal d^2 = 1000^2 + 75^2; interferer UAV 2 at BS: d^2 = 1000^2 + 75^2 too.
  // S/noise = I/noise = p b0 / (1005625 sigma^2) = 28.2310, SINR = 28.2310 / 29.2310 = 0.96579,
  // rate = log2(1.96579) = 0.975109 Mbit/s.
  const double s1 = p * b0 / (1e6 + 5625);
  EXPECT_NEAR(rates[0], 1e6 * std::log2(1.0 + s1 / (noise + s1)), 1e-3);
  EXPECT_NEAR(rates[0], 0.975109e6, 5);
  // Link 2 -> 3: signal d = 200 m; interferer UAV 1 at UAV 3: d^2 = 1000^2 + 800^2 (same height).
  const double s2 = p * b0 / 4e4, i2 = p * b0 / (1e6 + 64e4);
  EXPECT_NEAR(rates[1], 1e6 * std::log2(1.0 + s2 / (noise + i2)), 1e-3);
  // Link 3 -> BS alone on channel 2: interference-free.
  EXPECT_NEAR(rates[2], shannon_bps(p, 1e6 + 200 * 200 + 5625), 1e-3);

  // An idle interferer does not radiate: with UAV 2 inactive, link 1 is interference-free.
  const std::vector<double> quiet = link_rates_bps(s, rc, nodes, f, {true, false, true});
  EXPECT_NEAR(quiet[0], shannon_bps(p, 1e6 + 5625), 1e-3);
  EXPECT_EQ(quiet[1], 0.0);
}

TEST(Radio, PowerSplitsOverTheChannelsOfALink) {
  Scenario s;
  s.uavs.count = 1;
  const RadioConstants rc = radio_constants(s);
  const NodePositions nodes = node_positions(s, {{0, 0}});
  Formation f(1);
  f.link(1) = {kBaseStation, channel_bit(1) | channel_bit(3)};
  // Two channels at p/2 each: 2 * B log2(1 + (p/2) b0 / (d^2 sigma^2)), d^2 = 2e6 + 5625.
  const double expected = 2.0 * shannon_bps(watt(23) / 2.0, 2e6 + 5625);
  EXPECT_NEAR(link_rates_bps(s, rc, nodes, f, {true})[0], expected, 1e-3);
}

TEST(Radio, CoLocatedUavsLinkAtTheNearFieldDistance) {
  Scenario s;
  const RadioConstants rc = radio_constants(s);
  // UAVs 1 and 2 at one point, UAV 3 0.5 m away: the far-field gain would be infinite at d = 0;
  // below radio.near_field_m = 1 m the distance counts as 1 m: SNR = 0.199526 * 1.42285e-4 /
  // 1e-12 = 2.83899e7, rate = 1e6 log2(1 + 2.83899e7) = 24.7589 Mbit/s on one channel.
  const NodePositions nodes = node_positions(s, {{0, 0}, {0, 0}, {0.5, 0}});
  EXPECT_NEAR(single_channel_rate_bps(s, rc, nodes, 1, 2), 24.7589e6, 1e2);
  EXPECT_NEAR(single_channel_rate_bps(s, rc, nodes, 3, 2), shannon_bps(watt(23), 1.0), 1e-3);
  // On the full SINR path too: UAV 1 -> 2 on channel 1 alone, finite and equal to the 1 m rate.
  Formation f(3);
  f.link(1) = {2, channel_bit(1)};
  const auto rates = link_rates_bps(s, rc, nodes, f, {true, false, false});
  EXPECT_NEAR(rates[0], shannon_bps(watt(23), 1.0), 1e-3);
  // A larger near field: at 20 m, SNR = 2.83899e7 / 400 = 70974.8, rate = 16.1150 Mbit/s.
  s.radio.near_field_m = 20;
  EXPECT_NEAR(single_channel_rate_bps(s, rc, nodes, 1, 2), 16.1150e6, 1e2);
}

}  // namespace
}  // namespace skyweave
