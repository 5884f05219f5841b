// EDA-NF (paper Algorithm 1, eq. 12-13; eda_nf.h).
#include "common/formation/eda_nf.h"

#include <gtest/gtest.h>

#include "tests/formation/formation_test_util.h"

namespace skyweave {
namespace {

using formation_test::channels_of;
using formation_test::chans;
using formation_test::hops_of;
using formation_test::scene;
using formation_test::uav;

// UAV 1 near the BS and empty, UAV 2 far west with 1 Mbit, UAV 3 between them with 40 Mbit.
//   d_10 = sqrt(400^2 + 400^2 + 75^2) = 570.64 m, o_10 = 6.46247 Mbit/s, D_1 = 0:     0 s
//   d_20 = sqrt(1800^2 + 100^2 + 75^2) = 1804.34 m, o_20 = 3.28099 Mbit/s: 1e6 / o = 0.30479 s
//   d_30 = sqrt(700^2 + 700^2 + 75^2) = 992.79 m, o_30 = 4.89742 Mbit/s: 4e7 / o = 8.16756 s
//   b_1 = 0 - (0.30479 + 8.16756) / 2 = -4.23617; b_2 = 0.30479 - 8.16756 / 2 = -3.77899;
//   b_3 = 8.16756 - 0.30479 / 2 = 8.01516 > b_o = 5.
// G1 = {3}; G2 = {1, 2} by cost ascending: c_1 = 500 < c_2 = 500 + 1e6.
// d_31 = sqrt(300^2 + 300^2) = 424.26 m < d_k = 500 and the U2U rate 1e6 log2(1 + 2.83898e7 /
// 424.26^2) = 7.31 Mbit/s >= r_min = 1 Mbit/s: 3 -> 1, 1 -> BS, 2 -> BS.
std::vector<UavStatus> heavy_far_scene() {
  return {uav(1, {600, 600}, 0), uav(2, {-800, 900}, 1'000'000), uav(3, {300, 300}, 40'000'000)};
}

TEST(EdaNf, LinksHeavyFarUavToLightNearNeighbour) {
  const Scenario s = scene(3, 3);
  const FormationDecision d = EdaNf().decide(s, heavy_far_scene(), Formation(3));
  EXPECT_NEAR(d.scores.balance[0], -4.23617, 1e-5);
  EXPECT_NEAR(d.scores.balance[1], -3.77899, 1e-5);
  EXPECT_NEAR(d.scores.balance[2], 8.01516, 1e-5);
  EXPECT_EQ(hops_of(d.formation), (std::vector<int>{0, 0, 1}));
  // Channels by cost c_3 = 4e7 + 500 > c_2 > c_1: 3 -> 1 takes channel 1; 2 -> BS takes 2 (on 1
  // the BS would hear UAV 3); 1 -> BS: 1 receives on 1 and the BS on 2, so 3. None left over.
  EXPECT_EQ(channels_of(d.formation),
            (std::vector<ChannelMask>{chans({3}), chans({2}), chans({1})}));
  EXPECT_EQ(d.formation.check(3), std::nullopt);
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(d.formation.version, 1u);
}

TEST(EdaNf, KeepsFormationWhenNobodyExceedsThreshold) {
  const Scenario s = scene(3, 3);
  const EdaNf eda;
  Formation current = eda.decide(s, heavy_far_scene(), Formation(3)).formation;
  current.version = 7;
  // Next slot UAV 3 is down to 1 Mbit and the others are empty: t_3 = 1e6 / 4.89742e6 = 0.20419 s,
  // b_3 = 0.20419, b_1 = b_2 = -0.10209; every |b_i| <= 5 and d_31 = 424 m < 500: keep.
  auto st = heavy_far_scene();
  st[1].buffer_bits = 0;
  st[2].buffer_bits = 1'000'000;
  const FormationDecision d = eda.decide(s, st, current);
  EXPECT_FALSE(d.changed);
  EXPECT_TRUE(d.formation.same_links(current));
  EXPECT_EQ(d.formation.version, 7u);
  EXPECT_NEAR(d.scores.balance[2], 0.20419, 1e-5);
}

TEST(EdaNf, HoldHopsReassignsTheSubChannelsOfAKeptFormation) {
  // K = 1. Formed while UAV 1 (600, 600) had 1 Mbit and UAV 2 (-800, 900) none: both to the BS
  // (b_1 = 1e6 / 6.46247e6 = 0.15474, b_2 = -0.15474: G1 empty), UAV 1 takes the one channel
  // (UAVs with data first), UAV 2 gets none. Next slot UAV 1 is empty and UAV 2 has 1 Mbit:
  // b_2 = 1e6 / 3.28099e6 = 0.30479, b_1 = -0.30479, both within b_o = 5 and no U2U link: kept.
  Scenario s = scene(2, 1);
  const std::vector<UavStatus> first{uav(1, {600, 600}, 1'000'000), uav(2, {-800, 900}, 0)};
  const std::vector<UavStatus> next{uav(1, {600, 600}, 0), uav(2, {-800, 900}, 1'000'000)};
  const Formation formed = EdaNf().decide(s, first, Formation(2)).formation;
  ASSERT_EQ(channels_of(formed), (std::vector<ChannelMask>{chans({1}), 0}));
  // links: kept as it is, so UAV 2 waits without a channel until the next re-forming.
  const FormationDecision kept = EdaNf().decide(s, next, formed);
  EXPECT_FALSE(kept.changed);
  EXPECT_EQ(channels_of(kept.formation), (std::vector<ChannelMask>{chans({1}), 0}));
  // hops: the hops kept (both to the BS), the channel goes to UAV 2, the one with data.
  s.formation.hold = FormationParams::Hold::kHops;
  const FormationDecision hops = EdaNf().decide(s, next, formed);
  EXPECT_EQ(hops_of(hops.formation), (std::vector<int>{0, 0}));
  EXPECT_EQ(channels_of(hops.formation), (std::vector<ChannelMask>{0, chans({1})}));
  EXPECT_TRUE(hops.changed);
  EXPECT_EQ(hops.formation.version, formed.version + 1);
}

TEST(EdaNf, RelayCloserKeepsCoLocatedUavsFromRelayingThroughEachOther) {
  // heavy_far_scene with UAV 1 moved onto UAV 3 at (300, 300): b_3 = 8.17 - 0.30 / 2 > 5 still
  // puts 3 in G1, and the lightest of G2 is UAV 1 (c_1 = 500). Under `any`, 3 -> 1 over d = 0 (the
  // near field: 24.76 Mbit/s >= r_min). Under `closer`, 1 is not nearer the BS than 3 (the same
  // distance) and UAV 2 is 1253 m away (>= d_k): 3 goes to the BS.
  Scenario s = scene(3, 3);
  auto st = heavy_far_scene();
  st[0].position = {300, 300};
  EXPECT_EQ(hops_of(EdaNf().decide(s, st, Formation(3)).formation), (std::vector<int>{0, 0, 1}));
  s.formation.relay = FormationParams::Relay::kCloser;
  EXPECT_EQ(hops_of(EdaNf().decide(s, st, Formation(3)).formation), (std::vector<int>{0, 0, 0}));
  // The scene as it was (UAV 1 at (600, 600), 570.6 m from the BS against UAV 3's 992.8 m):
  // 1 is nearer, so `closer` keeps Algorithm 1's 3 -> 1.
  EXPECT_EQ(hops_of(EdaNf().decide(s, heavy_far_scene(), Formation(3)).formation),
            (std::vector<int>{0, 0, 1}));
}

TEST(EdaNf, BrokenLinkForcesReforming) {
  const Scenario s = scene(3, 3);
  const EdaNf eda;
  const Formation current = eda.decide(s, heavy_far_scene(), Formation(3)).formation;
  // UAV 3 flew to (100, 100): d_31 = sqrt(500^2 + 500^2) = 707.1 m >= d_k = 500, and with 1 Mbit
  // left nobody exceeds b_o. The broken link alone re-forms: everyone to the BS.
  auto st = heavy_far_scene();
  st[1].buffer_bits = 0;
  st[2] = uav(3, {100, 100}, 1'000'000);
  ASSERT_FALSE(eda_nf_must_reform(s, heavy_far_scene(), current, {0.0, 0.0, 0.0}));
  const FormationDecision d = eda.decide(s, st, current);
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(hops_of(d.formation), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(d.formation.version, current.version + 1);
  EXPECT_EQ(d.formation.check(3), std::nullopt);
}

TEST(EdaNf, NeverFormedFormationIsFormedEvenWhenBalanced) {
  // Version 0 has no channels yet: form it (everyone to the BS, one channel each).
  const Scenario s = scene(2, 3);
  const FormationDecision d =
      EdaNf().decide(s, {uav(1, {0, 0}, 0), uav(2, {100, 0}, 0)}, Formation(2));
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(d.formation.version, 1u);
  EXPECT_EQ(hops_of(d.formation), (std::vector<int>{0, 0}));
  EXPECT_EQ(channels_of(d.formation), (std::vector<ChannelMask>{chans({1}), chans({2})}));
}

TEST(EdaNf, RateBelowRminKeepsHeavyUavOnBs) {
  // The same scene with r_min = 8 Mbit/s > 7.31 Mbit/s of 3 -> 1: no relay qualifies.
  Scenario s = scene(3, 3);
  s.formation.r_min = 8e6;
  const FormationDecision d = EdaNf().decide(s, heavy_far_scene(), Formation(3));
  EXPECT_EQ(hops_of(d.formation), (std::vector<int>{0, 0, 0}));
}

TEST(EdaNf, DeadRelayForcesReformingAndIsNotChosen) {
  const Scenario s = scene(3, 3);
  const EdaNf eda;
  const Formation current = eda.decide(s, heavy_far_scene(), Formation(3)).formation;
  auto st = heavy_far_scene();
  st[0].alive = false;  // the relay's battery ran out
  const FormationDecision d = eda.decide(s, st, current);
  // 3 still has b_3 > b_o, but UAV 2 (the only one left in G2) is 1253 m away: BS.
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(hops_of(d.formation), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(d.formation.link(1).channels, 0u);
}

}  // namespace
}  // namespace skyweave
