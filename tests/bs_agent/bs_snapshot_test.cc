// The BS's snapshots (bs_role.h, common/app/journaled_role.h) in one process: a journaled BS of a
// BO-MADDPG run "dies" after its k-th event and is built again on its journal, as skyweave-bs is
// by the launcher. Whether it restores a snapshot and replays the tail, or replays the journal
// from the start, the run must end with the same final checkpoint and the same BS state as the run
// that never died; and a journal with snapshots must hold only what followed the last one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "bs_agent/bs_role.h"
#include "common/app/journaled_role.h"
#include "common/io/config.h"
#include "common/io/journal.h"
#include "common/transport/inprocess/bus.h"
#include "environment/env_role.h"
#include "uav_agent/uav_role.h"

namespace skyweave {
namespace {

namespace fs = std::filesystem;

constexpr int kEpisodes = 4;

Config config(int checkpoint_every) {
  return parse_config(
      "uavs:\n  count: 2\nepisode:\n  slots: 9\nlearn:\n  algo: bo_maddpg\n  batch: 4\n"
      "  sync_every: 4\n  actor_hidden: [8]\n  critic_hidden: [8]\n  checkpoint_every: " +
          std::to_string(checkpoint_every) + "\n",
      "bs_snapshot_test.yaml");
}

// The BS behind a journal, killed (its objects dropped, nothing else) after the events listed and
// built again on the same file.
class DyingBs final : public Role {
 public:
  DyingBs(const Config& config, fs::path journal, std::vector<std::size_t> deaths)
      : config_(config), journal_(std::move(journal)), deaths_(std::move(deaths)) {
    build();
  }

  std::string name() const override { return "bs"; }
  TopicSet subscriptions() const override { return journaled_->subscriptions(); }
  void start(Port& out) override { journaled_->start(out); }
  void on_message(const Message& m, Port& out) override {
    journaled_->on_message(m, out);
    ++events_;
    if (snapshots_ + journaled_->snapshots() > snapshot_events_.size()) {
      snapshot_events_.push_back(events_);
    }
    for (const std::size_t k : deaths_) {
      if (k != events_) continue;
      snapshots_ += journaled_->snapshots();
      build();
      EXPECT_TRUE(journaled_->restarting());
      journaled_->start(out);
      restarts_.push_back(*journaled_->replayed());
    }
  }
  bool wants(const Message& m) const override { return journaled_->wants(m); }
  bool finished() const override { return journaled_->finished(); }
  std::string waiting_for() const override { return journaled_->waiting_for(); }

  const std::vector<std::uint8_t>& final_checkpoint() const { return checkpoint_; }
  std::vector<std::uint8_t> state() const { return bs_->save_state(); }
  const std::vector<ReplaySummary>& restarts() const { return restarts_; }
  // After which events (1-based) a snapshot was written.
  const std::vector<std::size_t>& snapshot_events() const { return snapshot_events_; }
  std::size_t events() const { return events_; }

 private:
  void build() {
    journaled_.reset();
    bs_ = std::make_unique<BsRole>(config_, "r", kEpisodes,
                                   [this](std::span<const std::uint8_t> payload, int) {
                                     checkpoint_.assign(payload.begin(), payload.end());
                                   });
    journaled_ = std::make_unique<JournaledRole>(*bs_, journal_);
  }

  const Config& config_;
  fs::path journal_;
  std::vector<std::size_t> deaths_;
  std::unique_ptr<BsRole> bs_;
  std::unique_ptr<JournaledRole> journaled_;
  std::size_t events_ = 0;
  std::uint64_t snapshots_ = 0;  // written by the BS objects that died
  std::vector<std::size_t> snapshot_events_;
  std::vector<ReplaySummary> restarts_;
  std::vector<std::uint8_t> checkpoint_;
};

struct Outcome {
  std::vector<std::uint8_t> checkpoint;
  std::vector<std::uint8_t> state;
  std::vector<ReplaySummary> restarts;
  std::vector<std::size_t> snapshot_events;
  std::size_t journal_records = 0;
  std::size_t events = 0;  // messages the BS handled
};

Outcome run(const Config& c, const std::string& name, std::vector<std::size_t> deaths) {
  const fs::path dir = fs::temp_directory_path() /
                       ("skyweave-bs-snapshot-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  EnvRole env(c, "r", kEpisodes);
  UavRole uav1(c, "r", 1, "hover", kEpisodes), uav2(c, "r", 2, "hover", kEpisodes);
  DyingBs bs(c, dir / "bs.journal", std::move(deaths));
  InProcessBus bus;
  bus.add(uav1);
  bus.add(uav2);
  bus.add(bs);
  bus.add(env);
  bus.run();
  Outcome o{bs.final_checkpoint(),
            bs.state(),
            bs.restarts(),
            bs.snapshot_events(),
            read_journal(dir / "bs.journal").records.size(),
            bs.events()};
  fs::remove_all(dir);
  return o;
}

TEST(BsSnapshot, ARestartFromTheSnapshotOrFromTheStartEndsAsTheRunThatNeverDied) {
  const Config every_episode = config(1);
  const Outcome whole = run(every_episode, "whole", {});
  ASSERT_FALSE(whole.checkpoint.empty());
  // One snapshot at the end of each training episode (learn.checkpoint_every 1).
  ASSERT_EQ(whole.snapshot_events.size(), static_cast<std::size_t>(kEpisodes));
  const std::size_t first = whole.snapshot_events[0], second = whole.snapshot_events[1];

  struct Case {
    const char* name;
    std::vector<std::size_t> deaths;
    std::vector<bool> from_snapshot;  // per restart
  };
  const Case cases[] = {
      {"before-the-first-snapshot", {first - 1}, {false}},
      {"right-after-a-snapshot", {first}, {true}},
      {"after-a-snapshot-and-a-tail", {first + 5}, {true}},
      {"twice", {first + 3, second + 2}, {true, true}},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.name);
    const Outcome o = run(every_episode, k.name, k.deaths);
    ASSERT_EQ(o.restarts.size(), k.deaths.size());
    for (std::size_t r = 0; r < o.restarts.size(); ++r) {
      EXPECT_EQ(o.restarts[r].from_snapshot, k.from_snapshot[r]) << "restart " << r;
    }
    EXPECT_EQ(o.checkpoint, whole.checkpoint);
    EXPECT_EQ(o.state, whole.state);
  }
  // Right after the first snapshot nothing follows it: the restart replays no event.
  EXPECT_EQ(run(every_episode, "events", {first}).restarts[0].events, 0u);
}

TEST(BsSnapshot, WithoutCheckpointsTheWholeJournalIsReplayedAndNoSnapshotIsWritten) {
  const Config never = config(0);
  const Outcome whole = run(never, "never-whole", {});
  EXPECT_TRUE(whole.snapshot_events.empty());
  const Outcome o = run(never, "never-died", {40});
  ASSERT_EQ(o.restarts.size(), 1u);
  EXPECT_FALSE(o.restarts[0].from_snapshot);
  EXPECT_EQ(o.restarts[0].events, 41u);  // the start and 40 messages
  EXPECT_EQ(o.state, whole.state);
  // The whole journal: the start and every message. With snapshots: the last snapshot and the
  // messages after it (the last episode's end, the end of the run).
  const Outcome snapshots = run(config(1), "sizes", {});
  EXPECT_EQ(whole.journal_records, 1 + whole.events);
  ASSERT_FALSE(snapshots.snapshot_events.empty());
  EXPECT_EQ(snapshots.journal_records, 1 + snapshots.events - snapshots.snapshot_events.back());
  EXPECT_LT(snapshots.journal_records, whole.journal_records / 10);
}

}  // namespace
}  // namespace skyweave
