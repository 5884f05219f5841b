#include "common/io/summary.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace skyweave {

std::optional<Percentiles> percentiles(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::clamp<std::size_t>(k, 1, values.size()) - 1];
  };
  return Percentiles{rank(0.50), rank(0.99)};
}

namespace {
nlohmann::json to_json(const std::optional<Percentiles>& p) {
  if (!p) return nullptr;
  return {{"p50", p->p50}, {"p99", p->p99}};
}
}  // namespace

std::string summary_json(const RunSummary& run, const std::vector<EpisodeStats>& episodes) {
  nlohmann::ordered_json j;
  j["mode"] = run.mode;
  j["clock"] = run.clock;
  j["uavs"] = run.uavs;
  j["episodes"] = run.episodes;
  j["seed"] = run.seed;
  j["wall_s"] = run.wall_s;
  j["slots_per_s"] = run.wall_s > 0 ? static_cast<double>(run.slots) / run.wall_s : 0.0;
  j["stepping_s"] = run.stepping_s > 0 ? nlohmann::json(run.stepping_s) : nlohmann::json(nullptr);

  const std::size_t tail = std::max<std::size_t>(1, episodes.size() / 10);
  double reward_sum = 0.0, completion_sum = 0.0, delivered = 0.0, workload = 0.0;
  int completed = 0;
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    if (e + tail >= episodes.size()) reward_sum += episodes[e].reward_total();
    if (episodes[e].completion_slot >= 0)
      completion_sum += episodes[e].completion_slot, ++completed;
    delivered += static_cast<double>(episodes[e].delivered_bits);
    workload += static_cast<double>(episodes[e].delivered_bits + episodes[e].remaining_bits);
  }
  j["final_reward_mean"] = episodes.empty()
                               ? nlohmann::json(nullptr)
                               : nlohmann::json(reward_sum / static_cast<double>(tail));
  j["completion_slot_mean"] =
      completed ? nlohmann::json(completion_sum / completed) : nlohmann::json(nullptr);
  j["delivered_fraction"] =
      workload > 0 ? nlohmann::json(delivered / workload) : nlohmann::json(nullptr);
  if (run.topics.empty()) {
    j["topics"] = nullptr;
  } else {
    for (const auto& [name, mb] : run.topics) {
      j["topics"][name] = {{"messages", mb.first}, {"bytes", mb.second}};
    }
  }
  if (run.received.empty()) {
    j["received"] = nullptr;
  } else {
    for (const auto& [process, topics] : run.received) {
      for (const auto& [name, mb] : topics) {
        j["received"][process][name] = {{"messages", mb.first}, {"bytes", mb.second}};
      }
    }
  }
  j["slot_latency_us"] = to_json(run.slot_latency_us);
  j["report_age_ms"] = to_json(run.report_age_ms);
  j["report_age_slots"] = to_json(run.report_age_slots);
  if (run.hop_latency_us.empty()) {
    j["hop_latency_us"] = nullptr;
  } else {
    for (const auto& [name, p] : run.hop_latency_us) j["hop_latency_us"][name] = to_json(p);
  }
  j["rss_mb_max"] = run.rss_mb_max;
  j["rss_mb_by_role"] = nlohmann::json::object();
  for (const auto& [role, mb] : run.rss_mb_by_role) j["rss_mb_by_role"][role] = mb;
  j["udp_receive_buffer_errors"] = run.udp_receive_buffer_errors
                                       ? nlohmann::json(*run.udp_receive_buffer_errors)
                                       : nlohmann::json(nullptr);
  j["rejected"] = nlohmann::json::object();
  for (const auto& [reason, n] : run.rejected) j["rejected"][reason] = n;
  j["foreign_samples"] = nlohmann::json::object();
  for (const auto& [topic, n] : run.foreign_samples) j["foreign_samples"][topic] = n;
  j["formations_on_stale_reports"] = run.formations_on_stale_reports;
  j["maddpg_updates"] = run.maddpg_updates;
  j["transitions_skipped"] = run.transitions_skipped;
  j["training_thread"] =
      run.training_thread ? nlohmann::json(*run.training_thread) : nlohmann::json(nullptr);
  j["lost_uav_slots"] = run.lost_uav_slots;
  j["stranded_bits_max"] = run.stranded_bits_max;
  j["policy_lag_slots"] = to_json(run.policy_lag_slots);
  j["planner_us"] = to_json(run.planner_us);
  j["cpu_us_per_slot"] =
      run.cpu_us_per_slot ? nlohmann::json(*run.cpu_us_per_slot) : nlohmann::json(nullptr);
  j["restarts"] = nlohmann::json::array();
  for (const Restart& r : run.restarts) {
    j["restarts"].push_back(
        {{"role", r.role}, {"episode", r.episode}, {"slot", r.slot}, {"cause", r.cause}});
  }
  if (run.error) j["error"] = *run.error;
  return j.dump(2) + "\n";
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

std::uint64_t process_cpu_us() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto us = [](const timeval& t) {
    return static_cast<std::uint64_t>(t.tv_sec) * 1'000'000 + static_cast<std::uint64_t>(t.tv_usec);
  };
  return us(usage.ru_utime) + us(usage.ru_stime);
}

}  // namespace skyweave
