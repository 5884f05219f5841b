// `skyweave experiment list|plan|run` end to end on a tiny experiment of 20-slot episodes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/io/run_state.h"
#include "launcher/experiment_runner.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
using testing::write_file;
namespace fs = std::filesystem;

// 2 variants; quick: 2 seeds of 2 training episodes of 20 slots, an evaluation after each.
fs::path tiny_experiments(const fs::path& dir) {
  fs::create_directories(dir / "experiments");
  write_file(dir / "experiments" / "tiny.yaml", "description: a tiny study\nconfig: " + kPaper +
                                                    "\nset: [episode.slots=20]\n"
                                                    "episodes: 3\neval_every: 1\nseeds: 4\n"
                                                    "quick: {episodes: 2, seeds: 2}\n"
                                                    "runs:\n"
                                                    "  - {name: hover}\n"
                                                    "  - {name: layered, algo: layered}\n");
  return dir / "experiments";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(ExperimentCli, PlanPrintsOneSimCommandLinePerRun) {
  const fs::path dir = scratch("experiment-plan");
  const fs::path experiments = tiny_experiments(dir);
  const auto r = run_skyweave("experiment plan tiny --quick --dir " + experiments.string() +
                              " --out /o 2>/dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string head = "skyweave sim --config " + kPaper + " --set episode.slots=20 ";
  // 2 variants x 2 quick seeds, seed by seed.
  EXPECT_EQ(r.output,
            head + "--episodes 2 --eval-every 1 --seed 1 --out /o/tiny/hover-s1\n" + head +
                "--algo layered --episodes 2 --eval-every 1 --seed 1 "
                "--out /o/tiny/layered-s1\n" +
                head + "--episodes 2 --eval-every 1 --seed 2 --out /o/tiny/hover-s2\n" + head +
                "--algo layered --episodes 2 --eval-every 1 --seed 2 "
                "--out /o/tiny/layered-s2\n");
}

TEST(ExperimentCli, ListPrintsNameRunsEstimateAndDescription) {
  const fs::path experiments = tiny_experiments(scratch("experiment-list"));
  const auto r = run_skyweave("experiment list --dir " + experiments.string() + " 2>/dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 2 variants x 4 seeds.
  EXPECT_TRUE(r.output.starts_with("tiny  8 runs  est. ")) << r.output;
  EXPECT_TRUE(r.output.ends_with(" serial)  a tiny study\n")) << r.output;
}

TEST(ExperimentCli, UnknownExperimentAndBadKeyAreCommandLineErrors) {
  const fs::path dir = scratch("experiment-errors");
  const fs::path experiments = tiny_experiments(dir);
  auto r = run_skyweave("experiment plan nosuch --dir " + experiments.string() + " --out /o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no experiment nosuch"), std::string::npos) << r.output;
  write_file(experiments / "bad.yaml",
             "description: d\nepisodes: 1\nruns: [{name: a, set: [uavs.cont=2]}]\n");
  r = run_skyweave("experiment plan bad --dir " + experiments.string() + " --out /o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.yaml: run a-s1: config error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("uavs.cont"), std::string::npos) << r.output;
}

TEST(ExperimentCli, RunQuickTwiceRunsNothingTheSecondTimeAndRedoesAHalfWrittenRun) {
  const fs::path dir = scratch("experiment-run");
  const fs::path experiments = tiny_experiments(dir);
  const std::string run = "experiment run tiny --quick --jobs 2 --dir " + experiments.string() +
                          " --out " + (dir / "out").string();
  auto r = run_skyweave(run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs, 0 finished already, 4 to run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4/4 runs done, 0 failed"), std::string::npos) << r.output;
  const fs::path layered = dir / "out" / "tiny" / "layered-s2";
  EXPECT_EQ(run_state(layered, 2), RunState::kFinished);
  EXPECT_EQ(count(read_file(layered / "eval.csv"), "\n"), 3u);  // header + 2 evaluations
  const auto written = fs::last_write_time(layered / "summary.json");

  r = run_skyweave(run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs, 4 finished already, 0 to run"), std::string::npos) << r.output;
  EXPECT_EQ(fs::last_write_time(layered / "summary.json"), written);

  // A run killed before its summary: redone, and only it.
  const fs::path hover = dir / "out" / "tiny" / "hover-s1";
  fs::remove(hover / "summary.json");
  EXPECT_EQ(run_state(hover, 2), RunState::kPartial);
  r = run_skyweave(run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs, 3 finished already, 1 to run"), std::string::npos) << r.output;
  EXPECT_EQ(run_state(hover, 2), RunState::kFinished);
  EXPECT_EQ(fs::last_write_time(layered / "summary.json"), written);

  // The full version (3 episodes) into the same folder: refused, nothing removed.
  r = run_skyweave("experiment run tiny --dir " + experiments.string() + " --out " +
                   (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("holds a finished run of another number of episodes than 3"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(fs::last_write_time(layered / "summary.json"), written);
}

// The route of GNU parallel or a job array: the plan's lines run by a shell, then `run` finds
// every run finished.
TEST(ExperimentCli, RunsThatThePlansLinesFinishedAreNotRunAgain) {
  const fs::path dir = scratch("experiment-plan-sh");
  const fs::path experiments = tiny_experiments(dir);
  const std::string selection =
      " tiny --quick --dir " + experiments.string() + " --out " + (dir / "out").string();
  const std::string bin_dir = fs::path(SKYWEAVE_BINARY).parent_path().string();
  const std::string pipeline = "export PATH=" + bin_dir + ":$PATH; " + SKYWEAVE_BINARY +
                               " experiment plan" + selection + " | sh -e > " +
                               (dir / "sh.log").string() + " 2>&1";
  ASSERT_EQ(std::system(pipeline.c_str()), 0) << read_file(dir / "sh.log");
  const auto r = run_skyweave("experiment run" + selection);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs, 4 finished already, 0 to run"), std::string::npos) << r.output;
}

TEST(ExperimentCli, GnuParallelRunsThePlanOnTwoJobs) {
  // The route for sweeps beyond one machine: GNU parallel (Debian's `parallel`, which
  // scripts/bootstrap.sh installs) runs the plan's lines, here on one host with two jobs.
  const fs::path dir = scratch("experiment-plan-parallel");
  const fs::path experiments = tiny_experiments(dir);
  const std::string selection =
      " tiny --quick --dir " + experiments.string() + " --out " + (dir / "out").string();
  const std::string bin_dir = fs::path(SKYWEAVE_BINARY).parent_path().string();
  const std::string pipeline = "export PATH=" + bin_dir + ":$PATH; " + SKYWEAVE_BINARY +
                               " experiment plan" + selection +
                               " | parallel --will-cite --halt now,fail=1 -j 2 > " +
                               (dir / "parallel.log").string() + " 2>&1";
  ASSERT_EQ(std::system(pipeline.c_str()), 0) << read_file(dir / "parallel.log");
  const auto r = run_skyweave("experiment run" + selection);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs, 4 finished already, 0 to run"), std::string::npos) << r.output;
}

TEST(ExperimentRunState, FinishedNeedsASummaryWithoutErrorAndTheRunsEpisodes) {
  const fs::path dir = scratch("experiment-state");
  EXPECT_EQ(run_state(dir / "none", 3), RunState::kAbsent);
  write_file(dir / "run.json", R"({"episodes": 3})");
  EXPECT_EQ(run_state(dir, 3), RunState::kPartial);  // no summary.json yet
  write_file(dir / "summary.json", R"({"episodes": 3, "error": "sim stopped: x"})");
  EXPECT_EQ(run_state(dir, 3), RunState::kPartial);
  write_file(dir / "summary.json", R"({"episodes": 3})");
  EXPECT_EQ(run_state(dir, 3), RunState::kFinished);
  EXPECT_EQ(run_state(dir, 5), RunState::kFinishedOtherLength);
  write_file(dir / "summary.json", R"({"episodes": 2})");  // run.json says 3
  EXPECT_EQ(run_state(dir, 3), RunState::kPartial);
}

TEST(ExperimentRunState, StateJsonDecidesOverTheSummary) {
  const fs::path dir = scratch("experiment-state-json");
  write_file(dir / "run.json", R"({"episodes": 3})");
  write_file(dir / "summary.json", R"({"episodes": 3})");
  EXPECT_EQ(run_state(dir, 3), RunState::kFinished);  // no state.json: an older build's directory
  {
    RunStateMarker marker(RunDirectory::reopen(dir), "sim");
    EXPECT_EQ(run_state(dir, 3), RunState::kRunning);  // another process runs it: not ours to touch
    marker.complete();
    EXPECT_EQ(run_state(dir, 3), RunState::kFinished);
  }
  { RunStateMarker marker(RunDirectory::reopen(dir), "sim"); }  // a resume killed: interrupted
  EXPECT_EQ(run_state(dir, 3), RunState::kPartial);             // though the summary says finished
  EXPECT_NE(run_state_text(dir).find(dir.string() + " is interrupted (skyweave sim, pid "),
            std::string::npos)
      << run_state_text(dir);
  {
    RunStateMarker marker(RunDirectory::reopen(dir), "sim");
    marker.fail("sim stopped: x");
  }
  EXPECT_EQ(run_state(dir, 3), RunState::kPartial);
  write_file(dir / "state.json", "{\"state\": 1}");
  EXPECT_EQ(run_state(dir, 3), RunState::kPartial);
}

TEST(ExperimentEstimate, ARealtimeSwarmTakesAtLeastItsClockAndASimDoesNot) {
  // 2 episodes of 100 slots, no evaluation, nothing learns (50,000 sim slots/s).
  const Config c = parse_config(
      "{}", "<test>",
      {"episode.slots=100", "learn.eval_every=0", "clock.mode=realtime", "clock.slot_ms=100"});
  EXPECT_NEAR(estimated_run_seconds(c, 2, RunCommand::kSim), 200.0 / 50000.0, 1e-12);
  // 200 slots x 0.1 s, and the start-up of 3 UAVs: 3 + 0.1 x 3 s.
  EXPECT_NEAR(estimated_run_seconds(c, 2, RunCommand::kSwarm), 20.0 + 3.3, 1e-9);
  // Lockstep: the sim's pace over 0.62, no clock to wait for.
  const Config l = parse_config("{}", "<test>", {"episode.slots=100", "learn.eval_every=0"});
  EXPECT_NEAR(estimated_run_seconds(l, 2, RunCommand::kSwarm), 3.3 + 200.0 / 50000.0 / 0.62, 1e-9);
}

}  // namespace
}  // namespace skyweave
