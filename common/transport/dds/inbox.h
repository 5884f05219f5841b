// The queue between Fast DDS's listener threads and the role's thread (dispatcher.h): listeners
// push the samples they do not hand to the role themselves, the role's thread pops them.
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
  // The oldest message, waiting for one until `until` or a wake() (nullopt then).
  std::optional<Message> pop_until(SteadyClock::time_point until);
  // The oldest message if one is queued, without waiting.
  std::optional<Message> try_pop();
  // Whether a message is queued, waiting for one until `until` or a wake().
  bool wait_until(SteadyClock::time_point until);
  void wake();
  bool empty();

 private:
  Message take_front();  // mutex_ held, not empty

  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<Message> messages_;
  bool woken_ = false;
};

}  // namespace skyweave
