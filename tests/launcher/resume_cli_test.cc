// `skyweave sim --resume DIR`: what it refuses (exit 2, naming why: a complete or running run, a
// missing or bad checkpoint), and that an interrupted run without a checkpoint starts over and
// ends identical to an uninterrupted one. The resume of a killed swarm is LearningSwarm's and
// LauncherDeath's test.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "common/io/run_state.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
using testing::write_file;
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

// state.json of a run whose process was killed: `running`, and nobody holds its lock.
void mark_killed(const fs::path& run) {
  write_file(run / "state.json",
             R"({"state":"running","command":"sim","pid":1,"host":"h","started":"x"})"
             "\n");
}

TEST(ResumeCli, AMissingCheckpointOfAnUnmarkedRunIsNamed) {
  const fs::path dir = scratch("resume-no-checkpoint");
  ASSERT_EQ(run_skyweave("sim --config " + kPaper + " --episodes 2" + kSmallTraining + " --out " +
                         (dir / "run").string())
                .exit_code,
            0);
  // A directory of a build before state.json: without a checkpoint, nothing says where to start.
  fs::remove(dir / "run" / "state.json");
  fs::remove(dir / "run" / "checkpoints" / "checkpoint.bin");
  const auto r = run_skyweave("sim --resume " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.bin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing to resume from"), std::string::npos) << r.output;
}

TEST(ResumeCli, ABadCheckpointOfAnInterruptedRunIsNamed) {
  const fs::path dir = scratch("resume-bad-checkpoint");
  const fs::path run = dir / "run";
  ASSERT_EQ(run_skyweave("sim --config " + kPaper + " --episodes 2" + kSmallTraining + " --out " +
                         run.string())
                .exit_code,
            0);
  mark_killed(run);
  fs::resize_file(run / "checkpoints" / "checkpoint.bin", 40);  // torn: not started over
  const auto r = run_skyweave("sim --resume " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.bin"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing to resume from"), std::string::npos) << r.output;
}

TEST(ResumeCli, ACompleteRunIsRefusedAndKept) {
  const fs::path dir = scratch("resume-finished");
  const fs::path run = dir / "run";
  ASSERT_EQ(run_skyweave("sim --config " + kPaper + " --episodes 3" + kSmallTraining + " --out " +
                         run.string())
                .exit_code,
            0);
  const std::string episodes = read_file(run / "episodes.csv"),
                    state = read_file(run / "state.json");
  ASSERT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 1 + 3);
  EXPECT_EQ(nlohmann::json::parse(state)["state"], "complete") << state;
  for (const std::string extra : {"", " --episodes 3", " --episodes 2"}) {
    const auto r = run_skyweave("sim --resume " + run.string() + extra);
    EXPECT_EQ(r.exit_code, 2) << extra << ": " << r.output;
    EXPECT_NE(r.output.find(run.string() + " is complete (skyweave sim, pid "), std::string::npos)
        << r.output;
    EXPECT_NE(
        r.output.find("nothing to resume (--episodes N longer than the run's 3 continues it)"),
        std::string::npos)
        << r.output;
  }
  EXPECT_EQ(read_file(run / "episodes.csv"), episodes);
  EXPECT_EQ(read_file(run / "state.json"), state);
}

TEST(ResumeCli, ARunningRunIsRefused) {
  const fs::path dir = scratch("resume-running");
  const fs::path run = dir / "run";
  ASSERT_EQ(run_skyweave("sim --config " + kPaper + " --episodes 1" + kSmallTraining + " --out " +
                         run.string())
                .exit_code,
            0);
  // Another process runs the directory: it holds the lock of state.json.
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t holder = ::fork();
  ASSERT_GE(holder, 0);
  if (holder == 0) {
    ::close(ready[0]);
    RunStateMarker marker(RunDirectory::reopen(run), "sim");
    const char byte = 1;
    [[maybe_unused]] ssize_t n = ::write(ready[1], &byte, 1);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  const std::string episodes = read_file(run / "episodes.csv");
  const auto r = run_skyweave("sim --resume " + run.string() + " --episodes 2");
  ::kill(holder, SIGKILL);
  ::waitpid(holder, nullptr, 0);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find(run.string() + " is running (skyweave sim, pid " + std::to_string(holder)),
      std::string::npos)
      << r.output;
  EXPECT_EQ(read_file(run / "episodes.csv"), episodes);
}

TEST(ResumeCli, AnInterruptedRunWithoutACheckpointStartsOverAndEndsIdentical) {
  const fs::path dir = scratch("resume-start-over");
  const std::string args = "sim --config " + kPaper + " --episodes 3" + kSmallTraining;
  ASSERT_EQ(run_skyweave(args + " --out " + (dir / "whole").string()).exit_code, 0);
  // As a run killed during its first episodes leaves it: rows of some episodes, no checkpoint,
  // no summary, state.json still `running`.
  const fs::path run = dir / "killed";
  ASSERT_EQ(run_skyweave(args + " --out " + run.string()).exit_code, 0);
  fs::remove_all(run / "checkpoints");
  fs::remove(run / "summary.json");
  fs::remove(run / "eval.csv");  // killed before the file was written, even
  write_file(run / "slots.csv", read_file(run / "slots.csv").substr(0, 500));
  mark_killed(run);
  EXPECT_EQ(read_run_state(run).status, RunStatus::kInterrupted);

  const auto r = run_skyweave("sim --resume " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f :
       {"episodes.csv", "slots.csv", "eval.csv", "eval_slots.csv", "checkpoints/checkpoint.bin"}) {
    EXPECT_TRUE(read_file(dir / "whole" / f) == read_file(run / f)) << f;
  }
  EXPECT_EQ(read_run_state(run).status, RunStatus::kComplete);
  const auto record = nlohmann::json::parse(read_file(run / "run.json"));
  ASSERT_EQ(record["resumed"].size(), 1u) << record.dump();
  EXPECT_EQ(record["resumed"][0]["from_episode"], 0);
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
