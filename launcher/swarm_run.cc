#include "launcher/swarm_run.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/io/run_directory.h"
#include "common/io/run_state.h"
#include "common/transport/dds/dds_transport.h"
#include "common/transport/dds/hub_discovery.h"
#include "common/transport/dds/profiles.h"
#include "common/transport/dds/shm_cleanup.h"
#include "common/transport/dds/static_discovery.h"
#include "common/transport/topology.h"
#include "launcher/collect_run.h"
#include "launcher/collector.h"
#include "launcher/common_options.h"
#include "launcher/domain_lock.h"
#include "launcher/host_udp.h"
#include "launcher/restarts.h"
#include "launcher/resume.h"
#include "launcher/run_record.h"
#include "launcher/supervisor.h"

namespace skyweave {
namespace {

// A run id unique on this machine: the launcher's pid and the start time.
std::string make_run_id() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return "swarm-" + std::to_string(::getpid()) + "-" +
         std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(now).count());
}

}  // namespace

std::string pick_discovery(const DdsConfig& dds, const dds::ProfileDiscovery& profile) {
  if (dds.discovery != "auto") return dds.discovery;
  if (dds.transport == "shm" || !dds.discovery_server.empty() || !profile.simple) return "simple";
  return dds.transport == "default" && !profile.udpv4 ? "simple" : "hubs";
}

std::string pick_endpoint_discovery(const DdsConfig& dds) {
  if (dds.endpoint_discovery != "auto") return dds.endpoint_discovery;
  return dds::why_not_static(dds) ? "simple" : "static";
}

PickedDomain pick_domain(int domain, int participants, const std::string& discovery,
                         std::size_t start) {
  if (domain != 0) return {domain, std::nullopt};
  if (discovery != "hubs") return {1 + static_cast<int>(start % 200), std::nullopt};
  // Domains whose hub ports lie below the ephemeral range first: there no other socket can take
  // them between this check and the participants' binds. `start` picks where among them to
  // begin, so that launchers rarely contend for one lock.
  std::vector<int> below, above;
  for (int d = 1; d <= 200; ++d) {
    (dds::hub_ports_below_ephemeral(d, participants) ? below : above).push_back(d);
  }
  for (const std::vector<int>* candidates : {&below, &above}) {
    for (std::size_t k = 0; k < candidates->size(); ++k) {
      const int d = (*candidates)[(start + k) % candidates->size()];
      auto lock = DomainLock::try_take(d);
      if (!lock) continue;  // another launcher's swarm is on it, or about to be
      if (dds::hub_ports_free(d, participants)) return {d, std::move(lock)};
    }
  }
  throw std::runtime_error("dds.domain: no domain in 1..200 has the UDP ports of " +
                           std::to_string(participants) +
                           " participants free for dds.discovery hubs; set dds.discovery simple");
}

std::string swarm_transport(const DdsConfig& dds, bool restart_on_failure) {
  if (!restart_on_failure) return dds.transport;
  if (dds.transport == "shm") {
    throw std::invalid_argument(
        "dds.transport shm does not go with --restart on-failure: a process killed outright "
        "leaves its shared-memory port holding its peers' buffers; use udp (or default), or "
        "--restart never");
  }
  return "udp";
}

std::string program_dir() {
  return std::filesystem::canonical("/proc/self/exe").parent_path().string();
}

void run_swarm(const Config& base, const SwarmOptions& given) {
  SwarmOptions options = given;
  // The children are told the same file whatever their working directory.
  if (!options.dds_profile.empty())
    options.dds_profile = std::filesystem::absolute(options.dds_profile).string();
  const bool resume = options.resume;
  // A bad --out is a bad command line: refused before a domain is taken or anything is written.
  if (!resume) RunDirectory::require_new(options.out_dir);
  // Also reads FASTRTPS_DEFAULT_PROFILES_FILE: a bad file stops the run before any child starts.
  const dds::ProfileDiscovery profile = dds::default_profile_discovery(options.dds_profile);
  Config config = base;
  const std::string run_id = options.run_id.empty() ? make_run_id() : options.run_id;
  config.dds.transport = swarm_transport(base.dds, options.restart_on_failure);
  config.dds.discovery = pick_discovery(config.dds, profile);
  config.dds.endpoint_discovery = pick_endpoint_discovery(config.dds);
  // The run's config.yaml holds the period (auto resolved for this N), as every child uses it.
  config.dds = config.dds.of_swarm(config.scenario.uavs.count);
  // Refused here rather than by every child once it started (auto may not have become hubs).
  dds::check_endpoint_discovery(config.dds);
  // Held until the swarm is over: no other launcher takes the domain meanwhile.
  // Participant ids are topology indices (topology.h participant_index).
  const PickedDomain picked = pick_domain(
      base.dds.domain, static_cast<int>(swarm_topology(base.scenario.uavs.count).size()),
      config.dds.discovery, std::hash<std::string>{}(run_id));
  config.dds.domain = picked.domain;
  const int n = config.scenario.uavs.count;

  RunDirectory run = resume ? RunDirectory::reopen(options.out_dir) : RunDirectory(options.out_dir);
  RunStateMarker state(run, "swarm");
  const RunRecord record{"swarm", run_id, options.episodes, options.policy,
                         RunDds{config.dds.domain, config.dds.discovery, options.dds_profile}};
  record_run(run, config, record,
             resume ? std::optional(options.start.train_episodes) : std::nullopt);
  // What another DDS program needs to join (run.json has it too); one line, before any child.
  spdlog::info("swarm: run {} on DDS domain {}, discovery {}{}{}", run_id, config.dds.domain,
               config.dds.discovery,
               config.dds.endpoint_discovery == "static" ? ", static endpoint discovery" : "",
               config.dds.extra_readers > 0
                   ? ", waiting for " + std::to_string(config.dds.extra_readers) +
                         " extra reader(s) before the first slot"
                   : std::string());
  Collector collector(config, run,
                      CollectorOptions{"swarm", options.episodes, true,
                                       resume ? options.start.train_episodes : -1, run_id});
  const std::string config_path = (run.path() / "config.yaml").string();
  std::filesystem::create_directories(run.path() / "logs");
  // The journals of an earlier launch of this directory (a resumed run) belong to processes that
  // started from somewhere else: every role starts afresh from the checkpoint.
  const std::filesystem::path journals = run.path() / "journal";
  std::filesystem::remove_all(journals);
  std::string resume_file = options.resume_file;
  if (options.restart_on_failure) {
    std::filesystem::create_directories(journals);
    // The BS overwrites the checkpoint it resumed from; a restarted BS must start from the same
    // one as its predecessor.
    if (!resume_file.empty()) {
      const std::filesystem::path copy = journals / "resumed-from.bin";
      std::filesystem::copy_file(resume_file, copy);
      resume_file = copy.string();
    }
  }
  std::map<std::string, std::filesystem::path> journal_of;

  // Children read the run's resolved config.yaml: every process sees exactly the same scenario.
  const std::string bin = program_dir();
  auto child = [&](const std::string& name, const std::string& program,
                   std::vector<std::string> extra) {
    std::vector<std::string> argv{bin + "/" + program,
                                  "--config",
                                  config_path,
                                  "--run-id",
                                  run_id,
                                  "--discovery-timeout",
                                  std::to_string(options.discovery_timeout_s)};
    if (!options.dds_profile.empty())
      argv.insert(argv.end(), {"--dds-profile", options.dds_profile});
    argv.insert(argv.end(), extra.begin(), extra.end());
    const std::string file = role_file_stem(name);
    if (options.restart_on_failure) {
      journal_of[name] = journals / (file + ".journal");
      argv.insert(argv.end(), {"--journal", journal_of[name].string()});
    }
    return ChildSpec{name, argv, {}, (run.path() / "logs" / (file + ".log")).string()};
  };
  const std::string episodes = std::to_string(options.episodes);
  const std::string start_episode = std::to_string(options.start.episode);
  std::vector<ChildSpec> children;
  children.push_back(
      child("env", "skyweave-env", {"--episodes", episodes, "--start-episode", start_episode}));
  std::vector<std::string> bs_args{"--episodes", episodes};
  if (config.learn.learns()) {
    bs_args.insert(bs_args.end(), {"--checkpoint-dir", (run.path() / "checkpoints").string()});
    if (!resume_file.empty()) bs_args.insert(bs_args.end(), {"--resume", resume_file});
  }
  children.push_back(child("bs", "skyweave-bs", bs_args));
  for (int id = 1; id <= n; ++id) {
    children.push_back(child(uav_name(id), "skyweave-uav",
                             {"--id", std::to_string(id), "--policy", options.policy, "--episodes",
                              episodes, "--start-episode", start_episode, "--train-slot",
                              std::to_string(options.start.train_slot)}));
  }

  // Segments left by an earlier run whose processes were killed too hard to clean up after
  // themselves (a launcher's death alone leaves nothing: its children remove what it left).
  remove_stale_fastdds_shm();
  if (picked.lock) picked.lock->share_with_children();
  InterruptFlag interrupt;
  Restarts restarts(journal_of, options.restart_limit);
  Supervisor supervisor(
      std::move(children),
      options.restart_on_failure
          ? Supervisor::FailureHandler([&](const ChildSpec& c, const std::string& why) {
              return restarts.on_failure(c, why);
            })
          : Supervisor::FailureHandler(),
      std::chrono::milliseconds(std::llround(options.restart_delay_s * 1000.0)));
  std::string failure;
  TransportStats launcher_stats;  // its foreign samples go into the summary
  const std::optional<std::uint64_t> drops_before = host_udp_receive_buffer_errors();
  try {
    supervisor.start();
    DdsOptions dds =
        launcher_dds_options(config, run_id, options.dds_profile, options.discovery_timeout_s);
    // Checked by the DDS loop between messages: a dead child or Ctrl-C ends the run at once
    // instead of after the stall timeout.
    dds.watchdog = [&]() -> std::optional<std::string> {
      if (interrupt.requested()) return "interrupted by " + signal_name(interrupt.signal_number());
      return supervisor.poll();
    };
    run_role_over_dds(collector, dds, &launcher_stats);
    // Every role sent its final metrics (which it sends last): the run's results are all in and
    // the children exit on their own. One that dies now, in its teardown, is not started again
    // and the run keeps its results (a Fast DDS 2.9 assertion on a peer's lease, while 128 UAV
    // participants left at once, killed an env that had finished).
    const std::size_t failed_before = supervisor.failures().size();
    supervisor.stop_restarting();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!supervisor.all_exited() && std::chrono::steady_clock::now() < deadline) {
      supervisor.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!supervisor.all_exited()) throw std::runtime_error("children did not exit after the run");
    for (std::size_t k = failed_before; k < supervisor.failures().size(); ++k) {
      spdlog::warn(
          "swarm: {} after its role had finished; the run's results were all in and "
          "are kept (its log says more)",
          supervisor.failures()[k]);
    }
  } catch (const std::exception& e) {
    failure = e.what();
  }
  supervisor.stop_all();
  remove_stale_fastdds_shm();
  collector.add_foreign(launcher_stats);
  if (const auto drops_after = host_udp_receive_buffer_errors(); drops_before && drops_after) {
    const std::uint64_t dropped = *drops_after - *drops_before;
    collector.set_udp_receive_buffer_errors(dropped);
    if (dropped > 0) {
      spdlog::warn(
          "swarm: the kernel dropped {} UDP datagrams on this host for want of socket receive "
          "buffer while the run went on (every socket of the host counted); a dropped sample "
          "waits for its writer's next heartbeat (dds.heartbeat_ms). dds.udp_receive_buffer_kb "
          "is {} (0: each socket asks for net.core.rmem_max)",
          dropped, config.dds.udp_receive_buffer_kb);
    }
  }
  if (!failure.empty()) {
    const std::string error =
        "swarm stopped: " + failure + " (logs in " + (run.path() / "logs").string() + ")";
    collector.write_summary(true, error, restarts.restarts());
    if (interrupt.requested()) {
      state.interrupt(error);
    } else {
      state.fail(error);
    }
    throw std::runtime_error(error);
  }
  collector.write_summary(true, std::nullopt, restarts.restarts());
  state.complete();
}

void add_swarm(CLI::App& app, Commands& commands) {
  struct Args {
    RunArgs run;
    SwarmOptions swarm;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "swarm", "run the env, N UAV and the BS roles as processes over Fast DDS on this machine");
  add_run_options(*cmd, a->run);
  add_policy_option(*cmd, a->swarm.policy);
  cmd->add_option("--dds-profile", a->swarm.dds_profile,
                  "Fast DDS XML profiles file, passed to every process");
  cmd->add_option("--run-id", a->swarm.run_id, "run id (default: swarm-PID-MILLISECONDS)");
  add_discovery_timeout_option(*cmd, a->swarm.discovery_timeout_s);
  add_restart_option(*cmd, a->swarm.restart_on_failure,
                     "on-failure: a role process that dies is started again and continues where "
                     "it died (from its journal, DIR/journal); never: its death stops the run");
  cmd->add_option("--restart-limit", a->swarm.restart_limit,
                  "deaths in a row of one process at one slot before the run stops")
      ->check(CLI::PositiveNumber)
      ->default_str("3");
  cmd->add_option("--restart-delay", a->swarm.restart_delay_s,
                  "seconds a role process that died stays down before it is started again")
      ->check(CLI::NonNegativeNumber)
      ->default_str("0");
  commands.add(cmd, [cmd, a] {
    SwarmOptions& swarm = a->swarm;
    std::optional<ResumePlan> plan;
    const Config config = read_run_config(*cmd, a->run, plan);
    swarm.episodes = plan ? plan->episodes : a->run.episodes;
    swarm.out_dir = plan ? a->run.resume : a->run.out.empty() ? default_out("swarm") : a->run.out;
    if (plan) {
      swarm.resume = true;
      swarm.resume_file = plan->checkpoint.string();
      swarm.start = plan->start;
    }
    run_swarm(config, swarm);
    std::cout << "run directory: " << swarm.out_dir << "\n";
    return 0;
  });
}

}  // namespace skyweave
