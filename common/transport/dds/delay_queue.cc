#include "common/transport/dds/delay_queue.h"

#include <utility>

namespace skyweave {

void DelayQueue::push(SteadyClock::time_point due, Message m) {
  heap_.push(Entry{due, next_sequence_++, std::move(m)});
}

std::optional<SteadyClock::time_point> DelayQueue::next_due() const {
  if (heap_.empty()) return std::nullopt;
  return heap_.top().due;
}

std::vector<Message> DelayQueue::pop_due(SteadyClock::time_point now) {
  std::vector<Message> due;
  while (!heap_.empty() && heap_.top().due <= now) {
    // priority_queue::top is const; the entry is discarded right after, so moving out is safe.
    due.push_back(std::move(const_cast<Entry&>(heap_.top()).message));
    heap_.pop();
  }
  return due;
}

}  // namespace skyweave
