// The one queue between Fast DDS's listener threads and the role's thread: listeners push every
// sample they take, the role's thread pops them, so the role itself stays single-threaded.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "common/transport/message.h"

namespace skyweave {

using SteadyClock = std::chrono::steady_clock;

class Inbox {
 public:
  void push(Message m);
  // The oldest message, waiting for one until `until` (nullopt on timeout).
  std::optional<Message> pop_until(SteadyClock::time_point until);

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<Message> messages_;
};

}  // namespace skyweave
