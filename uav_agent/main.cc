// skyweave-uav: one UAV's role as a process of a swarm (docs/protocol.md).
#include <spdlog/spdlog.h>

#include "common/app/replica_id.h"
#include "common/app/role_process.h"
#include "uav_agent/uav_role.h"

int main(int argc, char** argv) {
  using namespace skyweave;
  CLI::App app{"skyweave UAV: plans one UAV's trajectory and reports its status", "skyweave-uav"};
  RoleProcessArgs args;
  add_role_process_options(app, args);
  int episodes = 1;
  std::string id;
  std::string policy = "hover";
  StartPoint start;
  // Required: the variable's initial value is no default to show.
  app.add_option("--id", id,
                 "UAV id, 1..N, or auto: K of this container's docker-compose name "
                 "PROJECT_uav_K, found by reverse DNS")
      ->required()
      ->default_str("");
  app.add_option("--policy", policy, "scripted trajectory policy (learn.algo none)")
      ->check(CLI::IsMember(scripted_policy_names()));
  app.add_option("--episodes", episodes, "training episodes of the run")
      ->check(CLI::PositiveNumber);
  app.add_option("--start-episode", start.episode, "wire episode to start at (a resumed run)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--train-slot", start.train_slot, "training slot g at the start (a resumed run)");
  return run_role_process(argc, argv, app, args, [&](const Config& c) {
    const int uav = parse_uav_id_option(id, c.scenario.uavs.count, own_address_names);
    if (id == "auto")
      spdlog::info("uav {}: id from the container's docker-compose name (--id auto)", uav);
    return std::make_unique<UavRole>(c, args.run_id, uav, policy, episodes, start);
  });
}
