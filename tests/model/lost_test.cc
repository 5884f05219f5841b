// A lost UAV (UavState::lost, set by the env in realtime: docs/protocol.md "Clocks") hovers on
// hover energy, senses nothing, sends nothing and receives nothing; what it holds, and what the
// UAVs that relay through it hold, stays aboard. Paper defaults (sense_test.cc and offload_test.cc
// work out the rates used here): H = 100 m, t_s = 1.5 s, t_o = 1 s, 23 dBm, B = 1 MHz, -90 dBm.
#include <gtest/gtest.h>

#include <cmath>

#include "common/model/offload.h"
#include "common/model/sense.h"
#include "common/model/slot.h"
#include "tests/model/test_scene.h"

namespace skyweave {
namespace {

using testing::scene;

// sum_m W_m + sum_i D_i + delivered: the conservation invariant's left side (docs/model.md).
std::int64_t bits_in_the_system(const WorldState& w) {
  std::int64_t total = w.delivered_bits;
  for (std::int64_t b : w.gu_remaining_bits) total += b;
  for (const UavState& u : w.uavs) total += u.buffer_bits;
  return total;
}

void offload_from(const Scenario& s, WorldState& w) {
  std::vector<std::int64_t> start;
  for (const UavState& u : w.uavs) start.push_back(u.buffer_bits);
  offload(s, radio_constants(s), start, w);
}

TEST(Lost, ALostUavSensesNothingAndLeavesItsGuToAnother) {
  // GU at (30, 40), UAVs at (0, 0) and (60, 80): both 50 m away horizontally, the same rate,
  // floor(1.5 s * 11.1499 Mbit/s) = 16724792 bit. The tie goes to UAV 1; lost, it competes for
  // nothing and UAV 2 takes the GU.
  Scenario s = scene({{0, 0}, {60, 80}}, {{30, 40}}, 1'000'000'000);
  s.uavs.buffer_bits = 1'000'000'000;
  WorldState w = initial_state(s);
  WorldState answering = w;
  sense(s, radio_constants(s), answering);
  EXPECT_EQ(answering.last[0].sensed_bits, 16'724'792);  // the control: UAV 1 wins the tie
  EXPECT_EQ(answering.last[1].sensed_bits, 0);

  w.uavs[0].lost = true;
  sense(s, radio_constants(s), w);
  EXPECT_EQ(w.last[0].sensed_bits, 0);
  EXPECT_EQ(w.last[0].served_gu, -1);
  EXPECT_EQ(w.uavs[0].buffer_bits, 0);
  EXPECT_EQ(w.last[1].sensed_bits, 16'724'792);
  EXPECT_EQ(w.gu_remaining_bits[0], 1'000'000'000 - 16'724'792);
  EXPECT_EQ(bits_in_the_system(w), 1'000'000'000);
}

// UAV 1 at (-500, -500) -> UAV 2 at (-300, -500) on channel 1, UAV 2 -> BS on channel 2; UAV 1
// holds 5 Mbit, UAV 2 is full (40 Mbit). Answering, UAV 2 sends 3034787 bit to the BS and UAV 1
// as many to UAV 2 (offload_test.cc, ARelayTakesWhatItsOwnSendingFreesThisSlot).
WorldState relay_chain(const Scenario& s) {
  WorldState w = initial_state(s);
  w.formation.link(1) = {2, channel_bit(1)};
  w.formation.link(2) = {kBaseStation, channel_bit(2)};
  w.uavs[0].buffer_bits = 5'000'000;
  w.uavs[1].buffer_bits = s.uavs.buffer_bits;
  return w;
}

TEST(Lost, ALostRelayReceivesNothingAndItsChildKeepsItsData) {
  const Scenario s = scene({{-500, -500}, {-300, -500}}, {});
  WorldState w = relay_chain(s);
  w.uavs[1].lost = true;
  offload_from(s, w);
  EXPECT_EQ(w.last[0].sent_bits, 0);
  EXPECT_EQ(w.last[1].sent_bits, 0);
  EXPECT_EQ(w.last[1].received_bits, 0);
  EXPECT_EQ(w.uavs[0].buffer_bits, 5'000'000);
  EXPECT_EQ(w.uavs[1].buffer_bits, 40'000'000);
  EXPECT_EQ(w.delivered_bits, 0);
  EXPECT_EQ(w.last[0].link_rate_bps, 0.0);  // an idle link: no rate, no interference
}

TEST(Lost, ALostChildSendsNothingWhileItsRelayStillDelivers) {
  const Scenario s = scene({{-500, -500}, {-300, -500}}, {});
  WorldState w = relay_chain(s);
  w.uavs[0].lost = true;
  offload_from(s, w);
  EXPECT_EQ(w.last[0].sent_bits, 0);
  EXPECT_EQ(w.uavs[0].buffer_bits, 5'000'000);
  EXPECT_EQ(w.last[1].sent_bits, 3'034'787);
  EXPECT_EQ(w.last[1].received_bits, 0);
  EXPECT_EQ(w.uavs[1].buffer_bits, 40'000'000 - 3'034'787);
  EXPECT_EQ(w.delivered_bits, 3'034'787);
  EXPECT_EQ(bits_in_the_system(w), 45'000'000);
}

TEST(Lost, ALostUavHoversOnHoverEnergyAndCarriesOnWhenItAnswersAgain) {
  // One UAV at (0, 0) holding 5 Mbit, straight to the BS on channel 1; a GU at (30, 40).
  Scenario s = scene({{0, 0}}, {{30, 40}}, 1'000'000'000);
  s.uavs.buffer_bits = 1'000'000'000;
  WorldState w = initial_state(s);
  w.formation.link(1) = {kBaseStation, channel_bit(1)};
  w.uavs[0].buffer_bits = 5'000'000;
  const std::int64_t total = 1'000'000'000 + 5'000'000;
  const RadioConstants rc = radio_constants(s);

  // Slot 0, lost, with a full-speed action that must not be flown: it stays at (0, 0), senses
  // and sends nothing, and pays P(0) tau = (79.86 + 88.63) W * 5 s = 842.45 J, no transmit energy.
  w.uavs[0].lost = true;
  step_slot(s, rc, {Action{1.0, 0.0}}, w);
  EXPECT_EQ(w.uavs[0].position.x, 0.0);
  EXPECT_EQ(w.uavs[0].position.y, 0.0);
  EXPECT_EQ(w.last[0].speed_mps, 0.0);
  EXPECT_EQ(w.last[0].sensed_bits, 0);
  EXPECT_EQ(w.last[0].sent_bits, 0);
  EXPECT_EQ(w.uavs[0].buffer_bits, 5'000'000);
  EXPECT_NEAR(w.last[0].energy_j, 842.45, 1e-9);
  EXPECT_NEAR(w.uavs[0].battery_j, 300'000.0 - 842.45, 1e-9);
  EXPECT_EQ(bits_in_the_system(w), total);

  // Slot 1, answering again and hovering: it senses 16724792 bit and sends the U2B link's
  // floor(1 s * 3.9217 Mbit/s) = 3921728 bit of its start-of-slot 5 Mbit (offload_test.cc);
  // 5000000 + 16724792 - 3921728 = 17803064 bit aboard. Energy: 842.45 J + 23 dBm * 1 s.
  w.uavs[0].lost = false;
  step_slot(s, rc, {Action{}}, w);
  EXPECT_EQ(w.last[0].sensed_bits, 16'724'792);
  EXPECT_EQ(w.last[0].sent_bits, 3'921'728);
  EXPECT_EQ(w.uavs[0].buffer_bits, 17'803'064);
  EXPECT_EQ(w.delivered_bits, 3'921'728);
  EXPECT_NEAR(w.last[0].energy_j, 842.45 + testing::watt(23.0), 1e-9);
  EXPECT_EQ(bits_in_the_system(w), total);
}

}  // namespace
}  // namespace skyweave
