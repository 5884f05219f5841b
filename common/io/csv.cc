#include "common/io/csv.h"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace skyweave {

std::string episodes_csv_header(int uav_count) {
  std::string h = "episode,reward_total";
  for (int i = 1; i <= uav_count; ++i) h += fmt::format(",reward_uav{}", i);
  h += ",sensed_bits,delivered_bits,remaining_bits,energy_j,completion_slot,max_buffer_bits,"
       "formation_changes,outage_slots\n";
  return h;
}

void append_episode_row(const EpisodeStats& e, std::string& out) {
  auto it = std::back_inserter(out);
  fmt::format_to(it, "{},{:.6f}", e.episode, e.reward_total());
  for (double r : e.reward_uav) fmt::format_to(it, ",{:.6f}", r);
  fmt::format_to(it, ",{},{},{},{:.3f},", e.sensed_bits, e.delivered_bits, e.remaining_bits,
                 e.energy_j);
  if (e.completion_slot >= 0) fmt::format_to(it, "{}", e.completion_slot);
  fmt::format_to(it, ",{},{},{}\n", e.max_buffer_bits, e.formation_changes, e.outage_slots);
}

std::vector<EpisodeStats> read_episode_rows(const std::string& path, int uav_count) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<EpisodeStats> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 1 || line.empty()) continue;  // the header
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    if (line.back() == ',') f.emplace_back();  // an empty last field
    const std::size_t n = static_cast<std::size_t>(uav_count);
    if (f.size() != 2 + n + 8) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " +
                               std::to_string(f.size()) + " fields, expected " +
                               std::to_string(2 + n + 8));
    }
    try {
      EpisodeStats e;
      e.episode = std::stoi(f[0]);
      for (std::size_t i = 0; i < n; ++i) e.reward_uav.push_back(std::stod(f[2 + i]));
      e.sensed_bits = std::stoll(f[2 + n]);
      e.delivered_bits = std::stoll(f[3 + n]);
      e.remaining_bits = std::stoll(f[4 + n]);
      e.energy_j = std::stod(f[5 + n]);
      e.completion_slot = f[6 + n].empty() ? -1 : std::stoi(f[6 + n]);
      e.max_buffer_bits = std::stoll(f[7 + n]);
      e.formation_changes = std::stoi(f[8 + n]);
      e.outage_slots = std::stoi(f[9 + n]);
      rows.push_back(std::move(e));
    } catch (const std::logic_error&) {  // std::stoi & co.: invalid_argument, out_of_range
      throw std::runtime_error(path + ":" + std::to_string(number) + ": not a number in '" + line +
                               "'");
    }
  }
  return rows;
}

std::string eval_csv_header() {
  return "episode,reward_total,completion_slot,delivered_bits,energy_j\n";
}

void append_eval_row(int train_episodes_done, const std::vector<EpisodeStats>& episodes,
                     std::string& out) {
  double reward = 0, completion = 0, delivered = 0, energy = 0;
  bool all_completed = !episodes.empty();
  for (const EpisodeStats& e : episodes) {
    reward += e.reward_total();
    delivered += static_cast<double>(e.delivered_bits);
    energy += e.energy_j;
    completion += e.completion_slot;
    all_completed = all_completed && e.completion_slot >= 0;
  }
  const double n = static_cast<double>(episodes.size());
  auto it = std::back_inserter(out);
  fmt::format_to(it, "{},{:.6f},", train_episodes_done, reward / n);
  if (all_completed) fmt::format_to(it, "{}", completion / n);
  fmt::format_to(it, ",{},{:.3f}\n", delivered / n, energy / n);
}

std::string decisions_csv_header() {
  return "episode,slot,uav,actor_ax,actor_ay,bo_ax,bo_ay,q_actor,q_bo,action_src\n";
}

void append_decision_row(int episode, int slot, const SlotRecord& r, const DecisionRecord& d,
                         std::string& out) {
  fmt::format_to(std::back_inserter(out), "{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}\n",
                 episode, slot, r.uav, d.actor_ax, d.actor_ay, d.bo_ax, d.bo_ay, d.q_actor, d.q_bo,
                 r.action_src);
}

namespace {

// slots.csv's first column, which eval_slots.csv follows with the trial.
constexpr std::string_view kEpisodeColumn = "episode,";

// A slots.csv row from `slot` on: the columns slots.csv and eval_slots.csv share.
void append_slot_columns(int slot, const SlotRecord& r, std::string& out) {
  fmt::format_to(std::back_inserter(out),
                 "{},{},{:.3f},{:.3f},{},{:.3f},{:.3f},{},{},{},{},{:.6f},{:.6g},{:.6g},{}\n", slot,
                 r.uav, r.x, r.y, r.buffer_bits, r.energy_j, r.battery_j, r.sensed_bits,
                 r.sent_bits, r.next_hop, format_channels(r.channels), r.reward, r.cost_c,
                 r.balance_b, r.action_src);
}

}  // namespace

std::string slots_csv_header() {
  return "episode,slot,uav,x,y,buffer_bits,energy_j,battery_j,sensed_bits,sent_bits,next_hop,"
         "channels,reward,cost_c,balance_b,action_src\n";
}

void append_slot_row(int episode, int slot, const SlotRecord& r, std::string& out) {
  fmt::format_to(std::back_inserter(out), "{},", episode);
  append_slot_columns(slot, r, out);
}

std::string eval_slots_csv_header() {
  return std::string(kEpisodeColumn) + "trial," + slots_csv_header().substr(kEpisodeColumn.size());
}

void append_eval_slot_row(int episode, int trial, int slot, const SlotRecord& r, std::string& out) {
  fmt::format_to(std::back_inserter(out), "{},{},", episode, trial);
  append_slot_columns(slot, r, out);
}

}  // namespace skyweave
