// The sequence of a run's episodes and the policy versions they act with, as every role computes
// it from the config alone (so that in lockstep the run is deterministic whatever the
// scheduling): which episodes train and which evaluate, where a (resumed) run starts, and the
// rule that names the policy version a UAV acts with at each training slot.
#pragma once

#include <cstdint>

#include "common/io/config.h"

namespace skyweave {

// One episode of the run as the roles see it. Episodes on the wire (SlotId.episode) count every
// episode of the run, training and evaluation alike.
struct EpisodePlan {
  bool eval = false;
  // A training episode's own index (0, 1, ...); for an evaluation episode the number of training
  // episodes done before it (the `episode` column of eval.csv).
  int train_episode = 0;
};

// `train` training episodes with, after every `eval_every` of them, `eval_episodes` noise-free
// evaluation episodes (learn.eval_every = 0: none).
class EpisodeSchedule {
 public:
  EpisodeSchedule(int train, const LearnConfig& learn);
  int total() const { return total_; }
  EpisodePlan at(int wire) const;
  // The wire index of training episode k (k = train: the end of the run).
  int wire_of_train(int k) const;

 private:
  int every_;
  int evals_;
  int total_;
};

// Where a run starts: the wire episode and the training slot g (a resumed run: after the
// checkpoint's last training episode).
struct StartPoint {
  int episode = 0;
  std::uint64_t train_slot = 0;
  int train_episodes = 0;  // training episodes done before it
};

// Policy synchronization: in lockstep a UAV waits for the policy version it needs.
// Training slots are counted over the run: g = 0, 1, ... through every training episode. The BS
// publishes every UAV's actor and critic, tagged with g, after training on transition g - 1 when
// g is a multiple of learn.sync_every or transition g - 1 ended an episode (and at g = 0 before
// the first). A UAV acting at training slot g, in an episode that began at g0, needs the version
// tagged sync_point(g, g0); in an evaluation episode, the one tagged with the current g.
std::uint64_t sync_point(std::uint64_t g, std::uint64_t episode_start, int sync_every);

}  // namespace skyweave
