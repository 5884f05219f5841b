#include "common/transport/inprocess/bus.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skyweave {

void InProcessBus::publish(const Message& m, const PublishOptions& options) {
  const auto delay_ns = static_cast<TimeNs>(std::llround(options.delay_ms * 1e6));
  queue_.push(Pending{now_ + std::max<TimeNs>(delay_ns, 0), seq_++, m});
  ++messages_[static_cast<int>(topic_of(m))];
}

bool InProcessBus::all_finished() const {
  return std::all_of(roles_.begin(), roles_.end(), [](const Role* r) { return r->finished(); });
}

void InProcessBus::deliver(const Message& m) {
  const TopicSet bit = topic_bit(topic_of(m));
  for (Role* r : roles_) {
    if ((r->subscriptions() & bit) && !r->finished() && r->wants(m)) r->on_message(m, *this);
  }
}

void InProcessBus::run() {
  for (Role* r : roles_) r->start(*this);
  while (!all_finished()) {
    // The earliest role deadline competes with the earliest due message; messages win ties so
    // that what arrives exactly at a deadline is still in time.
    Role* next_role = nullptr;
    TimeNs deadline = 0;
    for (Role* r : roles_) {
      if (r->finished()) continue;
      if (auto d = r->next_deadline(); d && (!next_role || *d < deadline)) {
        next_role = r;
        deadline = *d;
      }
    }
    if (!queue_.empty() && (!next_role || queue_.top().due <= deadline)) {
      // top() is const; moving the message out before pop() spares a copy, and the ordering keys
      // (due, seq) stay intact for the heap's last comparisons.
      Pending p = std::move(const_cast<Pending&>(queue_.top()));
      queue_.pop();
      now_ = std::max(now_, p.due);
      deliver(p.message);
    } else if (next_role) {
      now_ = std::max(now_, deadline);
      next_role->on_deadline(now_, *this);
    } else {
      std::string waiting;
      for (const Role* r : roles_) {
        if (r->finished()) continue;
        if (!waiting.empty()) waiting += "; ";
        waiting += r->name();
        if (auto w = r->waiting_for(); !w.empty()) waiting += " waits for " + w;
      }
      throw std::runtime_error("stall: nothing left to deliver; " + waiting);
    }
  }
}

}  // namespace skyweave
