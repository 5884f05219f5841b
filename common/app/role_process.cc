#include "common/app/role_process.h"

#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "common/app/journaled_role.h"
#include "common/app/termination.h"
#include "common/protocol/topic_use.h"
#include "common/transport/dds/dds_transport.h"
#include "common/transport/topology.h"
#include "common/version/version.h"

namespace skyweave {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The role as it is, plus a log line when every process of the run is there: the log then tells
// discovery apart from the run.
class LoggedRole : public Role {
 public:
  LoggedRole(Role& role, const JournaledRole* journal)
      : role_(role), journal_(journal), created_(std::chrono::steady_clock::now()) {}
  std::string name() const override { return role_.name(); }
  TopicSet subscriptions() const override { return role_.subscriptions(); }
  void start(Port& out) override {
    spdlog::info("{}: every process of the run is ready after {:.1f} s; starting", role_.name(),
                 seconds_since(created_));
    role_.start(out);
    if (journal_ && journal_->replayed()) {
      const ReplaySummary& r = *journal_->replayed();
      spdlog::info(
          "{}: restarted: replayed {} journaled events{} in {:.2f} s ({} torn bytes cut off), sent "
          "{} output(s) again (the last event's, and what the role's own thread made); "
          "continuing",
          role_.name(), r.events, r.from_snapshot ? " after its snapshot" : "", r.seconds,
          r.torn_bytes, r.resent);
    }
  }
  void on_message(const Message& m, Port& out) override { role_.on_message(m, out); }
  bool wants(const Message& m) const override { return role_.wants(m); }
  std::optional<TimeNs> next_deadline() const override { return role_.next_deadline(); }
  void on_deadline(TimeNs now, Port& out) override { role_.on_deadline(now, out); }
  bool finished() const override { return role_.finished(); }
  void set_wake(std::function<void()> wake) override { role_.set_wake(std::move(wake)); }
  std::string waiting_for() const override { return role_.waiting_for(); }
  std::uint64_t progress() const override { return role_.progress(); }

 private:
  Role& role_;
  const JournaledRole* journal_;
  std::chrono::steady_clock::time_point created_;
};

}  // namespace

void add_role_process_options(CLI::App& app, RoleProcessArgs& a) {
  // --help shows every default, of these options and of the role's own, added after them.
  app.option_defaults()->always_capture_default();
  app.set_version_flag("--version", version_text(app.get_name()),
                       "print the version, git commit, compiler and target and exit");
  app.add_option("--config", a.config_path,
                 "scenario YAML (the launcher passes the run's config.yaml)")
      ->required();
  app.add_option("--run-id", a.run_id, "run id; every sample of the run carries it")->required();
  // No default shown: an empty list would print as "[]".
  app.add_option("--set", a.sets, "override a config key, KEY=VALUE (repeatable)")->default_str("");
  app.add_option("--dds-profile", a.dds_profile,
                 "Fast DDS XML profiles file (FASTRTPS_DEFAULT_PROFILES_FILE works too)");
  app.add_option("--discovery-timeout", a.discovery_timeout_s,
                 "seconds to wait for every process of the run to be ready");
  app.add_option("--journal", a.journal,
                 "journal of what the role handled; an existing one is replayed (a restart)")
      ->default_str("");
}

int run_role_process(int argc, char** argv, CLI::App& app, RoleProcessArgs& a,
                     const std::function<std::unique_ptr<Role>(const Config&)>& make_role) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  const std::string who = app.get_name();
  // The log of the process (DIR/logs/NAME.log in a swarm) on stderr, at SPDLOG_LEVEL (info by
  // default). Errors are printed apart, whatever the level, in the documented form.
  spdlog::set_default_logger(spdlog::stderr_color_mt(who));
  spdlog::cfg::load_env_levels();
  std::unique_ptr<Role> role;
  Config config;
  try {
    config = load_config(a.config_path, a.sets);
    role = make_role(config);
  } catch (const ConfigError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // A bad role option or input file (an unreadable checkpoint to resume from).
    std::cerr << who << ": error: " << e.what() << "\n";
    return 2;
  }
  const auto started = std::chrono::steady_clock::now();
  const int uavs = config.scenario.uavs.count;
  spdlog::info("{}: run {}, {} UAV{}, DDS domain {}, discovery {}, transport {}{}{}", role->name(),
               a.run_id, uavs, uavs == 1 ? "" : "s", config.dds.domain, config.dds.discovery,
               config.dds.transport,
               config.dds.discovery_server.empty() ? "" : ", server " + config.dds.discovery_server,
               a.dds_profile.empty() ? "" : ", XML profiles " + a.dds_profile);
  spdlog::info("{}: {}", role->name(), build_summary(who));
  TransportStats stats;
  // From here on a participant may exist: SIGTERM and SIGINT end the run in order.
  TerminationSignal termination(std::chrono::seconds(3), role->name());
  try {
    DdsOptions options;
    options.run_id = a.run_id;
    options.self = role->name();
    options.topology = swarm_topology(config.scenario.uavs.count, topic_use(config));
    options.dds = config.dds.of_swarm(uavs);
    // UDP alone has no segment to size.
    if (options.dds.shm_segment_kb == 0 && options.dds.transport != "udp") {
      options.dds.shm_segment_kb = a.shm_segment_kb;
    }
    if (options.dds.shm_segment_kb > 0) {
      spdlog::info("{}: shared-memory segment {} KiB", role->name(), options.dds.shm_segment_kb);
    }
    options.profile_file = a.dds_profile;
    options.stall_s = config.clock.stall_s;
    options.discovery_timeout_s = a.discovery_timeout_s;
    options.watchdog = [&] { return termination.stop_reason(); };
    std::optional<JournaledRole> journaled;
    if (!a.journal.empty()) {
      journaled.emplace(*role, a.journal);
      options.rejoin = journaled->restarting();
    }
    LoggedRole logged(journaled ? static_cast<Role&>(*journaled) : *role,
                      journaled ? &*journaled : nullptr);
    run_role_over_dds(logged, options, &stats);
    if (journaled) {
      spdlog::info(
          "{}: journal {} bytes, {} snapshot(s) written; {} redelivered sample(s) it had "
          "dropped",
          role->name(), journaled->journal_bytes(), journaled->snapshots(),
          journaled->dropped_as_journaled());
    }
  } catch (const std::exception& e) {
    if (termination.requested()) termination.end(role->name(), a.run_id);
    std::cerr << who << " (" << role->name() << "): error: " << e.what() << "\n";
    return 1;
  }
  std::uint64_t written = 0, bytes = 0, taken = 0;
  for (const TopicTraffic& t : stats.topics) {
    written += t.messages_written;
    bytes += t.bytes_written;
    taken += t.samples_taken;
  }
  if (termination.requested()) termination.end(role->name(), a.run_id);
  spdlog::info("{}: run {} done after {:.1f} s: wrote {} samples ({} bytes), took {}", role->name(),
               a.run_id, seconds_since(started), written, bytes, taken);
  return 0;
}

}  // namespace skyweave
