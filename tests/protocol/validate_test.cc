// The checks of a sample itself (validate.h): each reason for each message type, on samples that
// differ from a valid one in one field.
#include "common/protocol/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/formation/strategy.h"
#include "common/protocol/formation_msg.h"

namespace skyweave {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// N = 2 layered: o_i has 9 + 2 (N - 1) = 11 features, a_i 2 components.
Config learning_config() {
  return parse_config("uavs:\n  count: 2\nlearn:\n  algo: layered\n", "t.yaml");
}

template <class T, class F>
Rejection with(const T& valid, const SampleRules& r, F change) {
  T t = valid;
  change(t);
  return validate(t, r);
}

TEST(Validate, RulesOfALearningRunKnowTheShapes) {
  const Config c = learning_config();
  const SampleRules r = sample_rules(c, "r");
  EXPECT_EQ(r.obs_dim, 11);
  EXPECT_EQ(r.act_dim, 2);
  const Config scripted = parse_config("uavs:\n  count: 2\n", "t.yaml");
  EXPECT_EQ(sample_rules(scripted, "r").obs_dim, 0);
}

TEST(Validate, Action) {
  const Config c = learning_config();
  const SampleRules r = sample_rules(c, "r");
  msg::UavAction a;
  a.run_id() = "r";
  a.uav(2);
  a.ax(1.0);
  a.ay(-1.0);
  a.hop(-1);
  EXPECT_EQ(validate(a, r), std::nullopt);
  EXPECT_EQ(with(a, r, [](auto& x) { x.run_id() = "q"; }), "wrong_run");
  EXPECT_EQ(with(a, r, [](auto& x) { x.uav(0); }), "unknown_uav");
  EXPECT_EQ(with(a, r, [](auto& x) { x.uav(3); }), "unknown_uav");
  EXPECT_EQ(with(a, r, [](auto& x) { x.ax(kNan); }), "non_finite");
  EXPECT_EQ(with(a, r, [](auto& x) { x.ay(-1.0001); }), "out_of_range");
  EXPECT_EQ(with(a, r, [](auto& x) { x.hop(2); }), std::nullopt);  // a UAV of the run
  EXPECT_EQ(with(a, r, [](auto& x) { x.hop(3); }), "out_of_range");
  EXPECT_EQ(with(a, r, [](auto& x) { x.hop(-2); }), "out_of_range");
}

TEST(Validate, Status) {
  const Config c = learning_config();
  const SampleRules r = sample_rules(c, "r");
  msg::Status s;
  s.run_id() = "r";
  s.uav(1);
  s.x(1000.0);  // the area's edge
  s.y(-1000.0);
  s.buffer_bits(40'000'000);  // D_max
  s.energy_j(0.0);
  s.hop(0);
  EXPECT_EQ(validate(s, r), std::nullopt);
  EXPECT_EQ(with(s, r, [](auto& x) { x.run_id() = ""; }), "wrong_run");
  EXPECT_EQ(with(s, r, [](auto& x) { x.uav(7); }), "unknown_uav");
  EXPECT_EQ(with(s, r, [](auto& x) { x.energy_j(std::numeric_limits<double>::infinity()); }),
            "non_finite");
  EXPECT_EQ(with(s, r, [](auto& x) { x.x(1000.5); }), "out_of_range");
  EXPECT_EQ(with(s, r, [](auto& x) { x.buffer_bits(40'000'001); }), "out_of_range");
  EXPECT_EQ(with(s, r, [](auto& x) { x.buffer_bits(-1); }), "out_of_range");
  EXPECT_EQ(with(s, r, [](auto& x) { x.covered_gu_bits(-1); }), "out_of_range");
  EXPECT_EQ(with(s, r, [](auto& x) { x.energy_j(-0.5); }), "out_of_range");
  EXPECT_EQ(with(s, r, [](auto& x) { x.hop(3); }), "out_of_range");
  // The BS's report age is now - sent_ns in int64: 2^63 would overflow it.
  EXPECT_EQ(with(s, r, [](auto& x) { x.sent_ns(std::uint64_t{1} << 63); }), "out_of_range");
  EXPECT_EQ(with(s, r, [](auto& x) { x.sent_ns((std::uint64_t{1} << 63) - 1); }), std::nullopt);
}

TEST(Validate, Observation) {
  const Config c = learning_config();
  const SampleRules r = sample_rules(c, "r");
  msg::Observation o;
  o.run_id() = "r";
  o.uav(1);
  o.features() = std::vector<float>(11, 0.0F);
  EXPECT_EQ(validate(o, r), std::nullopt);
  EXPECT_EQ(with(o, r, [](auto& x) { x.uav(3); }), "unknown_uav");
  EXPECT_EQ(with(o, r, [](auto& x) { x.reward(kNan); }), "non_finite");
  EXPECT_EQ(with(o, r, [](auto& x) { x.features()[4] = std::nanf(""); }), "non_finite");
  EXPECT_EQ(with(o, r, [](auto& x) { x.features().pop_back(); }), "out_of_range");
  EXPECT_EQ(with(o, r, [](auto& x) { x.y(-2000.0); }), "out_of_range");
  // A run without learning sends no features and checks no length.
  const Config scripted = parse_config("uavs:\n  count: 2\n", "t.yaml");
  EXPECT_EQ(with(o, sample_rules(scripted, "r"), [](auto& x) { x.features().clear(); }),
            std::nullopt);
}

TEST(Validate, ProposalPolicyAndExperience) {
  const Config c = learning_config();
  const SampleRules r = sample_rules(c, "r");
  msg::Proposal p;
  p.run_id() = "r";
  p.uav(2);
  p.obs() = std::vector<float>(11, 0.5F);
  EXPECT_EQ(validate(p, r), std::nullopt);
  EXPECT_EQ(with(p, r, [](auto& x) { x.bo_ay(std::nanf("")); }), "non_finite");
  EXPECT_EQ(with(p, r, [](auto& x) { x.actor_ax(1.5F); }), "out_of_range");
  EXPECT_EQ(with(p, r, [](auto& x) { x.obs().push_back(0.0F); }), "out_of_range");

  msg::Policy w;
  w.run_id() = "r";
  w.uav(1);
  w.actor() = {0.5F, -0.5F};
  EXPECT_EQ(validate(w, r), std::nullopt);
  EXPECT_EQ(with(w, r, [](auto& x) { x.uav(0); }), "unknown_uav");
  EXPECT_EQ(with(w, r, [](auto& x) { x.critic() = {std::numeric_limits<float>::infinity()}; }),
            "non_finite");

  msg::Experience e;
  e.run_id() = "r";
  e.uav(1);
  e.obs() = std::vector<float>(11, 0.0F);
  e.next_obs() = std::vector<float>(11, 0.0F);
  e.action() = {-1.0F, 1.0F};
  EXPECT_EQ(validate(e, r), std::nullopt);
  EXPECT_EQ(with(e, r, [](auto& x) { x.next_obs().pop_back(); }), "out_of_range");
  EXPECT_EQ(with(e, r, [](auto& x) { x.action() = {0.0F, 0.0F, 0.0F}; }), "out_of_range");
  EXPECT_EQ(with(e, r, [](auto& x) { x.reward(std::nanf("")); }), "non_finite");
  EXPECT_EQ(with(e, r, [](auto& x) { x.action()[0] = -1.01F; }), "out_of_range");
}

TEST(Validate, FormationIsReadOnlyWhenItKeepsTheRules) {
  const Config c = learning_config();
  const SampleRules r = sample_rules(c, "r");
  // 1 -> 2 -> BS as the non_coop strategy would channel it.
  FormationDecision d;
  d.formation = Formation(2);
  d.formation.link(1).next_hop = 2;
  d.formation.link(1).channels = channel_bit(1);
  d.formation.link(2).channels = channel_bit(2);
  d.scores = {{0.0, 0.0}, {0.0, 0.0}};
  const msg::FormationUpdate f = formation_update(d, "r", 0, 0);
  Formation checked(2);
  EXPECT_EQ(validate(f, r, &checked), std::nullopt);
  EXPECT_EQ(checked.next_hop(1), 2);
  EXPECT_EQ(with(f, r, [](auto& x) { x.run_id() = "q"; }), "wrong_run");
  // A cycle 1 -> 2 -> 1.
  EXPECT_EQ(with(f, r, [](auto& x) { x.next_hop()[1] = 1; }), "bad_formation");
  // UAV 2 receiving and sending on channel 1 breaks eq. (1).
  EXPECT_EQ(with(f, r, [](auto& x) { x.channels()[1] = x.channels()[0]; }), "bad_formation");
}

TEST(Validate, SlotOrder) {
  EXPECT_EQ(slot_order({1, 4}, {1, 4}), std::nullopt);
  EXPECT_EQ(slot_order({1, 3}, {1, 4}), "stale_slot");
  EXPECT_EQ(slot_order({0, 199}, {1, 0}), "stale_slot");
  EXPECT_EQ(slot_order({1, 5}, {1, 4}), "future_slot");
  EXPECT_EQ(slot_order({2, 0}, {1, 4}), "future_slot");
}

msg::Metrics slot_rows(std::uint32_t first_slot, int slots, int uavs) {
  msg::Metrics m;
  m.run_id() = "r";
  m.source() = "env";
  m.kind(msg::MetricsKind::SLOT);
  m.slot(first_slot);
  for (int k = 0; k < slots; ++k) {
    for (int i = 1; i <= uavs; ++i) {
      msg::SlotRow row;
      row.slot(first_slot + static_cast<std::uint32_t>(k));
      row.uav(static_cast<std::uint16_t>(i));
      m.rows().push_back(row);
    }
  }
  return m;
}

TEST(Validate, MetricsRowsOfWholeSlotsFromTheEnvOnly) {
  const Config c = parse_config("uavs:\n  count: 2\nepisode:\n  slots: 10\n", "t.yaml");
  const SampleRules r = sample_rules(c, "r");
  const msg::Metrics rows = slot_rows(3, 2, 2);
  EXPECT_EQ(validate(rows, r), std::nullopt);
  EXPECT_EQ(with(rows, r, [](auto& m) { m.run_id() = "x"; }), "wrong_run");
  EXPECT_EQ(with(rows, r, [](auto& m) { m.source() = "uav 1"; }), "wrong_source");
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows().pop_back(); }), "out_of_range");  // half a slot
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows().clear(); }), "out_of_range");
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows()[1].uav(1); }), "out_of_range");  // order
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows()[3].slot(9); }), "out_of_range");
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows()[0].uav(3); }), "unknown_uav");
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows()[2].reward(kNan); }), "non_finite");
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows()[2].next_hop(3); }), "out_of_range");
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows()[0].next_hop(1); }), "out_of_range");  // itself
  EXPECT_EQ(with(rows, r, [](auto& m) { m.rows()[0].sent_bits(-1); }), "out_of_range");
  // Slot 9 is the episode's last; 10 does not exist.
  EXPECT_EQ(validate(slot_rows(9, 1, 2), r), std::nullopt);
  EXPECT_EQ(validate(slot_rows(10, 1, 2), r), "out_of_range");
}

TEST(Validate, MetricsEpisodeRowsAndFinalFigures) {
  const Config c = parse_config("uavs:\n  count: 2\nepisode:\n  slots: 10\n", "t.yaml");
  const SampleRules r = sample_rules(c, "r");
  msg::Metrics e;
  e.run_id() = "r";
  e.source() = "env";
  e.kind(msg::MetricsKind::EPISODE);
  e.episode_row().reward_uav() = {1.0, 2.0};
  e.episode_row().slots(10);
  e.episode_row().completion_slot(-1);
  EXPECT_EQ(validate(e, r), std::nullopt);
  EXPECT_EQ(with(e, r, [](auto& m) { m.episode_row().reward_uav().push_back(0.0); }),
            "out_of_range");
  EXPECT_EQ(with(e, r, [](auto& m) { m.episode_row().reward_uav()[1] = kNan; }), "non_finite");
  EXPECT_EQ(with(e, r, [](auto& m) { m.episode_row().slots(11); }), "out_of_range");
  EXPECT_EQ(with(e, r, [](auto& m) { m.episode_row().slots(0); }), "out_of_range");
  EXPECT_EQ(with(e, r, [](auto& m) { m.episode_row().completion_slot(-2); }), "out_of_range");
  EXPECT_EQ(with(e, r, [](auto& m) { m.episode_row().delivered_bits(-5); }), "out_of_range");
  EXPECT_EQ(with(e, r, [](auto& m) { m.source() = "bs"; }), "wrong_source");
  msg::Metrics final;
  final.run_id() = "r";
  final.source() = "uav 2";
  final.kind(msg::MetricsKind::FINAL);
  msg::Sample s;
  s.name() = "planner_us";
  s.values({1.0, 2.0});
  final.samples().push_back(s);
  EXPECT_EQ(validate(final, r), std::nullopt);  // any role's final figures
  EXPECT_EQ(with(final, r, [](auto& m) { m.samples()[0].values()[1] = kNan; }), "non_finite");
  EXPECT_EQ(with(final, r, [](auto& m) { m.kind(static_cast<msg::MetricsKind>(9)); }),
            "out_of_range");
}

}  // namespace
}  // namespace skyweave
