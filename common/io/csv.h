// The rows of episodes.csv, slots.csv, eval.csv, eval_slots.csv and decisions.csv
// (docs/outputs.md). Numbers are printed with fixed, locale-free formats so that equal runs give
// byte-identical files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/model/episode_stats.h"
#include "common/model/formation.h"

namespace skyweave {

// One row of slots.csv: UAV `uav` at the end of slot `slot`.
struct SlotRecord {
  int uav = 0;
  double x = 0.0, y = 0.0;
  std::int64_t buffer_bits = 0;
  double energy_j = 0.0, battery_j = 0.0;
  std::int64_t sensed_bits = 0, sent_bits = 0;
  int next_hop = 0;
  ChannelMask channels = 0;
  double reward = 0.0, cost_c = 0.0, balance_b = 0.0;
  std::string action_src;  // actor | bo | script
};

std::string episodes_csv_header(int uav_count);
void append_episode_row(const EpisodeStats& e, std::string& out);
// The rows of an episodes.csv (a resumed run's summary covers the episodes before it too); the
// rewards come back at the CSV's 6 decimals, `slots` is not in the file (0). Throws
// std::runtime_error naming FILE:LINE for a row that does not parse.
std::vector<EpisodeStats> read_episode_rows(const std::string& path, int uav_count);

// eval.csv: one row per evaluation, the means over its `learn.eval_episodes` noise-free
// episodes; `episode` = training episodes done before it; completion_slot empty unless every one
// of them completed.
std::string eval_csv_header();
void append_eval_row(int train_episodes_done, const std::vector<EpisodeStats>& episodes,
                     std::string& out);

// decisions.csv (BO-MADDPG runs): per (episode, slot, uav) both candidates, the critic copy's
// scores and the choice (docs/learning.md: "both candidates and the choice are logged").
struct DecisionRecord {
  float actor_ax = 0, actor_ay = 0, bo_ax = 0, bo_ay = 0, q_actor = 0, q_bo = 0;
};
std::string decisions_csv_header();
void append_decision_row(int episode, int slot, const SlotRecord& r, const DecisionRecord& d,
                         std::string& out);

std::string slots_csv_header();
void append_slot_row(int episode, int slot, const SlotRecord& r, std::string& out);

// eval_slots.csv: slots.csv's rows for the evaluation episodes, `episode` as in eval.csv and
// `trial` = 0..learn.eval_episodes-1 within that evaluation; the other columns are slots.csv's,
// formatted by the same code so the two files read alike.
std::string eval_slots_csv_header();
void append_eval_slot_row(int episode, int trial, int slot, const SlotRecord& r, std::string& out);

}  // namespace skyweave
