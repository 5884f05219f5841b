// The metrics topic's rows and the files' rows: the env turns its state into msg::SlotRow and
// msg::EpisodeRow; the collector turns them back into SlotRecord and EpisodeStats for the CSVs.
#pragma once

#include "common/formation/status.h"
#include "common/io/csv.h"
#include "common/model/episode_stats.h"
#include "common/model/world_state.h"
#include "common/transport/message.h"

namespace skyweave {

const char* action_source_name(msg::ActionSource s);

// UAV `uav` (1..N) after the slot just stepped.
msg::SlotRow slot_row(const WorldState& w, int uav, const FormationScores& scores,
                      msg::ActionSource source);
SlotRecord slot_record(const msg::SlotRow& row);

msg::EpisodeRow episode_row(const EpisodeStats& e);
EpisodeStats episode_stats(int episode, const msg::EpisodeRow& row);

}  // namespace skyweave
