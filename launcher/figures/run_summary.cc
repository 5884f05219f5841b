#include "launcher/figures/run_summary.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "launcher/figures/run_table.h"

namespace skyweave {
namespace {

// {p50, p99} of `key`, or none when the summary has null there.
std::optional<double> quantile(const nlohmann::json& j, const char* key, const char* q) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_object() || !it->contains(q) || !(*it)[q].is_number()) {
    return std::nullopt;
  }
  return (*it)[q].get<double>();
}

std::optional<double> number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

}  // namespace

RunMeasures run_measures(const std::filesystem::path& run) {
  const std::filesystem::path file = run / "summary.json";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(file.string() + ": not a JSON object");
  RunMeasures m;
  if (j.contains("mode") && j["mode"].is_string()) m.mode = j["mode"].get<std::string>();
  if (j.contains("topics") && j["topics"].is_object()) {
    for (const auto& [name, t] : j["topics"].items()) {
      m.topics[name] = {number(t, "messages").value_or(0), number(t, "bytes").value_or(0)};
    }
  }
  m.planner_us_p50 = quantile(j, "planner_us", "p50");
  m.planner_us_p99 = quantile(j, "planner_us", "p99");
  m.policy_lag_slots_p50 = quantile(j, "policy_lag_slots", "p50");
  m.report_age_slots_p50 = quantile(j, "report_age_slots", "p50");
  m.slot_latency_us_p50 = quantile(j, "slot_latency_us", "p50");
  m.cpu_us_per_slot = number(j, "cpu_us_per_slot");
  m.formations_on_stale_reports = number(j, "formations_on_stale_reports").value_or(0);
  m.wall_s = number(j, "wall_s").value_or(0);
  return m;
}

double stepped_slots(const std::filesystem::path& run, int uavs) {
  double rows = 0;
  for (const char* name : {"slots.csv", "eval_slots.csv"}) {
    if (std::filesystem::exists(run / name)) rows += RunTable::read(run / name).rows();
  }
  return uavs > 0 ? rows / uavs : 0.0;
}

}  // namespace skyweave
