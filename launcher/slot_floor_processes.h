// `bench slot-floor --processes`: the floor of common/transport/dds/slot_floor.h with each
// participant in a process of its own, as in a swarm: this program started N + 2 times as
// `bench slot-floor --flow F --role ROLE --share FILE`, each running run_slot_floor_role and
// writing its share as JSON, the shares combined here.
#pragma once

#include <string>

#include "common/io/config.h"
#include "common/transport/dds/slot_floor.h"

namespace skyweave {

// `program`: the skyweave executable to start (the bench passes its own); `training`: each
// participant runs the training flow of `config` (launcher/training_floor.h), else the scripted
// one. Throws std::invalid_argument for uavs < 1 or slots < 1, std::runtime_error naming the
// participant that failed and the last line it logged.
SlotFloorResult measure_slot_floor_processes(const Config& config, int uavs, int slots,
                                             const std::string& program, bool training = false);

// The role process's side: its share as one JSON object, and back (std::runtime_error naming
// `source` when the text is not a share).
std::string share_to_json(const SlotFloorShare& share);
SlotFloorShare share_from_json(const std::string& text, const std::string& source);

}  // namespace skyweave
