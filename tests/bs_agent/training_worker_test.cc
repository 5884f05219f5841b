// The BS's training on a thread of its own (training_worker.h) against the same trainer run inline:
// the same reports must give the same outcomes, bit for bit and in the same order, whenever the
// role's thread takes them; and the sync points and checkpoints must be the ones the sync rule
// gives (learning.h), counted here by hand.
#include "bs_agent/training_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "tests/bs_agent/experience_reports.h"

namespace skyweave {
namespace {

constexpr int kEpisodes = 3;
constexpr int kSlots = 7;

// 3 training episodes of 7 slots, sync_every 3, a checkpoint after every episode.
Config worker_config() {
  return config("  checkpoint_every: 1\nepisode:\n  slots: " + std::to_string(kSlots) + "\n");
}

// Every report of the run, slot by slot (UAV 1's part, then UAV 2's), episode by episode, and one
// duplicate (rejected) in the middle.
std::vector<msg::Experience> reports() {
  std::vector<msg::Experience> out;
  for (std::uint32_t e = 0; e < kEpisodes; ++e) {
    for (std::uint32_t s = 0; s < kSlots; ++s) {
      const bool done = s + 1 == kSlots;
      out.push_back(report(e, s, 1, done));
      if (e == 1 && s == 2) out.push_back(report(e, s, 1, done));
      out.push_back(report(e, s, 2, done));
    }
  }
  return out;
}

std::vector<TrainingWorker::Outcome> inline_outcomes(const Config& c) {
  Trainer trainer(c, kEpisodes);
  TrainingWorker worker(trainer, c, "r");
  std::vector<TrainingWorker::Outcome> out;
  for (const msg::Experience& e : reports()) {
    worker.submit(e);
    for (auto& o : worker.take()) out.push_back(std::move(o));
  }
  return out;
}

TEST(TrainingWorker, InlineOutcomesFollowTheSyncRule) {
  const Config c = worker_config();
  const std::vector<TrainingWorker::Outcome> out = inline_outcomes(c);
  // Training slots g = 1..21 (3 x 7): a sync after transition g - 1 when g is a multiple of 3 or
  // the transition ended an episode (g = 7, 14, 21): g = 3, 6, 7, 9, 12, 14, 15, 18, 21; plus the
  // duplicate's rejection, before slot 2 of episode 1 (transition 9) is joined: after sync 9.
  const std::vector<std::uint64_t> syncs = {3, 6, 7, 9, 12, 14, 15, 18, 21};
  ASSERT_EQ(out.size(), syncs.size() + 1);
  std::vector<std::uint64_t> tags;
  int checkpoints = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const TrainingWorker::Outcome& o = out[k];
    if (o.rejected) {
      EXPECT_EQ(*o.rejected, "duplicate");
      EXPECT_EQ(k, 4u);  // after the syncs 3, 6, 7, 9
      continue;
    }
    ASSERT_EQ(o.policies.size(), 2u);
    EXPECT_EQ(o.policies[0].uav(), 1);
    EXPECT_EQ(o.policies[1].uav(), 2);
    EXPECT_EQ(o.policies[0].slot(), o.policies[1].slot());
    tags.push_back(o.policies[0].slot());
    if (!o.checkpoint.empty()) {
      ++checkpoints;
      // Only an episode's end, g = 7 k, ends a checkpoint's episode (checkpoint_every 1).
      EXPECT_EQ(o.policies[0].slot() % kSlots, 0u);
      EXPECT_EQ(o.train_episodes, static_cast<int>(o.policies[0].slot() / kSlots));
    }
  }
  EXPECT_EQ(tags, syncs);
  EXPECT_EQ(checkpoints, kEpisodes);
}

TEST(TrainingWorker, ATrainingThreadGivesTheInlineOutcomesInTheSameOrder) {
  const Config c = worker_config();
  const std::vector<TrainingWorker::Outcome> expected = inline_outcomes(c);
  for (int attempt = 0; attempt < 3; ++attempt) {
    Trainer trainer(c, kEpisodes);
    TrainingWorker worker(trainer, c, "r");
    std::atomic<int> wakes{0};
    worker.run_in_background([&] { ++wakes; });
    ASSERT_TRUE(worker.background());
    std::vector<TrainingWorker::Outcome> out;
    int k = 0;
    for (const msg::Experience& e : reports()) {
      worker.submit(e);
      // Take at varying moments: every report, every third, only at the end.
      if (attempt == 0 || (attempt == 1 && ++k % 3 == 0)) {
        for (auto& o : worker.take()) out.push_back(std::move(o));
      }
    }
    worker.drain();
    EXPECT_TRUE(worker.has_outcomes() || out.size() == expected.size());
    for (auto& o : worker.take()) out.push_back(std::move(o));
    EXPECT_TRUE(worker.settled());
    EXPECT_FALSE(worker.has_outcomes());
    ASSERT_EQ(out.size(), expected.size()) << "attempt " << attempt;
    for (std::size_t i = 0; i < out.size(); ++i) {
      EXPECT_EQ(out[i].rejected, expected[i].rejected) << i;
      EXPECT_EQ(out[i].policies, expected[i].policies) << i;
      EXPECT_EQ(out[i].checkpoint, expected[i].checkpoint) << i;
      EXPECT_EQ(out[i].train_episodes, expected[i].train_episodes) << i;
    }
    // Every outcome was announced: at least one wake, at most one per report that led to one.
    EXPECT_GE(wakes.load(), 1);
    EXPECT_LE(wakes.load(), static_cast<int>(expected.size()));
    // The trainer ends where the inline one ends.
    Trainer alone(c, kEpisodes);
    TrainingWorker inline_worker(alone, c, "r");
    for (const msg::Experience& e : reports()) inline_worker.submit(e);
    EXPECT_EQ(worker.trainer().checkpoint(), alone.checkpoint());
    EXPECT_EQ(worker.next(), alone.next());
  }
}

}  // namespace
}  // namespace skyweave
