#include "launcher/bench_train.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "launcher/common_options.h"
#include "launcher/sim_run.h"
#include "launcher/slot_floor_processes.h"
#include "launcher/swarm_run.h"

namespace skyweave {

namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

// The result files both runs wrote, and whether each is byte-identical in the two.
nlohmann::ordered_json compare(const fs::path& sim, const fs::path& swarm, bool* identical) {
  nlohmann::ordered_json files = nlohmann::ordered_json::object();
  *identical = true;
  for (const char* f :
       {"episodes.csv", "slots.csv", "eval.csv", "decisions.csv", "checkpoints/checkpoint.bin"}) {
    const bool in_sim = fs::exists(sim / f), in_swarm = fs::exists(swarm / f);
    if (!in_sim && !in_swarm) continue;
    const bool same = in_sim && in_swarm && contents(sim / f) == contents(swarm / f);
    files[f] = same;
    *identical = *identical && same;
  }
  return files;
}

}  // namespace

void bench_train(const Config& base, const TrainBench& o) {
  if (base.learn.algo == Algo::kNone) {
    throw std::invalid_argument(
        "bench train: learn.algo is none, so nothing trains; set learn.algo (e.g. --set "
        "learn.algo=bo_maddpg)");
  }
  Config config = base;
  config.scenario.uavs.count = o.uavs;
  if (static_cast<int>(config.scenario.uavs.start.size()) != o.uavs) {
    config.scenario.uavs.start.assign(o.uavs, config.scenario.bs.position);
  }
  config.clock.mode = ClockMode::kLockstep;  // only lockstep runs are identical to sim

  const bool temporary = o.out_dir.empty();
  const fs::path dir =
      temporary ? fs::temp_directory_path() / ("skyweave-bench-train-" + std::to_string(::getpid()))
                : fs::path(o.out_dir);
  fs::remove_all(dir / "sim");
  fs::remove_all(dir / "swarm");
  SimOptions sim;
  sim.episodes = o.episodes;
  sim.out_dir = (dir / "sim").string();
  run_sim(config, sim);
  SwarmOptions swarm;
  swarm.episodes = o.episodes;
  swarm.out_dir = (dir / "swarm").string();
  swarm.discovery_timeout_s = 120.0;
  swarm.restart_on_failure = o.restart_on_failure;
  run_swarm(config, swarm);

  const auto s = summary_of(dir / "sim"), w = summary_of(dir / "swarm");
  const double sim_rate = s["slots_per_s"].get<double>();
  const double swarm_rate = w["slots_per_s"].get<double>();
  const double slots = std::round(sim_rate * s["wall_s"].get<double>());
  const double stepping_s = w["stepping_s"].is_number() ? w["stepping_s"].get<double>() : 0.0;
  bool identical = false;
  const auto files = compare(dir / "sim", dir / "swarm", &identical);

  // What any swarm of this run must add to sim's work: BO-MADDPG's message flow over Fast DDS
  // with a process per participant, nothing else, on the swarm's transport. With every core busy
  // all the time on sim's work and that flow's, a slot takes (sim's slot + the floor's CPU) /
  // cores: the most the swarm could be above sim on this machine.
  // Where it does not get through, the two runs' figures stand without it.
  nlohmann::json floor_cpu = nullptr, floor_rate = nullptr, bound = nullptr, floor_error = nullptr;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  if (config.learn.algo == Algo::kBoMaddpg) {
    Config flow = config;
    flow.dds.transport = swarm_transport(config.dds, o.restart_on_failure);
    try {
      const SlotFloorResult f = measure_slot_floor_processes(
          flow, o.uavs, static_cast<int>(std::clamp(slots, 1.0, 2000.0)),
          fs::canonical("/proc/self/exe").string(), true);
      floor_cpu = f.cpu_us_per_slot;
      floor_rate = f.slots_per_s;
      if (sim_rate > 0) bound = cores / (1.0 + f.cpu_us_per_slot * 1e-6 * sim_rate);
    } catch (const std::runtime_error& e) {
      floor_error = e.what();
      spdlog::warn("bench train: no floor to compare with: {}", e.what());
    }
  }
  nlohmann::ordered_json j{
      {"bench", "train"},
      {"algo", algo_name(config.learn.algo)},
      {"uavs", o.uavs},
      {"episodes", o.episodes},
      {"slots", slots},
      {"sim_slots_per_s", sim_rate},
      {"swarm_slots_per_s", swarm_rate},
      {"swarm_over_sim", sim_rate > 0 ? swarm_rate / sim_rate : 0.0},
      // Without the swarm's start-up (discovery) and end.
      {"swarm_stepping_slots_per_s", stepping_s > 0 ? slots / stepping_s : 0.0},
      {"sim_wall_s", s["wall_s"]},
      {"swarm_wall_s", w["wall_s"]},
      // The whole swarm's CPU (every process, start-up included) and sim's (one thread) a slot.
      {"swarm_cpu_us_per_slot", w["cpu_us_per_slot"]},
      {"sim_cpu_us_per_slot", sim_rate > 0 ? 1e6 / sim_rate : 0.0},
      {"floor_cpu_us_per_slot", floor_cpu},
      {"floor_slots_per_s", floor_rate},
      {"cores", cores},
      {"floor_bound_over_sim", bound},
      {"floor_error", floor_error},
      {"restart", o.restart_on_failure ? "on-failure" : "never"},
      {"identical", identical},
      {"files", files}};
  std::cout << j.dump() << std::endl;
  if (temporary) fs::remove_all(dir);
}

void add_bench_train(CLI::App& bench, Commands& commands) {
  struct Args {
    ConfigArgs config;
    TrainBench train;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = bench.add_subcommand(
      "train", "one training run as sim and as swarm: both slots/s, their ratio, same results");
  add_config_options(*cmd, a->config, "scenario YAML", "override a config key");
  cmd->add_option("--uavs", a->train.uavs, "UAVs (UAV processes of the swarm)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--episodes", a->train.episodes, "training episodes")->check(CLI::PositiveNumber);
  cmd->add_option("--out", a->train.out_dir, "keep both run directories here (sim/, swarm/)");
  add_restart_option(*cmd, a->train.restart_on_failure,
                     "the swarm's --restart (on-failure journals every role's events)");
  commands.add(cmd, [a] {
    bench_train(read_config(a->config), a->train);
    return 0;
  });
}

}  // namespace skyweave
