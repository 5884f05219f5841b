// All formation strategies together: the registry, one scene where each decides differently,
// and a property test over random scenes (eq. 1, no cycle, no dead relay, versioning).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

#include "common/formation/strategy.h"
#include "common/util/rng.h"
#include "tests/formation/formation_test_util.h"

namespace skyweave {
namespace {

using formation_test::hops_of;
using formation_test::scene;
using formation_test::uav;

TEST(FormationStrategies, RegistryMakesEveryNamedStrategy) {
  for (const std::string& name : formation_strategy_names()) {
    const auto strategy = make_formation_strategy(name);
    ASSERT_NE(strategy, nullptr) << name;
    EXPECT_EQ(strategy->name(), name);
  }
  EXPECT_EQ(make_formation_strategy("no_such_strategy"), nullptr);
}

TEST(FormationStrategies, EachStrategyDecidesDifferentlyOnOneScene) {
  // BS at (1000, 1000). Energy 500 J each, no covered GUs, so c_i = 500 + D_i.
  //   UAV 1 (200, 300), 40 Mbit: d_10 = 1065.66 m, o_10 = 4.70040 Mbit/s, 8.50992 s
  //   UAV 2 (300, 500), 10 Mbit: d_20 = 863.50 m,  o_20 = 5.28818 Mbit/s, 1.89101 s
  //   UAV 3 (500, 500),  0 Mbit: d_30 = 711.07 m, 0 s
  //   d_12 = 223.6 m, d_13 = 360.6 m, d_23 = 200 m (all < d_k = 500).
  // non_coop: everyone to the BS.
  // buffer: only D_1 > 20 Mbit; 2 and 3 are light and closer to the BS; 2 is nearer: 1 -> 2.
  // eda_nf: b_1 = 8.50992 - 1.89101 / 2 = 7.56441 > 5, b_2 = 1.89101 - 8.50992 / 2 = -2.36395,
  //   b_3 = -5.20046: G1 = {1}, G2 by cost = (3: 500, 2: 1e7 + 500): 1 -> 3.
  // dynamic_nf: 1's cheapest neighbour 3, 4e7 + 500 > 1.1 * 500: 1 -> 3; 2's cheapest neighbour
  //   3, 1e7 + 500 > 550: 2 -> 3; 3's cheapest neighbour 2 costs more: BS.
  const Scenario s = scene(3, 3);
  const std::vector<UavStatus> st = {uav(1, {200, 300}, 40'000'000), uav(2, {300, 500}, 10'000'000),
                                     uav(3, {500, 500}, 0)};
  const std::map<std::string, std::vector<int>> expected = {{"non_coop", {0, 0, 0}},
                                                            {"buffer", {2, 0, 0}},
                                                            {"eda_nf", {3, 0, 0}},
                                                            {"dynamic_nf", {3, 3, 0}}};
  for (const auto& [name, hops] : expected) {
    const FormationDecision d = make_formation_strategy(name)->decide(s, st, Formation(3));
    EXPECT_EQ(hops_of(d.formation), hops) << name;
    EXPECT_EQ(d.formation.check(3), std::nullopt) << name;
  }
  const auto eda = make_formation_strategy("eda_nf")->decide(s, st, Formation(3));
  EXPECT_NEAR(eda.scores.balance[0], 7.56441, 1e-5);
}

// A random status report per UAV: positions anywhere in the area, a quarter of the buffers
// empty, about one UAV in seven dead.
std::vector<UavStatus> random_status(Rng& rng, int n) {
  std::vector<UavStatus> st;
  for (int i = 1; i <= n; ++i) {
    const Vec2 p{rng.uniform(-1000, 1000), rng.uniform(-1000, 1000)};
    const auto buffer = rng.uniform() < 0.25 ? 0 : static_cast<std::int64_t>(rng.uniform(0, 4e7));
    const auto covered = rng.uniform() < 0.5 ? 0 : static_cast<std::int64_t>(rng.uniform(0, 3e7));
    st.push_back(uav(i, p, buffer, rng.uniform(0, 2000), covered, rng.uniform() >= 0.15));
  }
  return st;
}

// What every decision must satisfy, whatever the strategy.
void expect_valid(const std::string& name, const Scenario& s, const std::vector<UavStatus>& st,
                  const Formation& current, const FormationDecision& d) {
  const Formation& f = d.formation;
  ASSERT_EQ(f.uav_count(), static_cast<int>(st.size())) << name;
  EXPECT_EQ(f.check(s.radio.subchannels), std::nullopt) << name;
  for (int i = 1; i <= f.uav_count(); ++i) {
    const int j = f.next_hop(i);
    if (j != kBaseStation) {
      EXPECT_TRUE(st[j - 1].alive) << name << ": relay " << j << " is dead";
    }
    if (!st[i - 1].alive) {
      EXPECT_EQ(j, kBaseStation) << name;
      EXPECT_EQ(f.link(i).channels, 0u) << name;
    }
  }
  const bool differs = current.uav_count() != f.uav_count() || !f.same_links(current);
  EXPECT_EQ(d.changed, differs) << name;
  EXPECT_EQ(f.version, current.version + (d.changed ? 1 : 0)) << name;
  EXPECT_EQ(d.scores.cost.size(), st.size()) << name;
  EXPECT_EQ(d.scores.balance.size(), st.size()) << name;
}

TEST(FormationStrategies, RandomScenesAlwaysGiveValidFormations) {
  Rng rng(20240611);
  std::map<std::string, int> relayed;  // decisions with at least one U2U hop, per strategy
  int eda_kept = 0, eda_changed = 0;   // EDA-NF's second decisions, by outcome
  for (int scene_no = 0; scene_no < 1000; ++scene_no) {
    const int n = 1 + static_cast<int>(rng.below(8));
    Scenario s = scene(n, 1 + static_cast<int>(rng.below(4)));
    s.formation.b_o = rng.uniform(0.5, 10.0);
    s.formation.d_k = rng.uniform(200.0, 1500.0);
    s.formation.dynamic_margin = rng.uniform(0.0, 0.5);
    const std::vector<UavStatus> first = random_status(rng, n);
    // The next slot: everyone moved up to 300 m, new buffers, maybe more dead.
    std::vector<UavStatus> second = random_status(rng, n);
    for (int i = 0; i < n; ++i) {
      second[i].position = {
          std::clamp(first[i].position.x + rng.uniform(-300, 300), -1000.0, 1000.0),
          std::clamp(first[i].position.y + rng.uniform(-300, 300), -1000.0, 1000.0)};
      second[i].alive = second[i].alive && first[i].alive;
    }
    for (const std::string& name : formation_strategy_names()) {
      SCOPED_TRACE("scene " + std::to_string(scene_no) + ", " + name);
      const auto strategy = make_formation_strategy(name);
      const FormationDecision d1 = strategy->decide(s, first, Formation(n));
      expect_valid(name, s, first, Formation(n), d1);
      const FormationDecision d2 = strategy->decide(s, second, d1.formation);
      expect_valid(name, s, second, d1.formation, d2);
      if (name == "eda_nf") ++(d2.changed ? eda_changed : eda_kept);
      // Pure: the same inputs give the same decision.
      const FormationDecision again = strategy->decide(s, second, d1.formation);
      EXPECT_TRUE(again.formation.same_links(d2.formation));
      EXPECT_EQ(again.formation.version, d2.formation.version);
      for (const Formation* f : {&d1.formation, &d2.formation}) {
        const auto h = hops_of(*f);
        if (std::any_of(h.begin(), h.end(), [](int j) { return j != kBaseStation; })) {
          ++relayed[name];
        }
      }
      if (testing::Test::HasFailure()) return;  // one broken scene is enough to read
    }
  }
  // The scenes do exercise relaying, or the property would hold vacuously.
  EXPECT_EQ(relayed["non_coop"], 0);
  EXPECT_GT(relayed["eda_nf"], 50);
  EXPECT_GT(relayed["buffer"], 50);
  EXPECT_GT(relayed["dynamic_nf"], 50);
  EXPECT_GT(eda_kept, 50);
  EXPECT_GT(eda_changed, 50);
}

}  // namespace
}  // namespace skyweave
