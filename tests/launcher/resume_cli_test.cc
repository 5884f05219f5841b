// `skyweave sim --resume DIR`: what it refuses (exit 2, naming why) and that resuming a finished
// run changes none of its files. The resume of a killed run is LearningSwarm's test.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

const std::string kSmallTraining =
    " --set episode.slots=20 --set learn.batch=8 --set learn.actor_hidden=[8] "
    "--set learn.critic_hidden=[8] --set learn.checkpoint_every=1 --algo layered --eval-every 1";

TEST(ResumeCli, AScriptedRunHasNothingToResume) {
  const fs::path dir = scratch("resume-scripted");
  ASSERT_EQ(run_skyweave("sim --config " + kPaper + " --episodes 1 --set episode.slots=10 --out " +
                         (dir / "run").string())
                .exit_code,
            0);
  const auto r = run_skyweave("sim --resume " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("learn.algo none does not train: nothing to resume"), std::string::npos)
      << r.output;
}

TEST(ResumeCli, AMissingCheckpointIsNamed) {
  const fs::path dir = scratch("resume-no-checkpoint");
  ASSERT_EQ(run_skyweave("sim --config " + kPaper + " --episodes 2" + kSmallTraining + " --out " +
                         (dir / "run").string())
                .exit_code,
            0);
  fs::remove(dir / "run" / "checkpoints" / "checkpoint.bin");
  const auto r = run_skyweave("sim --resume " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.bin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing to resume from"), std::string::npos) << r.output;
}

TEST(ResumeCli, ResumingAFinishedRunChangesNothing) {
  const fs::path dir = scratch("resume-finished");
  const fs::path run = dir / "run";
  ASSERT_EQ(run_skyweave("sim --config " + kPaper + " --episodes 3" + kSmallTraining + " --out " +
                         run.string())
                .exit_code,
            0);
  const std::string episodes = read_file(run / "episodes.csv"), evals = read_file(run / "eval.csv"),
                    eval_slots = read_file(run / "eval_slots.csv"),
                    checkpoint = read_file(run / "checkpoints" / "checkpoint.bin");
  ASSERT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 1 + 3);
  // The header and 3 evaluations of one 20-slot episode of 3 UAVs (the paper's N).
  ASSERT_EQ(std::count(eval_slots.begin(), eval_slots.end(), '\n'), 1 + 3 * 20 * 3);
  const auto r = run_skyweave("sim --resume " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(run / "episodes.csv"), episodes);
  EXPECT_EQ(read_file(run / "eval.csv"), evals);
  // The last evaluation (episode 3) is redone: cut back to the two before it, then written again.
  EXPECT_EQ(read_file(run / "eval_slots.csv"), eval_slots);
  EXPECT_EQ(read_file(run / "checkpoints" / "checkpoint.bin"), checkpoint);
}

TEST(ResumeCli, AResumeIsRecordedInRunJsonWithTheRunsNewLength) {
  const fs::path dir = scratch("resume-record");
  const fs::path run = dir / "run";
  ASSERT_EQ(run_skyweave("sim --config " + kPaper + " --episodes 2" + kSmallTraining + " --out " +
                         run.string())
                .exit_code,
            0);
  const auto before = nlohmann::json::parse(read_file(run / "run.json"));
  EXPECT_EQ(before["episodes"], 2);
  EXPECT_FALSE(before.contains("resumed"));
  const auto r = run_skyweave("sim --resume " + run.string() + " --episodes 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto after = nlohmann::json::parse(read_file(run / "run.json"));
  // The run is now 3 episodes long (the experiment runner and a later resume read it) ...
  EXPECT_EQ(after["episodes"], 3);
  EXPECT_EQ(nlohmann::json::parse(read_file(run / "summary.json"))["episodes"], 3);
  // ... how it was started is kept, and the resume is added: from the checkpoint's 2 episodes.
  EXPECT_EQ(after["args"], before["args"]);
  ASSERT_EQ(after["resumed"].size(), 1u) << after.dump();
  const auto& resume = after["resumed"][0];
  EXPECT_EQ(resume["from_episode"], 2);
  EXPECT_EQ(resume["command"], "sim");
  EXPECT_EQ(resume["args"][1], "--resume");
  EXPECT_EQ(resume["algo"], "layered");
  EXPECT_EQ(resume["build"], before["build"]);
}

}  // namespace
}  // namespace skyweave
