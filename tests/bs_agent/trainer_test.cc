#include "bs_agent/trainer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/learn/serialize.h"
#include "common/protocol/validate.h"
#include "common/util/streams.h"
#include "tests/bs_agent/experience_reports.h"

namespace skyweave {
namespace {

// Both parts of one slot, then the step; returns the step's flags.
Trainer::Step feed(Trainer& t, std::uint32_t episode, std::uint32_t slot, bool done = false) {
  EXPECT_EQ(t.accept(report(episode, slot, 1, done)), std::nullopt);
  EXPECT_EQ(t.accept(report(episode, slot, 2, done)), std::nullopt);
  EXPECT_TRUE(t.ready());
  return t.step();
}

// An episode of `slots` slots, the last one done.
void feed_episode(Trainer& t, std::uint32_t episode, int slots) {
  for (int s = 0; s < slots; ++s) feed(t, episode, static_cast<std::uint32_t>(s), s + 1 == slots);
}

// As the BS takes a report: validate.h's checks of the sample, then the trainer's of its slot.
std::optional<std::string> admit(Trainer& t, const Config& c, const msg::Experience& e) {
  if (const Rejection why = validate(e, sample_rules(c, "r"))) return std::string(*why);
  return t.accept(e);
}

std::optional<std::string> accept_modified(Trainer& t, void (*modify)(msg::Experience&)) {
  msg::Experience e = report(0, 0, 1);
  modify(e);
  return admit(t, config(), e);
}

TEST(Trainer, RejectsMalformedReports) {
  const Config c = config();
  Trainer t(c, 2);
  EXPECT_EQ(admit(t, c, report(0, 0, 0)), "unknown_uav");
  EXPECT_EQ(admit(t, c, report(0, 0, 3)), "unknown_uav");
  EXPECT_EQ(accept_modified(t, [](msg::Experience& e) { e.run_id() = "other"; }), "wrong_run");
  EXPECT_EQ(accept_modified(t, [](msg::Experience& e) { e.obs().pop_back(); }), "out_of_range");
  EXPECT_EQ(accept_modified(t, [](msg::Experience& e) { e.next_obs().push_back(0); }),
            "out_of_range");
  EXPECT_EQ(accept_modified(t, [](msg::Experience& e) { e.action().push_back(0); }),
            "out_of_range");
  EXPECT_EQ(accept_modified(t, [](msg::Experience& e) { e.obs()[3] = std::nanf(""); }),
            "non_finite");
  EXPECT_EQ(
      accept_modified(
          t, [](msg::Experience& e) { e.next_obs()[0] = std::numeric_limits<float>::infinity(); }),
      "non_finite");
  EXPECT_EQ(accept_modified(t, [](msg::Experience& e) { e.reward(std::nanf("")); }), "non_finite");
  EXPECT_EQ(accept_modified(t, [](msg::Experience& e) { e.action()[1] = -1.5F; }), "out_of_range");
  // Nothing rejected was kept: UAV 1's part of slot 0 is still free, and [-1, 1] is allowed.
  EXPECT_EQ(accept_modified(t,
                            [](msg::Experience& e) {
                              e.action() = std::vector<float>{-1, 1};
                            }),
            std::nullopt);
  EXPECT_FALSE(t.ready());
  EXPECT_EQ(t.accept(report(0, 0, 1)), "duplicate");
}

TEST(Trainer, RejectsSlotsOutsideTheWindow) {
  const Config c = config();
  Trainer t(c, 2);
  // Next is (0, 0); sync_every 3: a UAV acting at slot g needs the sync at 3 floor(g / 3) <= 0,
  // so it reports slots 0..2 at most; slot 3 may not arrive yet.
  EXPECT_EQ(t.accept(report(0, 3, 1)), "future_slot");
  EXPECT_EQ(t.accept(report(0, 2, 1)), std::nullopt);
  EXPECT_EQ(t.accept(report(1, 0, 1)), "future_slot");  // another episode
  EXPECT_EQ(t.accept(report(0, 2, 1)), "duplicate");
  feed(t, 0, 0);
  EXPECT_EQ(t.next(), (SlotId{0, 1}));
  EXPECT_EQ(t.accept(report(0, 0, 2)), "stale_slot");
  EXPECT_EQ(t.accept(report(0, 3, 2)), std::nullopt);  // now 2 ahead of slot 1
  EXPECT_EQ(t.accept(report(0, 4, 2)), "future_slot");
}

TEST(Trainer, ReadyOnlyWhenTheNextSlotIsComplete) {
  const Config c = config();
  Trainer t(c, 1);
  EXPECT_FALSE(t.ready());
  ASSERT_EQ(t.accept(report(0, 1, 1)), std::nullopt);
  ASSERT_EQ(t.accept(report(0, 1, 2)), std::nullopt);
  EXPECT_FALSE(t.ready());  // slot 1 complete, slot 0 not
  ASSERT_EQ(t.accept(report(0, 0, 2)), std::nullopt);
  EXPECT_FALSE(t.ready());
  ASSERT_EQ(t.accept(report(0, 0, 1)), std::nullopt);
  EXPECT_TRUE(t.ready());
  t.step();
  EXPECT_TRUE(t.ready());  // slot 1, already in
  t.step();
  EXPECT_FALSE(t.ready());
  EXPECT_EQ(t.next(), (SlotId{0, 2}));
  EXPECT_EQ(t.train_slot(), 2U);
}

TEST(Trainer, SyncsAtMultiplesOfSyncEveryAndAtEpisodeEnds) {
  const Config c = config();
  Trainer t(c, 3);
  // Episode 0, 5 slots: after slot s, g = s + 1 = 1 2 3 4 5; sync at g = 3 and at the end (5).
  const bool sync0[] = {false, false, true, false, true};
  for (std::uint32_t s = 0; s < 5; ++s) {
    const Trainer::Step step = feed(t, 0, s, s == 4);
    EXPECT_EQ(step.sync, sync0[s]) << "slot " << s;
    EXPECT_EQ(step.episode_end, s == 4) << "slot " << s;
  }
  EXPECT_EQ(t.version(), 2U);
  EXPECT_EQ(t.train_episodes(), 1);
  EXPECT_EQ(t.next(), (SlotId{1, 0}));
  // Episode 1, 4 slots: g = 6 7 8 9; sync at 6 (multiple of 3) and 9 (end, also a multiple).
  const bool sync1[] = {true, false, false, true};
  for (std::uint32_t s = 0; s < 4; ++s)
    EXPECT_EQ(feed(t, 1, s, s == 3).sync, sync1[s]) << "slot " << s;
  EXPECT_EQ(t.version(), 4U);
  EXPECT_EQ(t.train_slot(), 9U);
  EXPECT_EQ(t.next(), (SlotId{2, 0}));
}

TEST(Trainer, NextEpisodeSkipsEvaluations) {
  // 3 training episodes, 2 evaluations after each: T0 E E T1 E E T2 E E, so T1 is wire 3, T2
  // wire 6.
  const Config c = config("  eval_every: 1\n  eval_episodes: 2\n");
  Trainer t(c, 3);
  EXPECT_EQ(t.next(), (SlotId{0, 0}));
  feed_episode(t, 0, 2);
  EXPECT_EQ(t.next(), (SlotId{3, 0}));
  EXPECT_EQ(t.accept(report(1, 0, 1)), "stale_slot");  // an evaluation episode trains nothing
  feed_episode(t, 3, 2);
  EXPECT_EQ(t.next(), (SlotId{6, 0}));
  EXPECT_EQ(t.train_episodes(), 2);
}

TEST(Trainer, UpdatesStartOnceTheReplayHoldsABatch) {
  const Config c = config();
  Trainer t(c, 1);
  const std::uint64_t want[] = {0, 0, 0, 1, 2, 3};  // batch 4: from the 4th transition on
  for (std::uint32_t s = 0; s < 6; ++s) {
    feed(t, 0, s);
    EXPECT_EQ(t.updates(), want[s]) << "after slot " << s;
  }
}

TEST(Trainer, PolicyIsTaggedAndStartsAtTheSeededInit) {
  const Config c = config();
  Trainer t(c, 1);
  // Maddpg draws agent 0's actor, agent 0's critic, then agent 1's actor from
  // streams::network_init.
  Rng rng = streams::network_init(c.scenario.seed);
  learn::Mlp actor0({kObs, 8, 2}, learn::Output::kTanh),
      critic0({26, 8, 1}, learn::Output::kLinear), actor1({kObs, 8, 2}, learn::Output::kTanh);
  actor0.init_xavier(rng);
  critic0.init_xavier(rng);
  actor1.init_xavier(rng);
  const msg::Policy p1 = t.policy(1, "r"), p2 = t.policy(2, "r");
  EXPECT_EQ(p1.actor(), learn::mlp_to_floats(actor0));
  EXPECT_EQ(p2.actor(), learn::mlp_to_floats(actor1));
  EXPECT_TRUE(p1.critic().empty());  // layered: UAVs need no critic
  EXPECT_EQ(p1.run_id(), "r");
  EXPECT_EQ(p2.uav(), 2);
  EXPECT_EQ(p1.slot(), 0U);
  EXPECT_EQ(p1.version(), 0U);
  for (std::uint32_t s = 0; s < 4; ++s) feed(t, 0, s);  // g = 4, one sync at g = 3, one update
  const msg::Policy later = t.policy(1, "r");
  EXPECT_EQ(later.slot(), 4U);
  EXPECT_EQ(later.version(), 1U);
  EXPECT_NE(later.actor(), p1.actor());
}

TEST(Trainer, RealtimeKeepsLaterReportsUntilTheirTurn) {
  // UAVs do not wait for policies in realtime: reports from beyond the sync period and from the
  // next training episode arrive before the trainer is there (lockstep rejects both).
  const Config lockstep = config(), realtime = config("clock:\n  mode: realtime\n");
  Trainer l(lockstep, 2), t(realtime, 2);
  EXPECT_EQ(l.accept(report(0, 5, 1)), "future_slot");  // sync_every 3
  EXPECT_EQ(l.accept(report(1, 0, 1)), "future_slot");
  EXPECT_EQ(t.accept(report(0, 5, 1)), std::nullopt);
  EXPECT_EQ(t.accept(report(1, 0, 1)), std::nullopt);
  EXPECT_EQ(t.accept(report(1, 0, 2)), std::nullopt);
  EXPECT_EQ(t.accept(report(2, 0, 1)), "future_slot");    // the run has 2 training episodes
  EXPECT_EQ(t.accept(report(0, 200, 1)), "future_slot");  // episode.slots 200
  EXPECT_FALSE(t.ready());                                // slot 0 of episode 0 is not in
  feed_episode(t, 0, 2);  // episode 0 ends at slot 1: the kept slot 5 is never its turn
  EXPECT_EQ(t.next(), (SlotId{1, 0}));
  EXPECT_TRUE(t.ready());  // episode 1's first slot was kept across the episode's end
  t.step();
  EXPECT_EQ(t.next(), (SlotId{1, 1}));
}

TEST(Trainer, SlotWithAMissedPartIsLeftOutOfTraining) {
  const Config c = config("clock:\n  mode: realtime\n");
  Trainer t(c, 1), reference(c, 1);
  for (std::uint32_t s = 0; s < 4; ++s) feed(t, 0, s);  // batch 4: one update
  for (std::uint32_t s = 0; s < 4; ++s) feed(reference, 0, s);
  ASSERT_EQ(t.updates(), 1U);
  msg::Experience missed = report(0, 4, 2);
  missed.missed(true);
  ASSERT_EQ(t.accept(report(0, 4, 1)), std::nullopt);
  ASSERT_EQ(t.accept(missed), std::nullopt);
  ASSERT_TRUE(t.ready());
  t.step();
  EXPECT_EQ(t.skipped(), 1U);
  EXPECT_EQ(t.updates(), 1U);     // no update without a new transition
  EXPECT_EQ(t.train_slot(), 5U);  // but the slot is counted: the sync rule stays the UAVs'
  // Slot 5 then trains as the reference trains the same reports as its slot 4: the skipped slot
  // left the replay and the sampling generator as they were.
  feed(t, 0, 5);
  msg::Experience r1 = report(0, 5, 1), r2 = report(0, 5, 2);
  r1.slot(4);
  r2.slot(4);
  ASSERT_EQ(reference.accept(r1), std::nullopt);
  ASSERT_EQ(reference.accept(r2), std::nullopt);
  reference.step();
  EXPECT_EQ(t.updates(), 2U);
  EXPECT_EQ(t.policy(1, "r").actor(), reference.policy(1, "r").actor());
}

TEST(Trainer, BoMaddpgPolicyCarriesTheCritic) {
  const Config c = parse_config(
      "uavs:\n  count: 2\nlearn:\n  algo: bo_maddpg\n  actor_hidden: [8]\n  critic_hidden: [8]\n",
      "b.yaml");
  Trainer t(c, 1);
  // [format, 3 sizes, 26, 8, 1, linear] + 26 * 8 + 8 + 8 + 1 = 6 + 225 floats.
  EXPECT_EQ(t.policy(2, "r").critic().size(), 231U);
  EXPECT_EQ(t.policy(2, "r").actor().size(), 6U + 11 * 8 + 8 + 8 * 2 + 2);
}

TEST(Trainer, RestoredTrainerContinuesBitForBit) {
  const Config c = config();
  Trainer a(c, 3);
  feed_episode(a, 0, 6);  // 6 transitions, 3 updates
  const std::vector<std::uint8_t> payload = a.checkpoint();
  Trainer b(c, 3);
  b.restore(payload, "ckpt");
  EXPECT_EQ(b.next(), (SlotId{1, 0}));
  EXPECT_EQ(b.train_slot(), 6U);
  EXPECT_EQ(b.updates(), 3U);
  EXPECT_EQ(b.version(), a.version());
  feed_episode(a, 1, 4);
  feed_episode(b, 1, 4);
  // A fresh trainer fed episode 1's reports as its first episode: no replay, fewer updates.
  Trainer fresh(c, 3);
  for (std::uint32_t s = 0; s < 4; ++s) {
    msg::Experience e1 = report(1, s, 1, s == 3), e2 = report(1, s, 2, s == 3);
    e1.episode(0);
    e2.episode(0);
    ASSERT_EQ(fresh.accept(e1), std::nullopt);
    ASSERT_EQ(fresh.accept(e2), std::nullopt);
    fresh.step();
  }
  for (int i = 1; i <= 2; ++i) {
    const msg::Policy pa = a.policy(i, "r"), pb = b.policy(i, "r");
    EXPECT_EQ(pa.actor(), pb.actor()) << "uav " << i;  // exact float equality, element by element
    EXPECT_EQ(pa.slot(), 10U);
    EXPECT_EQ(pb.slot(), 10U);
    EXPECT_NE(fresh.policy(i, "r").actor(), pb.actor()) << "uav " << i;
  }
  EXPECT_EQ(a.updates(), 7U);  // transitions 4..10
  EXPECT_EQ(b.updates(), 7U);
  EXPECT_EQ(fresh.updates(), 1U);
}

TEST(Trainer, StartOfNamesTheEpisodeAfterTheLastTrainedOne) {
  // 5 training episodes, 3 evaluations after every 2: T0 T1 E E E T2 T3 E E E T4.
  const Config c = config("  eval_every: 2\n  eval_episodes: 3\n");
  const EpisodeSchedule schedule(5, c.learn);
  Trainer t(c, 5);
  StartPoint s = Trainer::start_of(t.checkpoint(), schedule, "ckpt");
  EXPECT_EQ(s.episode, 0);
  EXPECT_EQ(s.train_slot, 0U);
  feed_episode(t, 0, 3);  // T0 on wire 0: g = 3, next is T1 on wire 1
  s = Trainer::start_of(t.checkpoint(), schedule, "ckpt");
  EXPECT_EQ(s.episode, 1);
  EXPECT_EQ(s.train_slot, 3U);
  feed_episode(t, 1, 3);  // T1 on wire 1: g = 6, the evaluations on wire 2 come next
  s = Trainer::start_of(t.checkpoint(), schedule, "ckpt");
  EXPECT_EQ(s.episode, 2);
  EXPECT_EQ(s.train_slot, 6U);
  EXPECT_EQ(t.next(), (SlotId{5, 0}));  // the trainer itself waits for T2 on wire 5
}

TEST(Trainer, RestoreRejectsPayloadsThatDoNotFit) {
  const Config c = config();
  Trainer t(c, 1);
  const std::vector<std::uint8_t> payload = t.checkpoint();
  const std::vector<std::uint8_t> cut(payload.begin(), payload.begin() + 10);
  EXPECT_THROW(t.restore(cut, "ckpt"), std::runtime_error);
  EXPECT_THROW(Trainer::start_of(cut, EpisodeSchedule(1, c.learn), "ckpt"), std::runtime_error);
  const Config wider = config("", 9);
  Trainer other(wider, 1);
  EXPECT_THROW(other.restore(payload, "ckpt"), std::runtime_error);
}

// The counters' training episode count (u32 at byte 24) beyond int: named, not a negative count
// (whose train_episodes - 1 would overflow).
TEST(Trainer, RestoreRejectsATrainingEpisodeCountBeyondInt) {
  const Config c = config();
  Trainer t(c, 1);
  std::vector<std::uint8_t> payload = t.checkpoint();
  payload[27] = 0x80;  // little-endian 2^31
  try {
    Trainer::start_of(payload, EpisodeSchedule(1, c.learn), "ckpt");
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "ckpt: training episode count 2147483648 beyond int (at byte 28)");
  }
  EXPECT_THROW(t.restore(payload, "ckpt"), std::runtime_error);
}

}  // namespace
}  // namespace skyweave
