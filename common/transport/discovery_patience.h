// How long a process waits for discovery before it gives up (docs/protocol.md "Discovery"): not
// a fixed time from the start, but a window that restarts whenever discovery made progress (an
// endpoint matched, a Ready arrived), so that hundreds of processes that keep matching for
// minutes on a small host are not stopped half way, while a run that is stuck still stops. The
// window is the discovery timeout, scaled up with the run's size (more to match between two signs
// of progress). A process in touch with the hub (its Ready writer and reader matched the hub's)
// sees little progress of its own while it waits for the hub's Ready, which comes only once every
// other process matched too: it leaves the verdict to the hub (restart), which sees everyone's
// progress and, when it gives up, goes away (in a swarm the launcher stops every process),
// unmatching it.
#pragma once

#include <chrono>
#include <cstddef>

namespace skyweave {

class DiscoveryPatience {
 public:
  using Clock = std::chrono::steady_clock;

  // Participants per window of `timeout_s`: runs of up to this many wait timeout_s.
  static constexpr double kParticipantsPerTimeout = 64.0;

  // `progress`: the count at `start`, when the first window begins.
  DiscoveryPatience(double timeout_s, std::size_t participants, Clock::time_point start,
                    long progress);

  // timeout_s x max(1, participants / kParticipantsPerTimeout).
  double window_s() const { return window_s_; }

  // Whether the window ends at `now`: only then need the progress be counted.
  bool due(Clock::time_point now) const { return now >= window_end_; }

  // At or after due(), with the progress count (any measure that grows as discovery advances)
  // at `now`: true when it is what it was when the window began; else a new window begins now.
  bool exhausted(Clock::time_point now, long progress);

  // A new window from `now`, whatever the progress (a process that leaves the verdict to another).
  void restart(Clock::time_point now, long progress);

 private:
  double window_s_;
  Clock::time_point window_end_;
  long progress_;  // at the start of the window
};

}  // namespace skyweave
