#include "common/model/slot.h"

#include <gtest/gtest.h>

#include "common/model/sense.h"
#include "tests/model/test_scene.h"

namespace skyweave {
namespace {

using testing::scene;
using testing::shannon_bps;
using testing::watt;

// Formation with every UAV on its own channel to the BS (K = 3 suffices for up to 3 UAVs).
Formation direct(int n) {
  Formation f(n);
  for (int i = 1; i <= n; ++i) f.link(i) = {kBaseStation, channel_bit(i)};
  return f;
}

WorldState hover_slot(const Scenario& s, WorldState w) {
  step_slot(s, radio_constants(s), std::vector<Action>(s.uavs.count), w);
  return w;
}

TEST(Slot, HoverSensesTheLinkLimitedBitsOfTheGuBelow) {
  // One UAV at (0, 0), one GU 50 m away (30, 40): d^2 = 100^2 + 50^2 = 12500.
  // s = floor(t_s B log2(1 + q b0 / (d^2 sigma^2))) = floor(1.5 * 11.15 Mbit/s) when neither
  // W_m nor the free buffer binds.
  Scenario s = scene({{0, 0}}, {{30, 40}}, 1'000'000'000);
  s.uavs.buffer_bits = 1'000'000'000;
  WorldState w = initial_state(s);
  w.formation = direct(1);
  w = hover_slot(s, w);
  const auto expected = static_cast<std::int64_t>(std::floor(1.5 * shannon_bps(watt(23), 12500)));
  EXPECT_EQ(w.last[0].sensed_bits, expected);
  EXPECT_EQ(w.gu_remaining_bits[0], 1'000'000'000 - expected);
  EXPECT_FALSE(w.last[0].sensing_cut_by_buffer);
  // Slot 0 starts with an empty buffer, so nothing is sent and the energy is P(0) tau.
  EXPECT_EQ(w.last[0].sent_bits, 0);
  EXPECT_NEAR(w.last[0].energy_j, 168.49 * 5.0, 1e-9);
}

TEST(Slot, SensingIsCappedByGuDataAndByFreeBuffer) {
  // 1.5 s * 11.15 Mbit/s = 16.7 Mbit of link; W = 5 Mbit binds.
  Scenario s = scene({{0, 0}}, {{30, 40}}, 5'000'000);
  WorldState w = initial_state(s);
  w.formation = direct(1);
  EXPECT_EQ(hover_slot(s, w).last[0].sensed_bits, 5'000'000);
  // Buffer holding D_max - 1 Mbit: only 1 Mbit fits, and the cut counts as an outage.
  Scenario big = scene({{0, 0}}, {{30, 40}}, 100'000'000);
  WorldState full = initial_state(big);
  full.formation = Formation(1);  // no channel: nothing leaves the buffer
  full.uavs[0].buffer_bits = big.uavs.buffer_bits - 1'000'000;
  const WorldState after = hover_slot(big, full);
  EXPECT_EQ(after.last[0].sensed_bits, 1'000'000);
  EXPECT_TRUE(after.last[0].sensing_cut_by_buffer);
  EXPECT_EQ(after.uavs[0].buffer_bits, big.uavs.buffer_bits);
}

TEST(Slot, SecondHoverSlotSendsAndPaysTransmitEnergy) {
  Scenario s = scene({{0, 0}}, {{30, 40}}, 5'000'000);
  WorldState w = initial_state(s);
  w.formation = direct(1);
  w = hover_slot(s, w);
  w = hover_slot(s, w);
  // U2B from (0, 0, 100) to (1000, 1000, 25) on one channel: d^2 = 2e6 + 75^2.
  const auto link = static_cast<std::int64_t>(std::floor(1.0 * shannon_bps(watt(23), 2e6 + 5625)));
  EXPECT_EQ(w.last[0].sent_bits, std::min<std::int64_t>(link, 5'000'000));
  EXPECT_EQ(w.delivered_bits, w.last[0].sent_bits);
  // e_hat = P(0) tau + p t_o = 842.45 + 0.199526 J.
  EXPECT_NEAR(w.last[0].energy_j, 842.45 + watt(23) * 1.0, 1e-9);
}

TEST(Slot, RelayForwardsNextSlotWhatItReceivedThisSlot) {
  // UAV 1 (far) relays through UAV 2; UAV 2 starts empty and has no GU in reach.
  Scenario s = scene({{-500, -500}, {-300, -500}}, {{-500, -450}}, 2'000'000);
  WorldState w = initial_state(s);
  w.formation = Formation(2);
  w.formation.link(1) = {2, channel_bit(1)};
  w.formation.link(2) = {kBaseStation, channel_bit(2)};
  w = hover_slot(s, w);  // slot 0: UAV 1 senses 2 Mbit, sends nothing (empty at slot start)
  EXPECT_EQ(w.last[0].sensed_bits, 2'000'000);
  EXPECT_EQ(w.last[0].sent_bits, 0);
  w = hover_slot(s, w);  // slot 1: 2 Mbit to UAV 2 (200 m U2U is far above 2 Mbit/s)
  EXPECT_EQ(w.last[0].sent_bits, 2'000'000);
  EXPECT_EQ(w.last[1].received_bits, 2'000'000);
  EXPECT_EQ(w.last[1].sent_bits, 0);  // UAV 2 had nothing at the start of slot 1
  EXPECT_EQ(w.delivered_bits, 0);
  w = hover_slot(s, w);  // slot 2: UAV 2 forwards to the BS (about 2.8 Mbit/s at 1.56 km)
  EXPECT_EQ(w.last[1].sent_bits, 2'000'000);
  EXPECT_EQ(w.delivered_bits, 2'000'000);
  EXPECT_TRUE(all_delivered(w));
  EXPECT_EQ(w.completion_slot, 2);
}

TEST(Slot, TwoUavsOnOneGuTheHigherRateWins) {
  // GU at (0, 0); UAV 1 at 100 m horizontal, UAV 2 right above: UAV 2 wins, UAV 1 senses nothing.
  Scenario s = scene({{100, 0}, {0, 0}}, {{0, 0}});
  WorldState w = initial_state(s);
  w.formation = direct(2);
  w = hover_slot(s, w);
  EXPECT_EQ(w.last[0].sensed_bits, 0);
  EXPECT_EQ(w.last[1].served_gu, 0);
  EXPECT_GT(w.last[1].sensed_bits, 0);
}

TEST(Slot, CoverageNeedsRadiusAndSnr) {
  Scenario s;
  const RadioConstants rc = radio_constants(s);
  EXPECT_TRUE(in_coverage(s, rc, {0, 0}, {250, 0}));
  EXPECT_FALSE(in_coverage(s, rc, {0, 0}, {250.001, 0}));
  // With a 40 dB threshold, SNR at d^2 = 1e4 is 2839 (34.5 dB): not covered even right below.
  s.coverage.min_snr_db = 40.0;
  EXPECT_FALSE(in_coverage(s, radio_constants(s), {0, 0}, {0, 0}));
}

TEST(Slot, FlyScalesLongActionsAndClampsToTheArea) {
  Scenario s = scene({{990, 0}}, {});
  WorldState w = initial_state(s);
  // (1, 1) is longer than 1: v = 20 (1, 1)/sqrt(2); 2.5 s -> 35.36 m each way, x clamped to 1000.
  step_slot(s, radio_constants(s), {Action{1.0, 1.0}}, w);
  EXPECT_DOUBLE_EQ(w.uavs[0].position.x, 1000.0);
  EXPECT_NEAR(w.uavs[0].position.y, 50.0 / std::sqrt(2.0), 1e-9);
}

TEST(Slot, SafetyPenaltyPerCloseNeighbour) {
  Scenario s = scene({{0, 0}, {10, 0}, {0, 15}}, {});
  WorldState w = initial_state(s);
  w = hover_slot(s, w);
  // Pairs closer than 20 m: (1,2) 10 m, (1,3) 15 m, (2,3) 18.03 m: each UAV has 2 neighbours.
  for (const auto& out : w.last) EXPECT_EQ(out.safety_violations, 2);
  // R = g1 * (-842.45 / 842.45) - 2 * mu = -0.1 - 2.
  EXPECT_NEAR(w.last[0].reward, -2.1, 1e-12);
}

TEST(Slot, EmptyBatteryStopsTheUav) {
  Scenario s = scene({{0, 0}}, {{0, 0}});
  s.uavs.battery_j = 100.0;  // less than one slot
  WorldState w = initial_state(s);
  w.formation = direct(1);
  w = hover_slot(s, w);
  EXPECT_DOUBLE_EQ(w.last[0].energy_j, 100.0);
  EXPECT_EQ(w.uavs[0].battery_j, 0.0);
  const std::int64_t buffered = w.uavs[0].buffer_bits;
  step_slot(s, radio_constants(s), {Action{1.0, 0.0}}, w);
  EXPECT_EQ(w.uavs[0].position, (Vec2{0, 0}));
  EXPECT_EQ(w.last[0].sensed_bits, 0);
  EXPECT_EQ(w.last[0].sent_bits, 0);
  EXPECT_EQ(w.uavs[0].buffer_bits, buffered);
}

}  // namespace
}  // namespace skyweave
