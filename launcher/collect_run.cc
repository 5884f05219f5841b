#include "launcher/collect_run.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "common/io/run_directory.h"
#include "common/io/run_state.h"
#include "common/protocol/topic_use.h"
#include "common/transport/topology.h"
#include "launcher/collector.h"
#include "launcher/common_options.h"
#include "launcher/run_record.h"
#include "launcher/supervisor.h"

namespace skyweave {

DdsOptions launcher_dds_options(const Config& config, const std::string& run_id,
                                const std::string& dds_profile, double discovery_timeout_s) {
  DdsOptions dds;
  dds.run_id = run_id;
  dds.self = "launcher";
  dds.topology = swarm_topology(config.scenario.uavs.count, topic_use(config));
  dds.dds = config.dds.of_swarm(config.scenario.uavs.count);
  dds.profile_file = dds_profile;
  dds.stall_s = config.clock.stall_s;
  dds.discovery_timeout_s = discovery_timeout_s;
  return dds;
}

void run_collect(const Config& config, const CollectOptions& o) {
  if (o.run_id.empty()) throw std::invalid_argument("collect needs the run's --run-id");
  RunDirectory run(o.out_dir);
  RunStateMarker state(run, "collect");
  // The roles were started by hand: the domain and discovery are the configuration's as given.
  write_run_file(run, config,
                 RunRecord{"collect", o.run_id, o.episodes, "",
                           RunDds{config.dds.domain, config.dds.discovery, o.dds_profile}});
  Collector collector(config, run, CollectorOptions{"swarm", o.episodes, true, -1, o.run_id});
  InterruptFlag interrupt;
  DdsOptions dds = launcher_dds_options(config, o.run_id, o.dds_profile, o.discovery_timeout_s);
  dds.watchdog = [&]() -> std::optional<std::string> {
    if (interrupt.requested()) return "interrupted by " + signal_name(interrupt.signal_number());
    return std::nullopt;
  };
  TransportStats stats;  // its foreign samples go into the summary
  try {
    run_role_over_dds(collector, dds, &stats);
  } catch (const std::exception& e) {
    collector.add_foreign(stats);
    const std::string error = std::string("collect stopped: ") + e.what();
    collector.write_summary(true, error);
    if (interrupt.requested()) {
      state.interrupt(error);
    } else {
      state.fail(error);
    }
    throw;
  }
  collector.add_foreign(stats);
  collector.write_summary();
  state.complete();
}

void add_collect(CLI::App& app, Commands& commands) {
  struct Args {
    ConfigArgs config;
    CollectOptions collect;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "collect", "join a run started by hand as its collector and write the run directory");
  add_config_options(*cmd, a->config, "the run's configuration",
                     "override a config key, KEY=VALUE");
  cmd->get_option("--config")->required();
  cmd->add_option("--run-id", a->collect.run_id, "the run's id")->required();
  cmd->add_option("--episodes", a->collect.episodes, "episodes of the run")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", a->collect.out_dir, "run directory to write")->required();
  cmd->add_option("--dds-profile", a->collect.dds_profile, "Fast DDS XML profiles file");
  add_discovery_timeout_option(*cmd, a->collect.discovery_timeout_s);
  commands.add(cmd, [a] {
    run_collect(read_config(a->config), a->collect);
    std::cout << "run directory: " << a->collect.out_dir << "\n";
    return 0;
  });
}

}  // namespace skyweave
