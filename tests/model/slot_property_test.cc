// Property test of docs/model.md: over random scenes, random actions and every formation
// strategy, the conservation invariant holds exactly (bits are integers), no buffer exceeds D_max,
// no UAV leaves the area, batteries never gain energy, and every formation satisfies eq. (1)
// without a relay cycle; and with UAVs lost at random, a lost UAV neither moves nor gains or loses
// a bit.
#include <gtest/gtest.h>

#include "bs_agent/formation_service.h"
#include "common/formation/strategy.h"
#include "common/util/rng.h"
#include "environment/environment.h"

namespace skyweave {
namespace {

Scenario random_scene(Rng& rng, const std::string& strategy) {
  Scenario s;
  s.formation.strategy = strategy;
  s.uavs.count = 1 + static_cast<int>(rng.below(6));
  s.radio.subchannels = 1 + static_cast<int>(rng.below(4));
  // Small buffers and batteries so that full buffers and empty batteries occur.
  s.uavs.buffer_bits = 2'000'000 + static_cast<std::int64_t>(rng.below(20'000'000));
  s.uavs.battery_j = 5'000.0 + rng.uniform(0.0, 40'000.0);
  s.formation.buffer_threshold_bits = s.uavs.buffer_bits / 2;
  s.formation.b_o = rng.uniform(0.0, 3.0);
  s.formation.d_k = rng.uniform(200.0, 1500.0);
  const double half = rng.uniform(200.0, 1000.0);  // a smaller area packs UAVs and GUs together
  s.area = {-half, half, -half, half};
  s.bs.position = {half, half};
  for (int i = 0; i < s.uavs.count; ++i) {
    s.uavs.start.push_back({rng.uniform(-half, half), rng.uniform(-half, half)});
  }
  const int gus = 1 + static_cast<int>(rng.below(20));
  for (int m = 0; m < gus; ++m) {
    s.gus.push_back({{rng.uniform(-half, half), rng.uniform(-half, half)},
                     1 + static_cast<std::int64_t>(rng.below(30'000'000))});
  }
  s.episode_slots = 60;
  return s;
}

// Steps 25 random scenes per strategy and checks the invariants after every slot; with
// `lost_probability` > 0 each UAV is also lost for a slot with that probability, and a lost UAV
// must then keep its position and its buffer exactly. Returns the slots stepped.
int step_random_scenes(Rng& rng, double lost_probability) {
  int slots = 0;
  for (const std::string& strategy : formation_strategy_names()) {
    if (strategy == "learned") continue;  // takes its hops from actions
    for (int scene = 0; scene < 25; ++scene) {
      const Scenario s = random_scene(rng, strategy);
      Environment env(s);
      FormationService bs(s);
      const std::int64_t workload = s.total_workload_bits();
      std::vector<double> battery(s.uavs.count, s.uavs.battery_j);
      while (!env.episode_over()) {
        const FormationDecision& d = bs.decide(env.status_reports());
        EXPECT_FALSE(d.formation.check(s.radio.subchannels).has_value())
            << strategy << ": " << *d.formation.check(s.radio.subchannels);
        env.apply_formation(d.formation);
        std::vector<Action> actions(s.uavs.count);
        for (auto& a : actions) a = {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
        std::vector<bool> lost(s.uavs.count, false);
        if (lost_probability > 0.0) {
          for (int i = 0; i < s.uavs.count; ++i) lost[i] = rng.uniform(0.0, 1.0) < lost_probability;
          env.mark_lost(lost);
        }
        const WorldState before = env.state();
        env.step(actions);
        ++slots;

        const WorldState& w = env.state();
        std::int64_t total = w.delivered_bits;
        for (std::int64_t b : w.gu_remaining_bits) {
          EXPECT_GE(b, 0);
          total += b;
        }
        for (int i = 0; i < s.uavs.count; ++i) {
          const UavState& u = w.uavs[i];
          total += u.buffer_bits;
          EXPECT_GE(u.buffer_bits, 0);
          EXPECT_LE(u.buffer_bits, s.uavs.buffer_bits) << strategy << " uav " << i + 1;
          EXPECT_TRUE(s.area.contains(u.position)) << strategy << " uav " << i + 1;
          EXPECT_LE(u.battery_j, battery[i]);
          EXPECT_GE(u.battery_j, 0.0);
          battery[i] = u.battery_j;
          if (!lost[i]) continue;
          // Lost: hovered, and nothing came aboard or left.
          EXPECT_EQ(u.position.x, before.uavs[i].position.x) << strategy << " uav " << i + 1;
          EXPECT_EQ(u.position.y, before.uavs[i].position.y) << strategy << " uav " << i + 1;
          EXPECT_EQ(u.buffer_bits, before.uavs[i].buffer_bits) << strategy << " uav " << i + 1;
        }
        EXPECT_EQ(total, workload) << strategy << " slot " << w.slot;
        if (::testing::Test::HasFailure()) return slots;
      }
    }
  }
  return slots;
}

TEST(SlotProperty, InvariantsHoldOverRandomSlotsForEveryStrategy) {
  Rng rng(20261212);
  EXPECT_GE(step_random_scenes(rng, 0.0), 1000);
}

TEST(SlotProperty, InvariantsHoldWithUavsLostAtRandom) {
  Rng rng(20260601);
  EXPECT_GE(step_random_scenes(rng, 0.3), 1000);
}

}  // namespace
}  // namespace skyweave
