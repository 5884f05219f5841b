#include "common/transport/dds/inbox.h"

#include <utility>

namespace skyweave {

void Inbox::push(Message m) {
  {
    std::lock_guard lock(mutex_);
    messages_.push_back(std::move(m));
  }
  arrived_.notify_one();
}

std::optional<Message> Inbox::pop_until(SteadyClock::time_point until) {
  std::unique_lock lock(mutex_);
  arrived_.wait_until(lock, until, [this] { return !messages_.empty() || woken_; });
  woken_ = false;
  if (messages_.empty()) return std::nullopt;
  return take_front();
}

std::optional<Message> Inbox::try_pop() {
  std::lock_guard lock(mutex_);
  if (messages_.empty()) return std::nullopt;
  return take_front();
}

Message Inbox::take_front() {
  Message m = std::move(messages_.front());
  messages_.pop_front();
  return m;
}

bool Inbox::wait_until(SteadyClock::time_point until) {
  std::unique_lock lock(mutex_);
  arrived_.wait_until(lock, until, [this] { return !messages_.empty() || woken_; });
  woken_ = false;
  return !messages_.empty();
}

void Inbox::wake() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  arrived_.notify_one();
}

bool Inbox::empty() {
  std::lock_guard lock(mutex_);
  return messages_.empty();
}

}  // namespace skyweave
