// The dynamic-NF baseline (dynamic_nf.h): cost only, margin 0.1, d_k = 500 m.
#include "common/formation/dynamic_nf.h"

#include <gtest/gtest.h>

#include "tests/formation/formation_test_util.h"

namespace skyweave {
namespace {

using formation_test::hops_of;
using formation_test::scene;
using formation_test::uav;

TEST(DynamicNf, CostGradientBuildsAMultiHopChain) {
  // A line, 400 m apart (1 and 3 are 800 m apart, not neighbours). Costs (energy 0, lambda 1):
  // c_1 = 9e6, c_2 = 5e6, c_3 = 1e6.
  //   1: only neighbour 2, 9e6 > 5e6 * 1.1 = 5.5e6 -> 1 -> 2.
  //   2: neighbours 1 and 3, cheapest 3, 5e6 > 1.1e6 -> 2 -> 3.
  //   3: only neighbour 2, 1e6 < 5.5e6 -> BS.
  const Scenario s = scene(3, 3);
  const std::vector<UavStatus> st = {uav(1, {0, 0}, 9'000'000, 0.0),
                                     uav(2, {400, 0}, 5'000'000, 0.0),
                                     uav(3, {800, 0}, 1'000'000, 0.0)};
  const FormationDecision d = DynamicNf().decide(s, st, Formation(3));
  EXPECT_EQ(hops_of(d.formation), (std::vector<int>{2, 3, 0}));
  EXPECT_EQ(d.formation.check(3), std::nullopt);
}

TEST(DynamicNf, RelayCloserStopsThePingPongOfCoLocatedUavs) {
  // Two UAVs at one point, UAV 1 with 10 Mbit (c_1 = 500 + 1e7), UAV 2 empty (c_2 = 500):
  // c_1 > 1.1 c_2 and d_12 = 0 < d_k, so `any` relays 1 -> 2 (and next slot, the data at 2, back).
  // Under `closer` UAV 2 is not nearer the BS than UAV 1: both to the BS.
  Scenario s = scene(2, 3);
  const std::vector<UavStatus> st{uav(1, {0, 0}, 10'000'000), uav(2, {0, 0}, 0)};
  EXPECT_EQ(hops_of(DynamicNf().decide(s, st, Formation(2)).formation), (std::vector<int>{2, 0}));
  s.formation.relay = FormationParams::Relay::kCloser;
  EXPECT_EQ(hops_of(DynamicNf().decide(s, st, Formation(2)).formation), (std::vector<int>{0, 0}));
}

TEST(DynamicNf, MarginKeepsNearlyEqualCostsOnTheBs) {
  // c_1 = 1.05e6, c_2 = 1e6: 1.05e6 < 1e6 * 1.1 = 1.1e6, so no link.
  const Scenario s = scene(2, 3);
  const std::vector<UavStatus> st = {uav(1, {0, 0}, 1'050'000, 0.0),
                                     uav(2, {100, 0}, 1'000'000, 0.0)};
  EXPECT_EQ(hops_of(DynamicNf().decide(s, st, Formation(2)).formation), (std::vector<int>{0, 0}));
  // With margin 0 it links: 1.05e6 > 1e6.
  Scenario s0 = s;
  s0.formation.dynamic_margin = 0.0;
  EXPECT_EQ(hops_of(DynamicNf().decide(s0, st, Formation(2)).formation), (std::vector<int>{2, 0}));
}

TEST(DynamicNf, DeadNeighbourIsSkippedForTheNextCheapest) {
  // Cheapest neighbour of 1 is the dead UAV 2 (c = 0); the next, 3 (c = 1e6), is taken.
  const Scenario s = scene(3, 3);
  const std::vector<UavStatus> st = {uav(1, {0, 0}, 9'000'000, 0.0),
                                     uav(2, {100, 0}, 0, 0.0, 0, false),
                                     uav(3, {0, 100}, 1'000'000, 0.0)};
  const FormationDecision d = DynamicNf().decide(s, st, Formation(3));
  EXPECT_EQ(hops_of(d.formation), (std::vector<int>{3, 0, 0}));
}

}  // namespace
}  // namespace skyweave
