#include "common/protocol/episode_schedule.h"

#include <algorithm>

namespace skyweave {

EpisodeSchedule::EpisodeSchedule(int train, const LearnConfig& learn)
    : every_(learn.eval_every),
      evals_(learn.eval_every > 0 ? learn.eval_episodes : 0),
      total_(train + (learn.eval_every > 0 ? train / learn.eval_every * learn.eval_episodes : 0)) {}

EpisodePlan EpisodeSchedule::at(int wire) const {
  if (every_ == 0) return {false, wire};
  const int block = every_ + evals_;
  const int b = wire / block, r = wire % block;
  if (r < every_) return {false, b * every_ + r};
  return {true, (b + 1) * every_};
}

int EpisodeSchedule::wire_of_train(int k) const {
  if (every_ == 0) return k;
  return k + k / every_ * evals_;
}

std::uint64_t sync_point(std::uint64_t g, std::uint64_t episode_start, int sync_every) {
  const auto every = static_cast<std::uint64_t>(sync_every);
  return std::max(g / every * every, episode_start);
}

}  // namespace skyweave
