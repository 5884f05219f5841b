// Progress of a long run: on a terminal, one line on stderr redrawn in place (episode i/N,
// slots/s, ETA); otherwise one spdlog line per episode, for logs and CI.
#pragma once

#include <chrono>
#include <cstdio>

namespace skyweave {

class Progress {
 public:
  explicit Progress(int total_episodes);
  // Redraws on `out` if `terminal` (tests), else logs.
  Progress(int total_episodes, std::FILE* out, bool terminal);
  ~Progress();
  // After each finished episode.
  void episode_done(int episodes_done, long long slots_done, double last_reward);

 private:
  int total_;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace skyweave
