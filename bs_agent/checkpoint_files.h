// Where a training run keeps its checkpoints: DIR/checkpoints/checkpoint.bin, the BS's whole
// training state (bs_agent/trainer.h) framed and written atomically (common/learn/checkpoint.h).
// One file, replaced at every checkpoint: a crash leaves the previous one or the new one.
#pragma once

#include <filesystem>

#include "bs_agent/bs_role.h"

namespace skyweave {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";

// A sink for BsRole that writes into `dir` (created on first use).
BsRole::CheckpointSink checkpoint_sink(const std::filesystem::path& dir);

}  // namespace skyweave
