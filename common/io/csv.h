// The rows of episodes.csv and slots.csv (SPEC section 7). Numbers are printed with fixed,
// locale-free formats so that equal runs give byte-identical files.
#pragma once

#include <string>

#include "common/formation/status.h"
#include "common/model/episode_stats.h"
#include "common/model/world_state.h"

namespace skyweave {

std::string episodes_csv_header(int uav_count);
void append_episode_row(const EpisodeStats& e, std::string& out);

std::string slots_csv_header();
// One row per UAV for the slot just stepped (w.slot - 1). `action_src[i]` is actor|bo|script.
void append_slot_rows(int episode, const WorldState& w, const FormationScores& scores,
                      const std::vector<const char*>& action_src, std::string& out);

}  // namespace skyweave
