#include "launcher/resume.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bs_agent/checkpoint_files.h"
#include "bs_agent/trainer.h"
#include "common/io/run_state.h"
#include "common/learn/checkpoint.h"

namespace skyweave {
namespace {

// run.json's `episodes`; -1 and `problem` saying why when there is none. (An int, not an
// optional: GCC 12 at -O3 takes the optional's value for uninitialized.)
int recorded_episodes(const std::filesystem::path& dir, std::string& problem) {
  const std::filesystem::path run_file = dir / "run.json";
  std::ifstream in(run_file);
  if (!in) {
    problem = "cannot read " + run_file.string() + "; give --episodes";
    return -1;
  }
  try {
    return nlohmann::json::parse(in).at("episodes").get<int>();
  } catch (const nlohmann::json::exception& e) {
    problem = run_file.string() + ": " + e.what();
    return -1;
  }
}

RunStateRecord state_of(const std::filesystem::path& dir) {
  try {
    return read_run_state(dir);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string(e.what()) + " (cannot tell how the run ended)");
  }
}

}  // namespace

ResumePlan plan_resume(const std::filesystem::path& dir, std::optional<int> episodes) {
  // The lock decides for good when the run starts (RunStateMarker); this is for a clear message
  // before anything else is read.
  const RunStateRecord state = state_of(dir);
  if (state.status == RunStatus::kRunning) {
    throw std::invalid_argument(describe_run_state(dir, state) +
                                ": resume it once that process has ended");
  }
  ResumePlan plan;
  plan.config = load_config((dir / "config.yaml").string());
  if (!plan.config.learn.learns()) {
    throw std::invalid_argument(dir.string() + ": learn.algo " + algo_name(plan.config.learn.algo) +
                                " does not train: nothing to resume");
  }
  std::string problem;
  const int recorded = recorded_episodes(dir, problem);
  if (!episodes && recorded < 0) throw std::invalid_argument(problem);
  plan.episodes = episodes ? *episodes : recorded;
  // A complete run continues only to a greater length.
  if (state.status == RunStatus::kComplete && !(recorded > 0 && plan.episodes > recorded)) {
    throw std::invalid_argument(describe_run_state(dir, state) +
                                ": nothing to resume (--episodes N longer than the run's " +
                                (recorded > 0 ? std::to_string(recorded) : std::string("?")) +
                                " continues it)");
  }
  plan.checkpoint = dir / "checkpoints" / kCheckpointFile;
  const bool ended_early =
      state.status == RunStatus::kInterrupted || state.status == RunStatus::kFailed;
  std::error_code ec;
  if (ended_early && !std::filesystem::exists(plan.checkpoint, ec)) {
    // Stopped before its first checkpoint: the run starts over, from episode 0, in DIR.
    plan.checkpoint.clear();
    return plan;
  }
  try {
    plan.payload = learn::read_framed_file(plan.checkpoint);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string(e.what()) + " (nothing to resume from)");
  }
  plan.start = Trainer::start_of(plan.payload, EpisodeSchedule(plan.episodes, plan.config.learn),
                                 plan.checkpoint.string());
  if (plan.start.train_episodes > plan.episodes) {
    throw std::invalid_argument(
        plan.checkpoint.string() + ": holds " + std::to_string(plan.start.train_episodes) +
        " training episodes, more than the run's " + std::to_string(plan.episodes));
  }
  return plan;
}

}  // namespace skyweave
