// Runs one role (port.h) as one process of a swarm over Fast DDS (README.md, docs/protocol.md). The
// process gets one DomainParticipant on `dds.domain`, one writer per topic the topology says it
// publishes and one reader per topic it subscribes, with the QoS of qos.h.
//
// Start-up ("ready protocol"): when every writer matched as many readers of the run's processes as
// the topology expects (expected_readers), every writer also `dds.extra_readers` readers of other
// participants (recorders: a participant whose user data does not carry this run's id), and every
// reader as many writers (expected_writers), the process publishes
// msg::Ready{run_id, self} on skyweave/ready (transient local). Role::start is called once a Ready
// of this run_id has arrived from every other participant of the topology (and, with extra
// readers, once every reader of its own Ready acknowledged it: then they know all its writers,
// dds_transport.cc ready_acknowledged). Ready samples are
// consumed here; the role never sees them. Samples taken before start are kept and delivered
// right after it.
//
// Writers: a sample whose participant does not hold the role that may write it (a recorder's, a
// rogue's, another run's, a forgery in another role's name) is dropped as it is taken, before the
// dispatcher, and counted by topic (writer_binding.h; Port::traffic foreign_samples).
//
// Isolation of concurrent runs: the launcher gives each run its own domain; the run id is also in
// the participant's user data ("run_id=RUN;self=SELF") and name ("skyweave RUN SELF", or
// "NAME SELF" under an XML profile that names the participant NAME). A participant of another run
// holds no role of this one: its samples are foreign.
//
// XML profiles: the participant starts from the default participant profile of
// FASTRTPS_DEFAULT_PROFILES_FILE and `profile_file` (profiles.h); the run's domain, identity,
// partitions, topic QoS, hub discovery or server and an explicit dds.transport go on top.
//
// Threads: the role is called by one thread at a time, the calling one or a Fast DDS listener
// thread (dispatcher.h); a timer thread writes samples held back by PublishOptions::delay_ms, in
// (due time, publish order). A role with a thread of its own (the BS's training) is handed a wake
// (Role::set_wake) that makes the calling thread ask for its next deadline again.
//
// Discovery Server: a non-empty `dds.discovery_server` (HOST:PORT) makes the participant a CLIENT
// of a server started as `fast-discovery-server -i 0 -l IP -p PORT` (GUID prefix
// 44.53.00.5f.45.50.52.4f.53.49.4d.41).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/transport/dds/transport_stats.h"
#include "common/transport/port.h"
#include "common/transport/topology.h"

namespace skyweave {

struct DdsOptions {
  std::string run_id;                 // every sample's run_id; also in the participant identity
  std::string self;                   // this participant's name in the topology ("uav 2")
  std::vector<Participant> topology;  // swarm_topology(N) or a test's own
  DdsConfig dds;                      // domain, transport, discovery server
  std::string profile_file;           // Fast DDS XML profiles (--dds-profile); empty = none
  double stall_s = 30;                // lockstep watchdog
  double discovery_timeout_s = 60;    // until every participant is ready
  // A process started again in place of one that died (its role replays a journal): it takes a
  // participant id beyond the topology's, so its ports are new. The dead process's shared-memory
  // ports cannot be taken over: its peers keep them mapped and stop hearing from the new one.
  bool rejoin = false;
  // A participant that joins a run already under way without being one of its processes (a
  // monitor, the test suite's rogue): it starts once its own endpoints matched, with no Ready
  // exchange (the run's launcher answers only the run's processes).
  bool join_running = false;
  // For latency jitter: roles draw PublishOptions::delay_ms from it; the adapter only holds back.
  std::uint64_t jitter_seed = 0;
  // Called on the role's thread between messages and at least every 100 ms while waiting (also
  // during discovery); a returned text ends the run with std::runtime_error(text). The launcher
  // uses it to stop at once when a child dies or on Ctrl-C instead of after stall_s.
  std::function<std::optional<std::string>()> watchdog;
};

// Runs `role` over Fast DDS until role.finished(), then waits (at most 5 s) until readers have
// acknowledged what it wrote, and deletes every DDS entity (also when throwing). Counts traffic
// into `stats` if given. Throws std::runtime_error on failure:
//   "discovery: after 60 s without progress, still waiting for bs, uav 3" (discovery_patience.h)
//   "stall: no message for 30 s; env is waiting for the action of uav 2"
void run_role_over_dds(Role& role, const DdsOptions& options, TransportStats* stats = nullptr);

}  // namespace skyweave
