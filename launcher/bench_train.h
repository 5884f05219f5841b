// `skyweave bench train`: the same training run as `skyweave sim` and as `skyweave swarm`, one
// after the other, printed as one JSON line with both runs' slots per second, their ratio and
// whether their results were identical (episodes.csv, slots.csv, eval.csv, decisions.csv and the
// final checkpoint, byte for byte); for BO-MADDPG also the floor of its message flow (bench
// slot-floor --flow training --processes) and the ratio to sim that floor leaves room for.
#pragma once

#include <string>

#include "common/io/config.h"
#include "launcher/command.h"

namespace skyweave {

struct TrainBench {
  int uavs = 3;
  int episodes = 10;
  std::string out_dir;             // empty: a temporary directory, removed afterwards
  bool restart_on_failure = true;  // the swarm's --restart
};

// Throws std::invalid_argument when the configuration trains nothing (learn.algo: none).
void bench_train(const Config& config, const TrainBench& options);

// `skyweave bench train` on `bench`.
void add_bench_train(CLI::App& bench, Commands& commands);

}  // namespace skyweave
