#include "launcher/sim_run.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "bs_agent/bs_role.h"
#include "bs_agent/checkpoint_files.h"
#include "common/io/run_directory.h"
#include "common/io/run_state.h"
#include "common/transport/inprocess/bus.h"
#include "common/transport/topology.h"
#include "environment/env_role.h"
#include "launcher/collector.h"
#include "launcher/common_options.h"
#include "launcher/resume.h"
#include "launcher/run_record.h"
#include "uav_agent/uav_role.h"

namespace skyweave {

void run_sim(const Config& config, const SimOptions& options) {
  const int n = config.scenario.uavs.count;
  const std::string run_id = "sim";
  // Roles first: a bad option fails before the run directory exists.
  EnvRole env(config, run_id, options.episodes, options.start.episode);
  std::vector<std::unique_ptr<UavRole>> uavs;
  for (int id = 1; id <= n; ++id) {
    uavs.push_back(std::make_unique<UavRole>(config, run_id, id, options.policy, options.episodes,
                                             options.start));
  }
  RunDirectory run =
      options.resume ? RunDirectory::reopen(options.out_dir) : RunDirectory(options.out_dir);
  RunStateMarker state(run, "sim");
  BsRole bs(config, run_id, options.episodes, checkpoint_sink(run.path() / "checkpoints"),
            options.payload);
  const RunRecord record{"sim", run_id, options.episodes, options.policy, std::nullopt};
  record_run(run, config, record,
             options.resume ? std::optional(options.start.train_episodes) : std::nullopt);

  Collector collector(config, run,
                      CollectorOptions{"sim", options.episodes, true,
                                       options.resume ? options.start.train_episodes : -1});
  // The collector first (it writes the headers), the env last (its start publishes slot 0).
  InProcessBus bus;
  bus.add(collector);
  for (auto& u : uavs) bus.add(*u);
  bus.add(bs);
  bus.add(env);

  try {
    bus.run();
  } catch (const std::exception& e) {
    const std::string error = std::string("sim stopped: ") + e.what();
    collector.write_summary(false, error);
    state.fail(error);
    throw;
  }
  // In lockstep the virtual clock never moves, so a slot "latency" would read 0: leave it null,
  // as in docs/outputs.md for figures only a distributed run can measure.
  collector.write_summary(config.clock.mode == ClockMode::kRealtime);
  state.complete();
}

void add_sim(CLI::App& app, Commands& commands) {
  struct Args {
    RunArgs run;
    SimOptions sim;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("sim", "run the env, UAV and BS roles in one process (no DDS)");
  add_run_options(*cmd, a->run);
  add_policy_option(*cmd, a->sim.policy);
  commands.add(cmd, [cmd, a] {
    SimOptions& sim = a->sim;
    std::optional<ResumePlan> plan;
    const Config config = read_run_config(*cmd, a->run, plan);
    sim.episodes = plan ? plan->episodes : a->run.episodes;
    sim.out_dir = plan ? a->run.resume : a->run.out.empty() ? default_out("sim") : a->run.out;
    if (plan) {
      sim.resume = true;
      sim.payload = std::move(plan->payload);
      sim.start = plan->start;
    }
    run_sim(config, sim);
    std::cout << "run directory: " << sim.out_dir << "\n";
    return 0;
  });
}

}  // namespace skyweave
