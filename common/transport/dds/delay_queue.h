// Samples held back to emulate link latency (`latency.*`, PublishOptions::delay_ms). Ordered by
// due time, then by the order they were pushed, so samples with equal due times keep their write
// order (DDS delivers a writer's samples in order; a delayed stream must not reorder itself).
// Not thread-safe: DelayedWriter wraps it.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <queue>
#include <vector>

#include "common/transport/message.h"

namespace skyweave {

using SteadyClock = std::chrono::steady_clock;

class DelayQueue {
 public:
  void push(SteadyClock::time_point due, Message m);
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  std::optional<SteadyClock::time_point> next_due() const;
  // Removes and returns every sample due at `now` or earlier, in (due, push order).
  std::vector<Message> pop_due(SteadyClock::time_point now);

 private:
  struct Entry {
    SteadyClock::time_point due;
    std::uint64_t sequence;
    Message message;
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      return a.due != b.due ? a.due > b.due : a.sequence > b.sequence;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, Later> heap_;
  std::uint64_t next_sequence_ = 0;
};

}  // namespace skyweave
