// What the studies of real processes read from a run directory's summary.json (docs/outputs.md):
// which command ran it, the traffic per topic and the wall-clock figures only a swarm measures.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace skyweave {

struct TopicTraffic {
  double messages = 0, bytes = 0;  // written, summed over the processes
};

struct RunMeasures {
  std::string mode;                            // "sim" | "swarm"
  std::map<std::string, TopicTraffic> topics;  // empty in sim
  // p50 and p99 of the summary's percentile figures, when the run measured them.
  std::optional<double> planner_us_p50, planner_us_p99;
  std::optional<double> policy_lag_slots_p50, report_age_slots_p50, slot_latency_us_p50;
  std::optional<double> cpu_us_per_slot;
  double formations_on_stale_reports = 0;
  double wall_s = 0;
};

// Throws std::runtime_error naming the file when summary.json is missing or not an object.
RunMeasures run_measures(const std::filesystem::path& run);

// Slots the env stepped, training and evaluation: the rows of slots.csv and eval_slots.csv over
// the UAVs (one row per UAV and slot).
double stepped_slots(const std::filesystem::path& run, int uavs);

}  // namespace skyweave
