#include "launcher/bench_command.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/io/run_directory.h"
#include "common/transport/dds/pingpong.h"
#include "common/transport/dds/slot_floor.h"
#include "launcher/bench_learn.h"
#include "launcher/bench_train.h"
#include "launcher/common_options.h"
#include "launcher/slot_floor_processes.h"
#include "launcher/swarm_run.h"
#include "launcher/training_floor.h"

namespace skyweave {

void bench_dds_pingpong(const Config& config, const PingPongBench& o) {
  const PingPongResult r = measure_pingpong(config.dds, o.round_trips);
  nlohmann::ordered_json j{{"bench", "dds-pingpong"},
                           {"transport", config.dds.transport},
                           {"round_trips", r.samples},
                           {"rtt_us_p50", r.rtt_us_p50},
                           {"rtt_us_p99", r.rtt_us_p99}};
  std::cout << j.dump() << std::endl;
}

namespace {

SlotFloorResult floor_of(const Config& config, int uavs, int slots, bool processes,
                         bool training = false) {
  return processes ? measure_slot_floor_processes(
                         config, uavs, slots, std::filesystem::canonical("/proc/self/exe").string(),
                         training)
                   : measure_slot_floor(config.dds, uavs, slots,
                                        training ? training_flow(config, uavs) : SlotFloorFlow{});
}

}  // namespace

void bench_slot_floor(const Config& config, const SlotFloorBench& o) {
  const bool training = o.flow == "training";
  if (!o.role.empty()) {
    const SlotFloorShare share =
        run_slot_floor_role(config.dds, o.role, o.uavs, o.slots,
                            training ? training_flow(config, o.uavs) : SlotFloorFlow{});
    const std::filesystem::path file = std::filesystem::absolute(o.share);
    RunDirectory::reopen(file.parent_path())
        .write_file(file.filename().string(), share_to_json(share));
    return;
  }
  const PingPongResult rtt = measure_pingpong(config.dds, 1000);
  const SlotFloorResult f = floor_of(config, o.uavs, o.slots, o.processes, training);
  nlohmann::ordered_json j{
      {"bench", "slot-floor"},
      {"transport", config.dds.transport},
      {"flow", o.flow},
      {"processes", o.processes ? o.uavs + 2 : 1},
      {"uavs", o.uavs},
      {"slots", f.slots},
      {"slots_per_s", f.slots_per_s},
      {"slot_us", {{"p50", f.slot_us_p50}, {"p99", f.slot_us_p99}}},
      {"cpu_us_per_slot", f.cpu_us_per_slot},
      {"rtt_us_p50", rtt.rtt_us_p50},
      {"floor_over_rtt", rtt.rtt_us_p50 > 0 ? f.slot_us_p50 / rtt.rtt_us_p50 : 0.0}};
  std::cout << j.dump() << std::endl;
}

std::string bench_floor(const std::string& floor, int uavs) {
  if (floor != "auto") return floor;
  return uavs <= kMaxInProcessFloorUavs ? "process" : "none";
}

void bench_swarm(const Config& base, const SwarmBench& o) {
  namespace fs = std::filesystem;
  Config config = base;
  config.scenario.uavs.count = o.uavs;
  // The swarm, its floor and the round trip with this N's heartbeat period.
  config.dds = config.dds.of_swarm(o.uavs);
  config.scenario.uavs.start.assign(o.uavs, config.scenario.bs.position);
  config.waypoints.clear();
  config.scenario.episode_slots = o.slots;
  config.clock.mode = ClockMode::kLockstep;
  // The floor and the round trip over the transport the swarm runs on.
  config.dds.transport = swarm_transport(config.dds, o.restart_on_failure);

  const PingPongResult rtt = measure_pingpong(config.dds, 1000);
  const bool temporary = o.out_dir.empty();
  const fs::path dir =
      temporary ? fs::temp_directory_path() / ("skyweave-bench-" + std::to_string(::getpid()))
                : fs::path(o.out_dir);
  SwarmOptions swarm;
  swarm.policy = o.policy;
  swarm.episodes = 1;
  swarm.out_dir = dir.string();
  swarm.discovery_timeout_s = 120.0;
  swarm.restart_on_failure = o.restart_on_failure;
  run_swarm(config, swarm);
  double journal_bytes = 0;
  if (fs::exists(dir / "journal")) {
    for (const auto& f : fs::directory_iterator(dir / "journal")) {
      if (f.path().extension() == ".journal") journal_bytes += static_cast<double>(f.file_size());
    }
  }

  // After the swarm: its N + 2 participants in this process would count in the launcher's peak RSS.
  // At hundreds of UAVs they may not get through (a slot with no answer for 5 s); the swarm's
  // figures stand without them.
  const std::string floor_kind = bench_floor(o.floor, o.uavs);
  std::optional<SlotFloorResult> floor;
  std::string floor_error;
  try {
    if (floor_kind != "none") floor = floor_of(config, o.uavs, o.slots, floor_kind == "processes");
  } catch (const std::runtime_error& e) {
    floor_error = e.what();
    spdlog::warn("bench swarm: no floor to compare with: {}", floor_error);
  }
  const double floor_p50 = floor ? floor->slot_us_p50 : 0.0;
  const auto or_null = [&](double v) {
    return floor ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  std::ifstream in(dir / "summary.json");
  const auto s = nlohmann::json::parse(in);
  const double slots = s["episodes"].get<int>() > 0 ? o.slots : 0;
  // The run's own resolved configuration says what auto became.
  const std::string endpoints =
      load_config((dir / "config.yaml").string(), {}).dds.endpoint_discovery;
  double bytes = 0;
  for (const auto& [topic, t] : s["topics"].items()) bytes += t["bytes"].get<double>();
  const double stepping_s = s["stepping_s"].is_number() ? s["stepping_s"].get<double>() : 0.0;
  const double p50 = s["slot_latency_us"]["p50"].get<double>();
  nlohmann::ordered_json hops = nlohmann::ordered_json::object();
  if (s["hop_latency_us"].is_object()) {
    for (const auto& [topic, p] : s["hop_latency_us"].items()) hops[topic] = p["p50"];
  }
  nlohmann::ordered_json j{
      {"bench", "swarm"},
      {"uavs", o.uavs},
      {"slots", slots},
      {"slots_per_s", stepping_s > 0 ? slots / stepping_s : 0.0},
      {"slot_latency_us", {{"p50", p50}, {"p99", s["slot_latency_us"]["p99"]}}},
      {"bytes_per_slot", slots > 0 ? bytes / slots : 0.0},
      {"restart", o.restart_on_failure ? "on-failure" : "never"},
      {"endpoint_discovery", endpoints},
      {"journal_bytes_per_slot", slots > 0 ? journal_bytes / slots : 0.0},
      {"rtt_us_p50", rtt.rtt_us_p50},
      {"slot_over_rtt", rtt.rtt_us_p50 > 0 ? p50 / rtt.rtt_us_p50 : 0.0},
      {"floor", floor_kind},
      {"floor_us_p50", or_null(floor_p50)},
      {"floor_over_rtt", or_null(rtt.rtt_us_p50 > 0 ? floor_p50 / rtt.rtt_us_p50 : 0.0)},
      {"slot_over_floor", or_null(floor_p50 > 0 ? p50 / floor_p50 : 0.0)},
      {"cpu_us_per_slot", s["cpu_us_per_slot"]},
      // Cores the role processes kept busy while stepping (the machine's limit: its core count).
      {"cores_busy", s["cpu_us_per_slot"].is_number() && stepping_s > 0
                         ? s["cpu_us_per_slot"].get<double>() * slots / stepping_s / 1e6
                         : 0.0},
      {"hop_us_p50", hops},
      {"rss_mb_max", s["rss_mb_max"]},
      {"rss_mb_by_role", s["rss_mb_by_role"]},
      {"udp_receive_buffer_errors", s["udp_receive_buffer_errors"]},
      // Starting the processes and discovery (and the shutdown after the last slot).
      {"startup_s", s["wall_s"].get<double>() - stepping_s},
      {"wall_s", s["wall_s"]}};
  if (!floor_error.empty()) j["floor_error"] = floor_error;
  std::cout << j.dump() << std::endl;
  if (temporary) fs::remove_all(dir);
}

namespace {

void add_bench_dds_pingpong(CLI::App& bench, Commands& commands) {
  struct Args {
    ConfigArgs config;
    PingPongBench pingpong;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      bench.add_subcommand("dds-pingpong", "raw Fast DDS round trip with this project's QoS");
  add_config_options(*cmd, a->config, "scenario YAML (for dds.*)",
                     "override a config key, e.g. dds.transport=udp");
  cmd->add_option("--round-trips", a->pingpong.round_trips, "round trips to time")
      ->check(CLI::PositiveNumber);
  commands.add(cmd, [a] {
    bench_dds_pingpong(read_config(a->config), a->pingpong);
    return 0;
  });
}

void add_bench_slot_floor(CLI::App& bench, Commands& commands) {
  struct Args {
    ConfigArgs config;
    SlotFloorBench floor;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = bench.add_subcommand(
      "slot-floor",
      "the DDS floor of a lockstep slot: the protocol's message flow over raw Fast DDS");
  add_config_options(*cmd, a->config, "scenario YAML (for dds.*)",
                     "override a config key, e.g. dds.transport=udp");
  cmd->add_option("--uavs", a->floor.uavs, "UAV participants")->check(CLI::Range(1, 1024));
  cmd->add_option("--slots", a->floor.slots, "slots to time")->check(CLI::PositiveNumber);
  cmd->add_flag("--processes", a->floor.processes,
                "each participant in a process of its own, as in a swarm (this program started "
                "N + 2 times with --role)");
  cmd->add_option("--flow", a->floor.flow,
                  "scripted (observation, status, action, formation) or training (BO-MADDPG's: "
                  "experiences, proposals and policies too, of the configuration's sizes)")
      ->check(CLI::IsMember({"scripted", "training"}));
  auto* role = cmd->add_option("--role", a->floor.role,
                               "be one participant of a --processes floor: env, bs or uav I "
                               "(what --processes starts)");
  auto* share = cmd->add_option("--share", a->floor.share,
                                "with --role: the file its share is written to (JSON)");
  role->needs(share);
  share->needs(role);
  role->excludes("--processes");
  commands.add(cmd, [a] {
    bench_slot_floor(read_config(a->config), a->floor);
    return 0;
  });
}

void add_bench_swarm(CLI::App& bench, Commands& commands) {
  struct Args {
    ConfigArgs config;
    SwarmBench swarm;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = bench.add_subcommand(
      "swarm", "a lockstep swarm with a scripted policy: slots/s, slot latency, bytes per slot");
  add_config_options(*cmd, a->config, "scenario YAML", "override a config key");
  cmd->add_option("--uavs", a->swarm.uavs, "UAV processes")->check(CLI::Range(1, 1024));
  cmd->add_option("--slots", a->swarm.slots, "slots to step")->check(CLI::PositiveNumber);
  add_policy_option(*cmd, a->swarm.policy);
  cmd->add_option("--out", a->swarm.out_dir, "keep the run directory here");
  add_restart_option(
      *cmd, a->swarm.restart_on_failure,
      "as swarm --restart: on-failure journals every role's events (their cost is measured)");
  cmd->add_option("--floor", a->swarm.floor,
                  "the floor to compare with: process (bench slot-floor's N + 2 participants in "
                  "this process), processes (one process each, as the swarm), none (floor fields "
                  "null), auto (process up to 64 UAVs, none above)")
      ->check(CLI::IsMember({"auto", "process", "processes", "none"}));
  commands.add(cmd, [a] {
    bench_swarm(read_config(a->config), a->swarm);
    return 0;
  });
}

}  // namespace

void add_bench(CLI::App& app, Commands& commands) {
  CLI::App* bench = app.add_subcommand("bench", "measurements, printed as JSON lines");
  bench->require_subcommand(1);
  add_bench_dds_pingpong(*bench, commands);
  add_bench_slot_floor(*bench, commands);
  add_bench_swarm(*bench, commands);
  add_bench_train(*bench, commands);
  add_bench_maddpg_update(*bench, commands);
}

}  // namespace skyweave
