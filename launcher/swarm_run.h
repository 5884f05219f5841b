// `skyweave swarm`: the env, N UAV processes and the BS as separate processes on this machine,
// talking over Fast DDS on a domain and run id of their own; the launcher joins the domain as the
// collector and writes the run directory (docs/protocol.md, docs/outputs.md). A child that dies
// is started again and continues where it died (launcher/restarts.h), unless --restart never. On
// Ctrl-C or a failure it cannot restart it stops every child, removes the run's Fast DDS
// shared-memory segments and exits non-zero.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "common/io/config.h"
#include "common/protocol/episode_schedule.h"
#include "common/transport/dds/profiles.h"
#include "launcher/command.h"
#include "launcher/domain_lock.h"

namespace skyweave {

struct SwarmOptions {
  std::string policy = "hover";
  int episodes = 1;
  std::string out_dir;
  std::string dds_profile;
  std::string run_id;  // empty: "swarm-PID-MILLISECONDS"
  double discovery_timeout_s = 60.0;
  // --restart on-failure (default): a role process that dies is started again on its journal;
  // never: its death stops the run. restart_limit: deaths in a row at one position it survives.
  bool restart_on_failure = true;
  int restart_limit = 3;
  // --restart-delay: seconds a dead role stays down before it is started again (to see what its
  // absence does, e.g. a UAV lost in realtime); 0: at once.
  double restart_delay_s = 0.0;
  // A resumed run (`--resume`): out_dir is continued from `start`; the BS restores resume_file,
  // which is empty when the run starts over (an interrupted run without a checkpoint).
  bool resume = false;
  std::string resume_file;
  StartPoint start;
};

// Throws std::runtime_error naming the failed process ("uav 2 was killed by signal 9 (SIGKILL)"),
// std::invalid_argument when another process runs out_dir's run. DIR/state.json says how it ended.
void run_swarm(const Config& config, const SwarmOptions& options);

// The Fast DDS transport of a swarm's processes. A swarm that restarts its children runs over UDP:
// a process killed outright leaves its shared-memory port holding buffers of its peers' segments,
// which are never given back, so their later samples to others stall (docs/protocol.md, "Crash
// survival"). So `default` becomes `udp` there and `shm` is refused (std::invalid_argument).
std::string swarm_transport(const DdsConfig& dds, bool restart_on_failure);

// dds.discovery auto: every process of this swarm is on this host, so hub discovery (N instead of
// N^2 participant pairs) unless the transport has no UDP, a discovery server was asked for, or
// the XML profile has a discovery of its own (a server's client, say), which hubs would replace.
// Any other value is returned as it is.
std::string pick_discovery(const DdsConfig& dds, const dds::ProfileDiscovery& profile);

// dds.endpoint_discovery auto, once dds.discovery is picked: static (hundreds of processes start
// in seconds) where it works, that is under hub discovery with no dds.extra_readers, discovery
// server or DDS Security; simple otherwise. Any other value is returned as it is. A participant
// that joins from outside without being announced as an extra reader (`skyweave record` without
// them, another vendor's subscriber) never matches a static run: such a run asks for simple.
std::string pick_endpoint_discovery(const DdsConfig& dds);

// dds.domain 0 (the default) lets the launcher pick one per run, so two swarms on one machine do
// not share a domain; Fast DDS maps domains above 232 to invalid UDP ports. With hub discovery
// every process has fixed ports (participant ids 0 .. participants-1), so a domain whose ports
// another run holds is passed over, and the domain is held (DomainLock) until the run's last
// process has ended. `start` (a hash of the run) spreads launchers over the domains. A `domain`
// other than 0 is kept. Throws std::runtime_error when no domain in 1..200 has the ports free.
struct PickedDomain {
  int domain = 0;
  std::optional<DomainLock> lock;
};
PickedDomain pick_domain(int domain, int participants, const std::string& discovery,
                         std::size_t start);

// `skyweave swarm` on `app`: the run options (common_options.h), --policy and the options of
// the processes.
void add_swarm(CLI::App& app, Commands& commands);

// The folder of the running executable: skyweave-env, -uav and -bs are looked up beside it.
std::string program_dir();

}  // namespace skyweave
