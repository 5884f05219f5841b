// `skyweave swarm`: the env, N UAV processes and the BS as separate processes on this machine,
// talking over Fast DDS on a domain and run id of their own; the launcher joins the domain as the
// collector and writes the run directory (docs/protocol.md, docs/outputs.md). A child that dies
// is started again and continues where it died (launcher/restarts.h), unless --restart never. On
// Ctrl-C or a failure it cannot restart it stops every child, removes the run's Fast DDS
// shared-memory segments and exits non-zero.
#pragma once

#include <string>

#include "common/io/config.h"
#include "common/protocol/episode_schedule.h"
#include "launcher/command.h"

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

// `skyweave swarm` on `app`: the run options (common_options.h), --policy and the options of
// the processes.
void add_swarm(CLI::App& app, Commands& commands);

// The folder of the running executable: skyweave-env, -uav and -bs are looked up beside it.
std::string program_dir();

}  // namespace skyweave
