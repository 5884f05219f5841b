// What the figures read from one run directory (docs/outputs.md): reward series, the per-UAV slot
// rows of the run's last evaluation episode, and the per-slot totals derived from them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/io/config.h"

namespace skyweave {

struct Point {
  double x = 0, y = 0;
};

// eval.csv: (training episodes done, reward_total) per evaluation; empty without evaluations.
std::vector<Point> evaluation_rewards(const std::filesystem::path& run);
// episodes.csv: (episode, reward_total) per training episode.
std::vector<Point> training_rewards(const std::filesystem::path& run);

struct UavSlot {
  int slot = 0, uav = 0;
  double x = 0, y = 0;
  double buffer_bits = 0, sensed_bits = 0, sent_bits = 0;
  int next_hop = 0;  // 0 = the BS
  double cost_c = 0, balance_b = 0;
};

// One episode of a run, UAV by UAV per slot (slots.csv's order).
struct EpisodeTrace {
  std::string source;  // "evaluation after episode E" or "training episode E"
  int uavs = 0;
  int slots = 0;  // slots stepped (fewer than T when the episode completed)
  std::vector<UavSlot> rows;

  // Per slot, summed over the UAVs: the bits sensed, and the bits that reached the BS (what the
  // UAVs whose next hop is the BS sent; a relay's link carries its own and the relayed data).
  std::vector<double> sensed_per_slot() const;
  std::vector<double> delivered_per_slot() const;
  // Per slot, the largest buffer of any UAV.
  std::vector<double> max_buffer_per_slot() const;
};

// The run's last evaluation episode (its first trial) from eval_slots.csv; a run without
// evaluations: its last training episode from slots.csv. Throws std::runtime_error naming the
// file when neither has a row.
EpisodeTrace final_episode(const std::filesystem::path& run);

// The run's own config.yaml (GU layout, workload, T, strategy).
Config run_config(const std::filesystem::path& run);

// workload - cumulative delivered, after each slot, padded with the last value up to `slots`
// (an episode that completed early stays at 0).
std::vector<double> remaining_per_slot(const EpisodeTrace& trace, double workload_bits, int slots);

// The first slot after which nothing remains (remaining_per_slot's series), or none.
std::optional<int> completion_slot(const std::vector<double>& remaining);

}  // namespace skyweave
