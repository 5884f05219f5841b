// The env role (environment/env_role.h) in lockstep over the in-process bus, driven by a stand-in
// for the UAVs and the BS: it steps a slot only when every UAV's action and the BS's formation of
// that slot are in, applies the actions it accepted, and rejects by reason what it must not apply.
// In realtime (virtual clock), a UAV whose actions stop is lost after clock.lost_ms.
#include "environment/env_role.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/transport/inprocess/bus.h"
#include "common/util/reservoir.h"

namespace skyweave {
namespace {

// Two UAVs at (0, 0) and (100, 0), episodes of 3 slots, v_max 20 m/s, t_f 2.5 s.
Config two_uavs() {
  return parse_config("uavs:\n  count: 2\n  start: [[0, 0], [100, 0]]\nepisode:\n  slots: 3\n",
                      "env.yaml");
}

Config realtime_lost() {
  return parse_config(
      "uavs:\n  count: 2\n  start: [[-500, -500], [100, 0]]\n  buffer_bits: 1e9\n"
      "gus:\n  positions: [[130, 40]]\n  data_bits: 1e9\nepisode:\n  slots: 10\n"
      "clock:\n  mode: realtime\n  slot_ms: 100\n  lost_ms: 300\n",
      "env.yaml");
}

msg::UavAction action(SlotId id, int uav, double ax = 0.0, double ay = 0.0) {
  msg::UavAction a;
  a.run_id("r");
  a.episode(id.episode);
  a.slot(id.slot);
  a.uav(static_cast<std::uint16_t>(uav));
  a.ax(ax);
  a.ay(ay);
  a.hop(-1);
  a.source(msg::ActionSource::SCRIPT);
  return a;
}

// Every UAV straight to the BS on a sub-channel of its own.
msg::FormationUpdate formation(SlotId id, int uavs) {
  msg::FormationUpdate f;
  f.run_id("r");
  f.episode(id.episode);
  f.slot(id.slot);
  f.version(1);
  f.changed(false);
  for (int i = 1; i <= uavs; ++i) {
    f.next_hop().push_back(0);
    f.channels().push_back(1U << (i - 1));
    f.cost().push_back(0.0);
    f.balance().push_back(0.0);
  }
  return f;
}

// The UAVs and the BS in one role: as each slot begins it sends what `on_slot` publishes (by
// default the formation and a hover action of every UAV) and it records what the env sends.
class Driver final : public Role {
 public:
  explicit Driver(int uavs) : uavs_(uavs) {}
  std::function<void(SlotId, Port&)> on_slot = [this](SlotId id, Port& out) { send_all(id, out); };
  void send_all(SlotId id, Port& out) const {
    out.publish(formation(id, uavs_));
    for (int i = 1; i <= uavs_; ++i) out.publish(action(id, i));
  }

  std::string name() const override { return "driver"; }
  TopicSet subscriptions() const override {
    return topic_bit(Topic::kSlot) | topic_bit(Topic::kObservation) | topic_bit(Topic::kMetrics);
  }
  void start(Port&) override {}
  void on_message(const Message& m, Port& out) override {
    if (const auto* s = std::get_if<msg::SlotStart>(&m)) {
      if (s->run_end()) {
        finished_ = true;
        return;
      }
      slot_starts.push_back({s->episode(), s->slot()});
    } else if (const auto* o = std::get_if<msg::Observation>(&m)) {
      observations.push_back(*o);
      // A slot begins with its observations, the env's first samples of it (a lockstep slot
      // has no slot start): UAV 1's stands for them all.
      if (o->uav() == 1 && !o->done()) {
        slots.push_back({o->episode(), o->slot()});
        on_slot(slots.back(), out);
      }
    } else if (const auto* r = std::get_if<msg::Metrics>(&m)) {
      for (const msg::SlotRow& row : r->rows()) rows.push_back(row);
      for (const msg::Counter& c : r->counters()) counters[c.name().to_string()] = c.value();
      for (const msg::Sample& x : r->samples()) samples[x.name().to_string()] = x.values();
    }
  }
  bool finished() const override { return finished_; }

  std::vector<SlotId> slots;        // the slots begun (UAV 1's observations), in order
  std::vector<SlotId> slot_starts;  // the SlotStart samples but the run's end, in order
  std::vector<msg::Observation> observations;
  std::vector<msg::SlotRow> rows;                      // slots.csv's rows
  std::map<std::string, std::uint64_t> counters;       // the env's FINAL counters
  std::map<std::string, std::vector<double>> samples;  // and samples

 private:
  int uavs_;
  bool finished_ = false;
};

std::map<std::string, std::uint64_t> run(EnvRole& env, Driver& driver) {
  InProcessBus bus;
  bus.add(driver);
  bus.add(env);
  bus.run();
  return env.rejects().counts();
}

TEST(EnvRole, StepsEverySlotWhenEveryActionAndTheFormationAreIn) {
  const Config c = two_uavs();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  EXPECT_TRUE(run(env, driver).empty());
  // 3 slots of one episode, each started once; 2 observations and 2 rows a slot.
  const std::vector<SlotId> expected{{0, 0}, {0, 1}, {0, 2}};
  EXPECT_EQ(driver.slots, expected);
  EXPECT_EQ(driver.observations.size(), 6u);
  ASSERT_EQ(driver.rows.size(), 6u);
  EXPECT_TRUE(env.finished());
  // Lockstep: no slot start but the run's end (which finished the driver).
  EXPECT_TRUE(driver.slot_starts.empty());
}

TEST(EnvRole, ARunLongerThanTheFigureSampleReportsEverySlotAndKeepsASampleOfTheirLatencies) {
  // 2 episodes of 2100 slots: 4200 slot latencies seen, kFigureSample of them kept.
  static_assert(kFigureSample < 4200);
  const Config c =
      parse_config("uavs:\n  count: 1\n  start: [[0, 0]]\nepisode:\n  slots: 2100\n", "env.yaml");
  EnvRole env(c, "r", 2);
  Driver driver(1);
  EXPECT_TRUE(run(env, driver).empty());
  ASSERT_EQ(driver.slots.size(), 4200u);
  EXPECT_EQ(driver.counters.at("slots_stepped"), 4200u);
  EXPECT_EQ(driver.samples.at("slot_latency_us").size(), kFigureSample);
}

TEST(EnvRole, RealtimeStartsEverySlotWithASlotStart) {
  const Config c = realtime_lost();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  EXPECT_TRUE(run(env, driver).empty());
  std::vector<SlotId> expected;
  for (std::uint32_t t = 0; t < 10; ++t) expected.push_back({0, t});
  EXPECT_EQ(driver.slots, expected);
  EXPECT_EQ(driver.slot_starts, expected);
  EXPECT_TRUE(env.finished());
}

TEST(EnvRole, DoesNotStepWithoutTheLastAction) {
  const Config c = two_uavs();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  // Slot 1: the formation and UAV 1's action, never UAV 2's.
  driver.on_slot = [&](SlotId id, Port& out) {
    if (id.slot < 1) return driver.send_all(id, out);
    out.publish(formation(id, 2));
    out.publish(action(id, 1));
  };
  try {
    run(env, driver);
    FAIL() << "the run went on without UAV 2's action";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("env waits for the action of uav 2 (episode 0, slot 1)"),
              std::string::npos)
        << e.what();
  }
  // Slot 0 was stepped (slot 1 started), slot 1 was not (no slot 2).
  const std::vector<SlotId> expected{{0, 0}, {0, 1}};
  EXPECT_EQ(driver.slots, expected);
}

TEST(EnvRole, DoesNotStepWithoutTheFormation) {
  const Config c = two_uavs();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  driver.on_slot = [&](SlotId id, Port& out) {
    out.publish(action(id, 1));
    out.publish(action(id, 2));
  };
  try {
    run(env, driver);
    FAIL() << "the run went on without a formation";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("env waits for the formation from bs (episode 0, slot 0)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(driver.slots.size(), 1u);
}

TEST(EnvRole, AppliesTheActionsOfTheSlot) {
  const Config c = two_uavs();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  // Slot 0: UAV 1 flies a = (0.5, -0.2), UAV 2 hovers; then both hover.
  driver.on_slot = [&](SlotId id, Port& out) {
    out.publish(formation(id, 2));
    out.publish(action(id, 1, id.slot == 0 ? 0.5 : 0.0, id.slot == 0 ? -0.2 : 0.0));
    out.publish(action(id, 2));
  };
  EXPECT_TRUE(run(env, driver).empty());
  // v = 20 (0.5, -0.2) = (10, -4) m/s, |v| = 10.8 <= v_max, for 2.5 s: (0, 0) -> (25, -10).
  ASSERT_EQ(driver.observations.size(), 6u);  // slots 0, 1, 2; UAVs 1, 2
  const msg::Observation& o = driver.observations[2];
  ASSERT_EQ(o.slot(), 1u);
  ASSERT_EQ(o.uav(), 1);
  EXPECT_DOUBLE_EQ(o.x(), 25.0);
  EXPECT_DOUBLE_EQ(o.y(), -10.0);
  EXPECT_DOUBLE_EQ(driver.observations[3].x(), 100.0);  // UAV 2 hovered
  EXPECT_DOUBLE_EQ(driver.observations[3].y(), 0.0);
}

TEST(EnvRole, RejectsAnActionForAFutureSlotAndCountsIt) {
  const Config c = two_uavs();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  // At slot 1, before the slot's own actions: UAV 1's action (1, 0) for slot 2.
  driver.on_slot = [&](SlotId id, Port& out) {
    if (id.slot == 1) out.publish(action({0, 2}, 1, 1.0, 0.0));
    driver.send_all(id, out);
  };
  const auto rejects = run(env, driver);
  const std::map<std::string, std::uint64_t> expected{{"future_slot", 1}};
  EXPECT_EQ(rejects, expected);
  // Never applied: UAV 1 hovers at (0, 0) through all 3 slots (applied at slot 1 or 2 it would
  // have flown 20 m/s * 2.5 s = 50 m in +x); and the slot's own action was no duplicate.
  ASSERT_EQ(driver.rows.size(), 6u);
  for (const msg::SlotRow& row : driver.rows) {
    if (row.uav() != 1) continue;
    EXPECT_DOUBLE_EQ(row.x(), 0.0) << "slot " << row.slot();
    EXPECT_DOUBLE_EQ(row.y(), 0.0) << "slot " << row.slot();
  }
}

TEST(EnvRole, RejectsStaleDuplicateAndInvalidActionsByReason) {
  const Config c = two_uavs();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  driver.on_slot = [&](SlotId id, Port& out) {
    if (id.slot != 1) return driver.send_all(id, out);
    out.publish(action({0, 0}, 2));                 // stale_slot: slot 0 is stepped
    out.publish(action(id, 3));                     // unknown_uav: the run has 2
    out.publish(action(id, 1, 1.5, 0.0));           // out_of_range: |a_x| > 1
    out.publish(action(id, 1, std::nan(""), 0.0));  // non_finite
    msg::UavAction other = action(id, 1);
    other.run_id("another run");
    out.publish(other);  // wrong_run
    out.publish(action(id, 2));
    out.publish(action(id, 2));  // duplicate: UAV 2's action of the slot is in
    out.publish(formation(id, 2));
    out.publish(action(id, 1));
  };
  const std::map<std::string, std::uint64_t> expected{{"duplicate", 1},    {"non_finite", 1},
                                                      {"out_of_range", 1}, {"stale_slot", 1},
                                                      {"unknown_uav", 1},  {"wrong_run", 1}};
  EXPECT_EQ(run(env, driver), expected);
  EXPECT_EQ(driver.slots.size(), 3u);  // none of them held a slot up
}

// Realtime, slots of 100 ms, clock.lost_ms 300: lost after ceil(300 / 100) = 3 missed slots in a
// row. UAV 2 hovers at (100, 0) above a GU at (130, 40) with 1 Gbit (buffers of 1 Gbit), so that
// answering it senses floor(1.5 s * 11.1499 Mbit/s) = 16724792 bit every slot (sense_test.cc);
// UAV 1 is far away at (-500, -500), out of the GU's reach.

TEST(EnvRole, AUavSilentForLostMsIsLostUntilItsNextAction) {
  const Config c = realtime_lost();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  // UAV 2's actions of slots 1..5 never come: missed 1, 2, 3, 4, 5; lost from the third missed
  // slot in a row, slot 3, through 5; its action of slot 6 ends it.
  driver.on_slot = [&](SlotId id, Port& out) {
    out.publish(formation(id, 2));
    out.publish(action(id, 1));
    if (id.slot < 1 || id.slot > 5) out.publish(action(id, 2));
  };
  EXPECT_TRUE(run(env, driver).empty());
  ASSERT_EQ(driver.rows.size(), 20u);
  std::vector<const msg::SlotRow*> uav2;
  for (const msg::SlotRow& row : driver.rows) {
    if (row.uav() == 2) uav2.push_back(&row);
  }
  ASSERT_EQ(uav2.size(), 10u);
  for (std::uint32_t t = 0; t < 10; ++t) {
    const msg::SlotRow& row = *uav2[t];
    ASSERT_EQ(row.slot(), t);
    const bool lost = t >= 3 && t <= 5;
    // Missed but not yet lost (slots 1, 2): a hover, sensing as usual.
    EXPECT_EQ(row.sensed_bits(), lost ? 0 : 16'724'792) << "slot " << t;
    EXPECT_DOUBLE_EQ(row.x(), 100.0) << "slot " << t;
    if (!lost) continue;
    EXPECT_EQ(row.sent_bits(), 0) << "slot " << t;
    EXPECT_EQ(row.buffer_bits(), uav2[2]->buffer_bits()) << "slot " << t;  // stranded aboard
  }
  // And it sends again once it answers: slot 6 starts with the buffer of slot 5.
  EXPECT_GT(uav2[6]->sent_bits(), 0);
  EXPECT_EQ(driver.counters.at("lost_uav_slots"), 3u);
  EXPECT_EQ(driver.counters.at("stranded_bits_max"),
            static_cast<std::uint64_t>(uav2[2]->buffer_bits()));
}

TEST(EnvRole, ALostUavStaysLostAcrossAnEpisodeEnd) {
  // Two episodes of 10 slots; UAV 2 answers only slot 0 of the first: lost from slot 3 of
  // episode 0 through the end of the run, 7 + 10 = 17 UAV-slots (silence is wall time, not an
  // episode's).
  const Config c = realtime_lost();
  EnvRole env(c, "r", 2);
  Driver driver(2);
  driver.on_slot = [&](SlotId id, Port& out) {
    out.publish(formation(id, 2));
    out.publish(action(id, 1));
    if (id.episode == 0 && id.slot == 0) out.publish(action(id, 2));
  };
  EXPECT_TRUE(run(env, driver).empty());
  EXPECT_EQ(driver.counters.at("lost_uav_slots"), 17u);
}

TEST(EnvRole, LockstepMarksNoUavLost) {
  const Config c = two_uavs();
  EnvRole env(c, "r", 1);
  Driver driver(2);
  EXPECT_TRUE(run(env, driver).empty());
  EXPECT_EQ(driver.counters.at("lost_uav_slots"), 0u);
  EXPECT_EQ(driver.counters.at("stranded_bits_max"), 0u);
}

}  // namespace
}  // namespace skyweave
