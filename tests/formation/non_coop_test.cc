// The non-cooperative baseline (non_coop.h).
#include "common/formation/non_coop.h"

#include <gtest/gtest.h>

#include "tests/formation/formation_test_util.h"

namespace skyweave {
namespace {

using formation_test::channels_of;
using formation_test::chans;
using formation_test::hops_of;
using formation_test::scene;
using formation_test::uav;

TEST(NonCoop, SendsEveryoneToBsEvenWhenARelayWouldHelp) {
  // The scene where EDA-NF relays 3 -> 1 (eda_nf_test.cc): non_coop keeps 3 on its U2B link.
  const Scenario s = scene(3, 3);
  const std::vector<UavStatus> st = {uav(1, {600, 600}, 0), uav(2, {-800, 900}, 1'000'000),
                                     uav(3, {300, 300}, 40'000'000)};
  const FormationDecision d = NonCoop().decide(s, st, Formation(3));
  EXPECT_EQ(hops_of(d.formation), (std::vector<int>{0, 0, 0}));
  // Cost order 3, 2, 1 (1 is idle and last anyway): channels 1, 2, 3 in that order.
  EXPECT_EQ(channels_of(d.formation),
            (std::vector<ChannelMask>{chans({3}), chans({2}), chans({1})}));
  EXPECT_EQ(d.formation.check(3), std::nullopt);
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(d.formation.version, 1u);
}

TEST(NonCoop, SameInputsGiveUnchangedDecisionAndVersion) {
  const Scenario s = scene(2, 3);
  const std::vector<UavStatus> st = {uav(1, {0, 0}, 2'000'000), uav(2, {500, 0}, 1'000'000)};
  const NonCoop nc;
  const FormationDecision first = nc.decide(s, st, Formation(2));
  const FormationDecision second = nc.decide(s, st, first.formation);
  EXPECT_FALSE(second.changed);
  EXPECT_EQ(second.formation.version, first.formation.version);
  EXPECT_TRUE(second.formation.same_links(first.formation));
}

TEST(NonCoop, DeadUavGetsNoChannel) {
  // K = 2: the dead UAV 1 would otherwise compete for the BS's two channels.
  const Scenario s = scene(3, 2);
  const std::vector<UavStatus> st = {uav(1, {0, 0}, 9'000'000, 500.0, 0, false),
                                     uav(2, {0, 0}, 1'000'000), uav(3, {0, 0}, 2'000'000)};
  const FormationDecision d = NonCoop().decide(s, st, Formation(3));
  EXPECT_EQ(channels_of(d.formation), (std::vector<ChannelMask>{0, chans({2}), chans({1})}));
}

}  // namespace
}  // namespace skyweave
