// Stage 5 of the slot (common/model/reward.h): R_i = g1 R_e + g2 R_d + g3 R_s - mu #close with
// R_e = -e_hat_i / (P(0) tau), R_d and R_s in Mbit. Paper defaults: g1 = 0.1, g2 = g3 = 1,
// mu = 1 per neighbour closer than d_min = 20 m, P(0) tau = 168.49 W * 5 s = 842.45 J.
#include "common/model/reward.h"

#include <gtest/gtest.h>

#include "tests/model/test_scene.h"

namespace skyweave {
namespace {

using testing::scene;

TEST(Reward, WeighsEnergyDeliveredAndSensedBits) {
  const Scenario s = scene({{0, 0}}, {});
  WorldState w = initial_state(s);
  w.last[0].energy_j = 842.45;
  w.last[0].sent_bits = 2'000'000;
  w.last[0].sensed_bits = 3'000'000;
  reward(s, w);
  // 0.1 * (-842.45 / 842.45) + 1 * 2 + 1 * 3 = 4.9
  EXPECT_NEAR(w.last[0].reward, 4.9, 1e-12);
  EXPECT_EQ(w.last[0].safety_violations, 0);
}

TEST(Reward, TransmissionBsCountsOnlyTheBitsSentToTheBs) {
  Scenario s = scene({{0, 0}, {500, 0}}, {});
  WorldState w = initial_state(s);
  w.formation.link(1).next_hop = 2;  // UAV 1 relays through UAV 2, UAV 2 sends to the BS
  for (auto& out : w.last) out.energy_j = 842.45, out.sent_bits = 4'000'000;
  reward(s, w);
  // hop (the paper): both count their 4 Mbit: -0.1 + 4 = 3.9.
  EXPECT_NEAR(w.last[0].reward, 3.9, 1e-12);
  EXPECT_NEAR(w.last[1].reward, 3.9, 1e-12);
  // bs: UAV 1's U2U bits earn nothing: -0.1; UAV 2's U2B bits still 3.9.
  s.reward.transmission = RewardWeights::Transmission::kBs;
  reward(s, w);
  EXPECT_NEAR(w.last[0].reward, -0.1, 1e-12);
  EXPECT_NEAR(w.last[1].reward, 3.9, 1e-12);
}

TEST(Reward, SafetyPenaltyPerCloseNeighbour) {
  const Scenario s = scene({{0, 0}, {10, 0}, {0, 15}}, {});
  WorldState w = initial_state(s);
  for (auto& out : w.last) out.energy_j = 842.45;
  reward(s, w);
  // Pairs closer than 20 m: (1,2) 10 m, (1,3) 15 m, (2,3) 18.03 m: each UAV has 2 neighbours.
  for (const auto& out : w.last) EXPECT_EQ(out.safety_violations, 2);
  // R = g1 * (-842.45 / 842.45) - 2 * mu = -0.1 - 2.
  EXPECT_NEAR(w.last[0].reward, -2.1, 1e-12);
}

TEST(Reward, ExactlyTheMinimumDistanceIsSafe) {
  // 20 m apart is not closer than d_min = 20 m; nothing spent, sent or sensed: R = 0.
  const Scenario s = scene({{0, 0}, {20, 0}}, {});
  WorldState w = initial_state(s);
  reward(s, w);
  EXPECT_EQ(w.last[0].safety_violations, 0);
  EXPECT_EQ(w.last[1].safety_violations, 0);
  EXPECT_EQ(w.last[0].reward, 0.0);
}

}  // namespace
}  // namespace skyweave
