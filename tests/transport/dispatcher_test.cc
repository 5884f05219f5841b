// The dispatcher hands samples to the role on whichever thread is free; these tests check what the
// role must never notice: two threads at once, a writer's samples out of order, a re-entrant call,
// a lost sample, an exception that escapes into a listener thread.
#include "common/transport/dds/dispatcher.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <map>
#include <stdexcept>
#include <thread>
#include <vector>

namespace skyweave {
namespace {

using dds::Dispatcher;

// Slot samples: episode = producer, slot = sequence number within it.
Message slot(int producer, int seq) {
  msg::SlotStart s;
  s.episode(static_cast<std::uint32_t>(producer));
  s.slot(static_cast<std::uint32_t>(seq));
  return Message(s);
}

class NullPort : public Port {
 public:
  void publish(const Message&, const PublishOptions&) override {}
  TimeNs now() const override { return 0; }
};

class RecordingRole : public Role {
 public:
  explicit RecordingRole(int expected) : expected_(expected) {}
  std::string name() const override { return "recorder"; }
  TopicSet subscriptions() const override { return topic_bit(Topic::kSlot); }
  void start(Port&) override {}
  void on_message(const Message& m, Port& out) override {
    if (inside_.fetch_add(1) != 0) overlapped_ = true;
    const auto& s = std::get<msg::SlotStart>(m);
    seen_[static_cast<int>(s.episode())].push_back(static_cast<int>(s.slot()));
    ++count_;
    if (on_each) on_each(s, out);
    inside_.fetch_sub(1);
  }
  bool finished() const override { return count_.load() >= expected_; }

  std::function<void(const msg::SlotStart&, Port&)> on_each;
  std::map<int, std::vector<int>> seen_;
  std::atomic<bool> overlapped_{false};

 private:
  int expected_;
  std::atomic<int> count_{0};
  std::atomic<int> inside_{0};
};

// The role's thread, as the DDS adapter runs it.
void run_role_thread(Dispatcher& d) {
  const auto give_up = SteadyClock::now() + std::chrono::seconds(20);
  while (!d.finished() && SteadyClock::now() < give_up) {
    d.handle_next(SteadyClock::now() + std::chrono::milliseconds(100));
  }
}

TEST(Dispatcher, TwoListenerThreadsKeepEachWritersOrderAndNeverOverlap) {
  constexpr int kPerProducer = 100000;
  RecordingRole role(2 * kPerProducer);
  NullPort port;
  TransportStats stats;
  Dispatcher d(role, port, stats);
  d.go_live();
  std::thread role_thread(run_role_thread, std::ref(d));
  auto produce = [&](int producer) {
    for (int i = 0; i < kPerProducer; ++i) d.deliver(slot(producer, i));
  };
  std::thread a(produce, 1), b(produce, 2);
  a.join();
  b.join();
  role_thread.join();
  EXPECT_FALSE(role.overlapped_.load());
  std::vector<int> want(kPerProducer);
  for (int i = 0; i < kPerProducer; ++i) want[i] = i;
  EXPECT_EQ(role.seen_[1], want);
  EXPECT_EQ(role.seen_[2], want);
  EXPECT_EQ(stats[Topic::kSlot].samples_taken, 2U * kPerProducer);
}

TEST(Dispatcher, ASampleDeliveredFromInsideTheRoleWaitsItsTurn) {
  // Like a role writing to its own reader: the transport delivers on the writing thread.
  RecordingRole role(3);
  NullPort port;
  TransportStats stats;
  Dispatcher d(role, port, stats);
  role.on_each = [&](const msg::SlotStart& s, Port&) {
    if (s.slot() < 2) d.deliver(slot(1, static_cast<int>(s.slot()) + 1));
  };
  d.go_live();
  std::thread listener([&] { d.deliver(slot(1, 0)); });  // handled on this thread
  listener.join();
  run_role_thread(d);  // the rest on the role's thread
  EXPECT_FALSE(role.overlapped_.load());
  EXPECT_EQ(role.seen_[1], (std::vector<int>{0, 1, 2}));
}

TEST(Dispatcher, BeforeGoingLiveEverySampleIsQueued) {
  RecordingRole role(1);
  NullPort port;
  TransportStats stats;
  Dispatcher d(role, port, stats);
  d.deliver(slot(1, 7));
  EXPECT_TRUE(role.seen_.empty());
  const std::optional<Message> m = d.pop_until(SteadyClock::now());
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(std::get<msg::SlotStart>(*m).slot(), 7U);
}

// The start-up wait wakes on what a listener thread reports (an endpoint matched), not only on a
// sample or at its deadline.
TEST(Dispatcher, AWakeEndsTheStartUpWaitWithoutASample) {
  RecordingRole role(1);
  NullPort port;
  TransportStats stats;
  Dispatcher d(role, port, stats);
  auto waiting = std::async(std::launch::async, [&] {
    return d.pop_until(SteadyClock::now() + std::chrono::seconds(30));
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  d.wake();
  ASSERT_EQ(waiting.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_FALSE(waiting.get().has_value());
  // The wake is used up: the next wait runs to its deadline, or to a sample.
  EXPECT_FALSE(d.pop_until(SteadyClock::now() + std::chrono::milliseconds(1)).has_value());
  d.deliver(slot(1, 4));
  const std::optional<Message> m = d.pop_until(SteadyClock::now() + std::chrono::seconds(30));
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(std::get<msg::SlotStart>(*m).slot(), 4U);
}

TEST(Dispatcher, WhatTheRoleThrowsOnAListenerThreadIsRethrownOnItsOwn) {
  RecordingRole role(10);
  NullPort port;
  TransportStats stats;
  Dispatcher d(role, port, stats);
  role.on_each = [](const msg::SlotStart&, Port&) { throw std::runtime_error("bad sample"); };
  d.go_live();
  // The role's thread waits long; the failure must wake it, not the timeout.
  auto waiting = std::async(std::launch::async, [&] {
    d.handle_next(SteadyClock::now() + std::chrono::seconds(30));
    d.handle_next(SteadyClock::now() + std::chrono::seconds(30));
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::thread listener([&] { d.deliver(slot(1, 0)); });
  listener.join();
  ASSERT_EQ(waiting.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_THROW(waiting.get(), std::runtime_error);
  d.deliver(slot(1, 1));  // dropped after the failure
  EXPECT_EQ(role.seen_[1], (std::vector<int>{0}));
}

TEST(Dispatcher, ARoleFinishedOnAListenerThreadWakesItsOwnThread) {
  RecordingRole role(1);
  NullPort port;
  TransportStats stats;
  Dispatcher d(role, port, stats);
  d.go_live();
  auto waiting = std::async(std::launch::async, [&] {
    return d.handle_next(SteadyClock::now() + std::chrono::seconds(30));
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::thread listener([&] { d.deliver(slot(1, 0)); });
  listener.join();
  ASSERT_EQ(waiting.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_FALSE(waiting.get());  // woken, nothing for it to handle
  EXPECT_TRUE(d.finished());
}

TEST(Dispatcher, TheStallClockStartsWithTheRunAndMovesWithEverySample) {
  RecordingRole role(10);
  NullPort port;
  TransportStats stats;
  Dispatcher d(role, port, stats);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // discovery, however long
  const auto live = SteadyClock::now();
  d.go_live();
  EXPECT_GE(d.last_message(), live);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto sent = SteadyClock::now();
  d.deliver(slot(1, 0));  // handled on this thread
  EXPECT_EQ(role.seen_[1], (std::vector<int>{0}));
  EXPECT_GE(d.last_message(), sent);
}

// A role that counts its progress: slot samples of episode 0 move it on, others it rejects.
class CountingRole final : public Role {
 public:
  std::string name() const override { return "counting"; }
  TopicSet subscriptions() const override { return topic_bit(Topic::kSlot); }
  void start(Port&) override {}
  void on_message(const Message& m, Port&) override {
    if (std::get<msg::SlotStart>(m).episode() == 0) ++progress_;
  }
  bool finished() const override { return false; }
  std::uint64_t progress() const override { return progress_; }

 private:
  std::uint64_t progress_ = 0;
};

TEST(Dispatcher, TheStallClockMovesOnlyWithSamplesThatMoveTheRoleOn) {
  CountingRole role;
  NullPort port;
  TransportStats stats;
  Dispatcher d(role, port, stats);
  d.go_live();
  d.deliver(slot(0, 0));  // progress 1: a counting role from here on
  const auto moved = d.last_message();
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  for (int k = 0; k < 50; ++k) d.deliver(slot(1, k));  // a flood the role rejects
  EXPECT_EQ(d.last_message(), moved);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto sent = SteadyClock::now();
  d.deliver(slot(0, 1));
  EXPECT_GE(d.last_message(), sent);
}

}  // namespace
}  // namespace skyweave
