// The port between a role's logic and a transport (README.md, STYLE section 3): a role is a
// single-threaded reactive state machine; it gets every message of the topics it subscribes to
// through on_message and answers through Port::publish. Two transports implement the wiring:
// in-process (`skyweave sim`, one thread, FIFO) and Fast DDS (`skyweave swarm`, one process per
// role). A role's outputs must depend only on the messages it received, never on their
// interleaving, so both give identical results in lockstep.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/transport/message.h"
#include "common/transport/traffic.h"

namespace skyweave {

// Time in ns as the transport tells it: CLOCK_REALTIME over DDS (comparable between processes
// and, with NTP, hosts: report ages are differences of these), a virtual clock in-process (so a
// realtime run with emulated latency is deterministic in `skyweave sim`). Roles never read a clock
// themselves; they ask their port.
using TimeNs = std::int64_t;

struct PublishOptions {
  // Emulated link latency (`latency.*`): the DDS adapter holds the sample back this long.
  double delay_ms = 0.0;
};

class Port {
 public:
  virtual ~Port() = default;
  virtual void publish(const Message& m, const PublishOptions& options = {}) = 0;
  virtual TimeNs now() const = 0;
  // What this process's transport moved so far (traffic.h); nothing for a transport that does not
  // measure (in-process), so a role adds it unconditionally.
  virtual Traffic traffic() const { return {}; }
};

class Role {
 public:
  virtual ~Role() = default;
  // "env", "bs", "uav 3", "launcher": names processes in errors and metrics.
  virtual std::string name() const = 0;
  virtual TopicSet subscriptions() const = 0;
  // Called once when the transport is ready (every expected peer matched).
  virtual void start(Port& out) = 0;
  virtual void on_message(const Message& m, Port& out) = 0;
  // Whether a sample of a subscribed topic concerns this role at all (another UAV's observation
  // on the keyed topic does not). Samples it declines are dropped before they cost a wake-up.
  // Called from transport threads: it may read only what is fixed at construction.
  virtual bool wants(const Message& /*m*/) const { return true; }
  // Realtime clock: the next time (Port::now() scale) the role wants on_deadline (nullopt: none).
  virtual std::optional<TimeNs> next_deadline() const { return std::nullopt; }
  virtual void on_deadline(TimeNs /*now*/, Port& /*out*/) {}
  // A role that also works on a thread of its own (the BS's training) is handed `wake`, to call on
  // that thread when the work has something to publish: the transport then asks next_deadline()
  // again at once and calls on_deadline() when it is due. Called before start() by a transport
  // whose role thread can be woken (Fast DDS), and with an empty function before that transport
  // goes away; a role never handed one does all its work in its events (in-process, where one
  // thread runs every role).
  virtual void set_wake(std::function<void()> /*wake*/) {}
  // The run is over for this role; its transport may shut down.
  virtual bool finished() const = 0;
  // In lockstep, what the role is waiting for ("the action of uav 2"); for stall errors.
  virtual std::string waiting_for() const { return {}; }
  // A count that grows whenever a sample moved the role on (one it used, not one it rejected).
  // The lockstep stall watchdog restarts only then, so that samples the role cannot use (a flood
  // of stale or malformed ones) do not hide a stall. 0, a role that does not count: every sample.
  virtual std::uint64_t progress() const { return 0; }

  // Snapshots, which spare a restarted role the replay of its whole journal (common/app/
  // journaled_role.h). A role that can write its whole state between two events says so, and
  // after each event whether a snapshot is due; restore_state() into a role built as this one
  // was, instead of start(), gives back the same role.
  virtual bool saves_state() const { return false; }
  virtual bool snapshot_due() const { return false; }
  virtual std::vector<std::uint8_t> save_state() const { return {}; }
  virtual void restore_state(std::span<const std::uint8_t> /*state*/) {
    throw std::logic_error(name() + " keeps no snapshots");
  }
  // After a journal's replay, before the first live event: a role whose own thread produced
  // outputs during the replay publishes again what its peers may lack (the dead process may have
  // died before it sent them; receivers drop what they have).
  virtual void after_replay(Port& /*out*/) {}
};

}  // namespace skyweave
