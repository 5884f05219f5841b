#include "launcher/sim_run.h"

#include <chrono>
#include <memory>
#include <vector>

#include "bs_agent/bs_role.h"
#include "common/io/run_directory.h"
#include "common/transport/inprocess/bus.h"
#include "common/transport/topology.h"
#include "environment/env_role.h"
#include "launcher/collector.h"
#include "uav_agent/uav_role.h"

namespace skyweave {

void run_sim(const Config& config, const SimOptions& options) {
  const int n = config.scenario.uavs.count;
  const std::string run_id = "sim";
  // Roles first: a bad option fails before the run directory exists.
  EnvRole env(config, run_id, options.episodes);
  BsRole bs(config, run_id);
  std::vector<std::unique_ptr<UavRole>> uavs;
  std::vector<std::string> sources{"env", "bs"};
  for (int id = 1; id <= n; ++id) {
    uavs.push_back(std::make_unique<UavRole>(config, run_id, id, options.policy));
    sources.push_back(uav_name(id));
  }

  RunDirectory run(options.out_dir);
  Collector collector(config, run, CollectorOptions{"sim", options.episodes, sources, true});
  // The collector first (it writes the headers), the env last (its start publishes slot 0).
  InProcessBus bus;
  bus.add(collector);
  for (auto& u : uavs) bus.add(*u);
  bus.add(bs);
  bus.add(env);

  const auto start = std::chrono::steady_clock::now();
  auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  try {
    bus.run();
  } catch (const std::exception& e) {
    collector.set_wall_s(wall_s());
    collector.write_summary(false, std::string("sim stopped: ") + e.what());
    throw;
  }
  collector.set_wall_s(wall_s());
  // In lockstep the virtual clock never moves, so a slot "latency" would read 0: leave it null,
  // as in SPEC section 7 for figures only a distributed run can measure.
  collector.write_summary(config.clock.mode == ClockMode::kRealtime);
}

}  // namespace skyweave
