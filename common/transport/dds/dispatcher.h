// Hands every sample a Fast DDS listener thread takes to the role, keeping the role
// single-threaded (port.h) and each writer's samples in order.
//
// A sample is handled on the listener thread that took it when the role is free and nothing waits
// in the inbox before it; otherwise it is queued and the role's own thread handles it. Handing
// each sample to another thread costs a wake-up per hop, which on a 2-core machine is most of a
// lockstep slot (docs/performance.md "The swarm over Fast DDS"). A sample delivered while the role
// runs on the same thread (a role's write to its own reader: proposals, ready) is queued, never
// handled re-entrantly.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "common/transport/dds/inbox.h"
#include "common/transport/dds/transport_stats.h"
#include "common/transport/port.h"

namespace skyweave::dds {

class Dispatcher {
 public:
  Dispatcher(Role& role, Port& port, TransportStats& stats);

  // Listener threads. Samples the role does not want are dropped; before go_live() every other
  // is queued (start-up reads them through pop_until).
  void deliver(Message m);

  // Role's thread, start-up only: the next queued sample, handled by the caller; nullopt at
  // `until` or on a wake().
  std::optional<Message> pop_until(SteadyClock::time_point until) {
    return inbox_.pop_until(until);
  }

  // Role's thread: runs `f` with the role locked (start, backlog, deadlines); after go_live() only
  // through here or handle_next may the role be touched.
  template <class F>
  auto locked(F&& f) {
    std::lock_guard lock(mutex_);
    const Owner owner(owner_);
    return f();
  }
  // From now on samples may be handled on the listener threads (and the stall clock runs).
  void go_live();

  // Role's thread: handles the oldest queued sample, waiting for one until `until`. Returns false
  // on timeout or when a listener thread changed what the role's thread waits for (the role
  // finished, its next deadline moved). Rethrows what the role threw on a listener thread.
  bool handle_next(SteadyClock::time_point until);

  // Any thread: the role's thread looks at the role's next deadline again (Role::set_wake).
  void wake() { inbox_.wake(); }

  bool finished();
  // Drops every later sample and waits for one being handled: before the port or role go away.
  void close();
  // When the role last moved on with a sample (Role::progress), on any thread (the stall
  // watchdog's clock).
  SteadyClock::time_point last_message() const;

 private:
  // The thread that holds mutex_, so that a re-entrant delivery can tell.
  struct Owner {
    explicit Owner(std::atomic<std::thread::id>& o) : owner(o) {
      owner = std::this_thread::get_id();
    }
    ~Owner() { owner = std::thread::id(); }
    std::atomic<std::thread::id>& owner;
  };

  // With mutex_ held.
  void handle(const Message& m);
  void rethrow_error();

  Role& role_;
  Port& port_;
  TransportStats& stats_;
  Inbox inbox_;
  std::mutex mutex_;  // the role: one thread at a time
  std::atomic<std::thread::id> owner_{};
  bool live_ = false;                // guarded by mutex_
  std::exception_ptr error_;         // guarded by mutex_
  std::atomic<bool> failed_{false};  // or closed
  std::atomic<SteadyClock::rep> last_message_;
};

}  // namespace skyweave::dds
