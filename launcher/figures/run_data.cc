#include "launcher/figures/run_data.h"

#include <algorithm>
#include <stdexcept>

#include "launcher/figures/run_table.h"

namespace skyweave {
namespace {

std::vector<Point> column_pair(const std::filesystem::path& file, const char* x, const char* y) {
  std::vector<Point> out;
  if (!std::filesystem::exists(file)) return out;
  const RunTable t = RunTable::read(file);
  for (std::size_t r = 0; r < t.rows(); ++r) out.push_back({t.number(r, x), t.number(r, y)});
  return out;
}

UavSlot uav_slot(const RunTable& t, std::size_t r) {
  UavSlot s;
  s.slot = static_cast<int>(t.number(r, "slot"));
  s.uav = static_cast<int>(t.number(r, "uav"));
  s.x = t.number(r, "x");
  s.y = t.number(r, "y");
  s.buffer_bits = t.number(r, "buffer_bits");
  s.sensed_bits = t.number(r, "sensed_bits");
  s.sent_bits = t.number(r, "sent_bits");
  s.next_hop = static_cast<int>(t.number(r, "next_hop"));
  s.cost_c = t.number(r, "cost_c");
  s.balance_b = t.number(r, "balance_b");
  return s;
}

// The rows of `t` whose `episode` (and `trial`, when the table has one) are those of its last
// row's episode and trial 0.
EpisodeTrace last_episode(const RunTable& t, const std::string& what) {
  EpisodeTrace trace;
  if (t.rows() == 0) return trace;
  const double episode = t.number(t.rows() - 1, "episode");
  const bool trials = t.has("trial");
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.number(r, "episode") != episode) continue;
    if (trials && t.number(r, "trial") != 0) continue;
    trace.rows.push_back(uav_slot(t, r));
  }
  for (const UavSlot& s : trace.rows) {
    trace.uavs = std::max(trace.uavs, s.uav);
    trace.slots = std::max(trace.slots, s.slot + 1);
  }
  trace.source = what + " " + std::to_string(static_cast<long long>(episode));
  return trace;
}

template <typename F>
std::vector<double> per_slot(const EpisodeTrace& trace, F value) {
  std::vector<double> out(trace.slots, 0.0);
  for (const UavSlot& s : trace.rows) out[s.slot] += value(s);
  return out;
}

}  // namespace

std::vector<Point> evaluation_rewards(const std::filesystem::path& run) {
  return column_pair(run / "eval.csv", "episode", "reward_total");
}

std::vector<Point> training_rewards(const std::filesystem::path& run) {
  return column_pair(run / "episodes.csv", "episode", "reward_total");
}

std::vector<double> EpisodeTrace::sensed_per_slot() const {
  return per_slot(*this, [](const UavSlot& s) { return s.sensed_bits; });
}

std::vector<double> EpisodeTrace::delivered_per_slot() const {
  return per_slot(*this, [](const UavSlot& s) { return s.next_hop == 0 ? s.sent_bits : 0.0; });
}

std::vector<double> EpisodeTrace::max_buffer_per_slot() const {
  std::vector<double> out(slots, 0.0);
  for (const UavSlot& s : rows) out[s.slot] = std::max(out[s.slot], s.buffer_bits);
  return out;
}

EpisodeTrace final_episode(const std::filesystem::path& run) {
  const std::filesystem::path eval = run / "eval_slots.csv";
  EpisodeTrace trace;
  if (std::filesystem::exists(eval)) {
    trace = last_episode(RunTable::read(eval), "evaluation after episode");
  }
  if (trace.rows.empty()) {
    trace = last_episode(RunTable::read(run / "slots.csv"), "training episode");
  }
  if (trace.rows.empty()) throw std::runtime_error(run.string() + ": no slot rows");
  return trace;
}

Config run_config(const std::filesystem::path& run) {
  return load_config((run / "config.yaml").string());
}

std::vector<double> remaining_per_slot(const EpisodeTrace& trace, double workload_bits, int slots) {
  std::vector<double> out;
  double remaining = workload_bits;
  for (double d : trace.delivered_per_slot()) out.push_back(remaining -= d);
  while (static_cast<int>(out.size()) < slots) out.push_back(remaining);
  return out;
}

std::optional<int> completion_slot(const std::vector<double>& remaining) {
  for (std::size_t t = 0; t < remaining.size(); ++t) {
    if (remaining[t] <= 0.5) return static_cast<int>(t);  // bits are whole: what is left is 0
  }
  return std::nullopt;
}

}  // namespace skyweave
