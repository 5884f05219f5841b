#include "common/transport/dds/dispatcher.h"

#include <utility>

namespace skyweave::dds {

Dispatcher::Dispatcher(Role& role, Port& port, TransportStats& stats)
    : role_(role),
      port_(port),
      stats_(stats),
      last_message_(SteadyClock::now().time_since_epoch().count()) {}

void Dispatcher::deliver(Message m) {
  if (failed_ || !role_.wants(m)) return;
  if (owner_.load() != std::this_thread::get_id()) {
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (lock.owns_lock() && failed_) return;
    // Handled here only if nothing queued is older: the inbox keeps each writer's order.
    if (lock.owns_lock() && live_ && inbox_.empty()) {
      const Owner owner(owner_);
      const std::optional<TimeNs> deadline = role_.next_deadline();
      try {
        handle(m);
      } catch (...) {
        // Fast DDS's thread must not see it: the role's thread rethrows it.
        error_ = std::current_exception();
        failed_ = true;
        inbox_.wake();
        return;
      }
      if (role_.finished() || role_.next_deadline() != deadline) inbox_.wake();
      return;
    }
  }
  inbox_.push(std::move(m));
}

void Dispatcher::go_live() {
  std::lock_guard lock(mutex_);
  live_ = true;
  // The stall watchdog counts from the start of the run, not from discovery.
  last_message_ = SteadyClock::now().time_since_epoch().count();
}

bool Dispatcher::handle_next(SteadyClock::time_point until) {
  {
    std::lock_guard lock(mutex_);
    rethrow_error();
  }
  if (!inbox_.wait_until(until)) return false;
  std::lock_guard lock(mutex_);
  rethrow_error();
  const Owner owner(owner_);
  // Only this thread pops: what it saw is still there.
  std::optional<Message> m = inbox_.try_pop();
  if (m) handle(*m);
  return m.has_value();
}

bool Dispatcher::finished() {
  std::lock_guard lock(mutex_);
  rethrow_error();
  return role_.finished();
}

void Dispatcher::close() {
  std::lock_guard lock(mutex_);
  failed_ = true;
}

SteadyClock::time_point Dispatcher::last_message() const {
  return SteadyClock::time_point(SteadyClock::duration(last_message_.load()));
}

void Dispatcher::handle(const Message& m) {
  stats_[topic_of(m)].samples_taken += 1;
  if (topic_of(m) == Topic::kReady) return;  // late or repeated; start-up is over
  if (role_.finished()) return;
  const std::uint64_t before = role_.progress();
  role_.on_message(m, port_);
  const std::uint64_t after = role_.progress();
  if (after == 0 || after != before) {
    last_message_ = SteadyClock::now().time_since_epoch().count();
  }
}

void Dispatcher::rethrow_error() {
  if (error_) std::rethrow_exception(error_);
}

}  // namespace skyweave::dds
