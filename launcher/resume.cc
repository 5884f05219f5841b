#include "launcher/resume.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bs_agent/checkpoint_files.h"
#include "bs_agent/trainer.h"
#include "common/learn/checkpoint.h"

namespace skyweave {

ResumePlan plan_resume(const std::filesystem::path& dir, std::optional<int> episodes) {
  ResumePlan plan;
  plan.config = load_config((dir / "config.yaml").string());
  if (!plan.config.learn.learns()) {
    throw std::invalid_argument(dir.string() + ": learn.algo " + algo_name(plan.config.learn.algo) +
                                " does not train: nothing to resume");
  }
  if (episodes) {
    plan.episodes = *episodes;
  } else {
    const std::filesystem::path run_file = dir / "run.json";
    std::ifstream in(run_file);
    if (!in) throw std::invalid_argument("cannot read " + run_file.string() + "; give --episodes");
    try {
      plan.episodes = nlohmann::json::parse(in).at("episodes").get<int>();
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(run_file.string() + ": " + e.what());
    }
  }
  plan.checkpoint = dir / "checkpoints" / kCheckpointFile;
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
