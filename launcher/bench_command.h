// `skyweave bench`: measurements printed as JSON lines, never pass/fail.
//   dds-pingpong   raw Fast DDS round trip with this project's QoS
//   slot-floor     the DDS floor of a lockstep slot: the slot's message flow over raw Fast DDS
//   swarm          a lockstep swarm with a scripted policy: slots/s, slot latency, bytes per slot,
//                  next to the raw round trip measured in the same command
//   train          (bench_train.h) one training run as sim and as swarm, side by side
//   maddpg-update  (bench_learn.h) MADDPG updates per second
#pragma once

#include <string>

#include "common/io/config.h"
#include "launcher/command.h"

namespace skyweave {

struct PingPongBench {
  int round_trips = 2000;
};
void bench_dds_pingpong(const Config& config, const PingPongBench& options);

struct SlotFloorBench {
  int uavs = 3;
  int slots = 2000;
  bool processes = false;         // a process per participant (launcher/slot_floor_processes.h)
  std::string flow = "scripted";  // or "training": BO-MADDPG's (launcher/training_floor.h)
  std::string role;               // non-empty: be that one participant of a --processes floor
  std::string share;              // where that participant writes its share
};
void bench_slot_floor(const Config& config, const SlotFloorBench& options);

struct SwarmBench {
  int uavs = 3;
  int slots = 2000;
  std::string policy = "hover";
  std::string out_dir;             // empty: a temporary directory, removed afterwards
  bool restart_on_failure = true;  // swarm --restart: with it, every role journals its events
  std::string floor = "auto";  // bench slot-floor for the same N: auto, process, processes, none
};
void bench_swarm(const Config& config, const SwarmBench& options);

// The floor `bench swarm --floor F` compares N UAVs with: auto is process up to
// kMaxInProcessFloorUavs, none above (N + 2 participants in one process do not get through a slot
// on 2 cores at N = 256, and take minutes at 128); another F stays.
constexpr int kMaxInProcessFloorUavs = 64;
std::string bench_floor(const std::string& floor, int uavs);

// `skyweave bench` on `app` with its subcommands dds-pingpong, slot-floor, swarm, train
// (bench_train.h) and maddpg-update (bench_learn.h).
void add_bench(CLI::App& app, Commands& commands);

}  // namespace skyweave
