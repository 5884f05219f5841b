// `--resume DIR`: continue a training run from its last checkpoint. The run directory
// holds all it needs: config.yaml (the resolved configuration), run.json (the training episodes
// the run was started for) and checkpoints/checkpoint.bin (the BS's training state). Every role
// restarts at the episode after the checkpoint's last training episode (common/protocol/learning.h
// StartPoint); what the killed run wrote after that point is cut from the CSVs and redone, so the
// run ends identical to an uninterrupted one (lockstep). A run that state.json (run_state.h) says
// was interrupted or failed before its first checkpoint starts over from episode 0 in DIR. A
// running run (another process holds its lock) is refused, and so is a complete one unless
// --episodes makes it longer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/protocol/episode_schedule.h"

namespace skyweave {

struct ResumePlan {
  Config config;
  int episodes = 1;                   // training episodes of the whole run
  std::filesystem::path checkpoint;   // empty: the run starts over
  std::vector<std::uint8_t> payload;  // the checkpoint's; empty when starting over
  StartPoint start;
};

// Reads DIR's files; `episodes` (from --episodes) overrides run.json's. Throws
// std::invalid_argument naming the missing or bad file or the run's state (the launcher exits 2),
// ConfigError for a bad config.yaml.
ResumePlan plan_resume(const std::filesystem::path& dir, std::optional<int> episodes);

}  // namespace skyweave
