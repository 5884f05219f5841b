// A `skyweave swarm` whose launcher is killed with SIGKILL mid-run: within 5 s no process of the
// run is left and none of its Fast DDS files in /dev/shm (the children get PR_SET_PDEATHSIG
// SIGTERM, end in order and the last one out removes what the launcher left), the run directory
// reads interrupted, and `swarm --resume` ends it byte-identical to a sim of the same config.
// The kill comes before the first checkpoint, so the resume starts the run over in its directory.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "common/io/run_state.h"
#include "common/transport/dds/shm_cleanup.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A small BO-MADDPG run (LearningSwarm's networks, shorter episodes): a few seconds in the
// sanitizer build. learn.checkpoint_every beyond the run: the only checkpoint is the final one.
std::string training_args() {
  return "--config " + kPaper +
         " --uavs 3 --seed 5 --algo bo_maddpg --episodes 3 --eval-every 1 --eval-episodes 1 "
         "--set episode.slots=20 --set learn.batch=8 --set learn.sync_every=5 "
         "--set learn.checkpoint_every=100 --set learn.actor_hidden=[16,16] "
         "--set learn.critic_hidden=[16,16] --set clock.stall_s=30";
}

// The files in /dev/shm that process `pid` maps or has open: the run's files, when asked of every
// process of the run.
std::set<std::string> shm_files_of(pid_t pid) {
  std::set<std::string> files;
  const fs::path proc = "/proc/" + std::to_string(pid);
  std::istringstream maps(read_file(proc / "maps"));
  for (std::string line; std::getline(maps, line);) {
    const auto at = line.find(std::string(kShmDir) + "/");
    if (at != std::string::npos) files.insert(fs::path(line.substr(at)).filename());
  }
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator(proc / "fd", ec)) {
    std::error_code link_ec;
    const fs::path target = fs::read_symlink(fd.path(), link_ec);
    if (!link_ec && target.parent_path() == kShmDir) files.insert(target.filename());
  }
  return files;
}

void expect_same_files(const fs::path& a, const fs::path& b) {
  for (const char* f : {"episodes.csv", "slots.csv", "eval.csv", "eval_slots.csv", "decisions.csv",
                        "checkpoints/checkpoint.bin"}) {
    const std::string x = read_file(a / f), y = read_file(b / f);
    ASSERT_GT(x.size(), 50u) << a / f;
    EXPECT_TRUE(x == y) << f << " differs between " << a << " and " << b;
  }
}

// never: Fast DDS's default transports, whose shared memory the children must remove as they end;
// on-failure (the default): the children journal and run over UDP, mapping no shared memory.
class LauncherDeath : public ::testing::TestWithParam<std::string> {};

TEST_P(LauncherDeath, NothingIsLeftWithin5sAndTheResumedRunEqualsSim) {
  const std::string restart = GetParam();
  const fs::path dir = scratch("launcher-death-" + restart);
  const std::string args = training_args();
  const auto sim = run_skyweave("sim " + args + " --out " + (dir / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;

  // Orphans are handed to us instead of init: we reap them and see how each one died.
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const std::vector<std::string> shm_before = list_fastdds_shm_segments();
  const std::string run_id = "launcher-death-" + std::to_string(::getpid());
  const fs::path run = dir / "killed", pid_file = dir / "pid";
  std::thread launcher([&] {
    const std::string cmd = "sh -c 'echo $$ > " + pid_file.string() + "; exec " +
                            std::string(SKYWEAVE_BINARY) + " swarm " + args + " --restart " +
                            restart + " --run-id " + run_id + " --out " + run.string() + "' > " +
                            (dir / "killed.log").string() + " 2>&1";
    (void)std::system(cmd.c_str());
  });
  // Mid-run: once the first training episode is in episodes.csv (header + 1 row).
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  auto rows = [&] {
    const std::string csv = read_file(run / "episodes.csv");
    return std::count(csv.begin(), csv.end(), '\n');
  };
  while (rows() < 2 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const pid_t launcher_pid = std::atoi(read_file(pid_file).c_str());
  const std::vector<pid_t> children = testing::role_processes_with("--run-id " + run_id + " ");
  std::set<std::string> run_files;
  for (pid_t pid : children) run_files.merge(shm_files_of(pid));
  if (launcher_pid > 0) {
    run_files.merge(shm_files_of(launcher_pid));
    ::kill(launcher_pid, SIGKILL);
  }
  const auto killed_at = Clock::now();
  launcher.join();
  ASSERT_GE(rows(), 2) << read_file(dir / "killed.log");
  ASSERT_EQ(children.size(), 5u) << "env, bs and 3 UAVs";
  // The watch sees what it looks for: each of the 6 participants has a segment of its own.
  if (restart == "never") {
    ASSERT_GE(run_files.size(), 6u);
  }
  if (restart == "on-failure") {
    ASSERT_TRUE(run_files.empty()) << *run_files.begin();
    ASSERT_TRUE(fs::exists(run / "journal" / "env.journal"));
  }
  ASSERT_FALSE(fs::exists(run / "summary.json")) << "the run ended before the kill";

  // Until every child is reaped and every file the run used is gone, at most 5 s.
  std::map<pid_t, int> statuses;
  auto files_left = [&] {
    std::vector<std::string> left;
    for (const std::string& f : list_fastdds_shm_segments()) {
      if (run_files.count(f)) left.push_back(f);
    }
    return left;
  };
  while (Clock::now() < killed_at + std::chrono::seconds(5)) {
    for (pid_t pid : children) {
      int status = 0;
      if (!statuses.count(pid) && ::waitpid(pid, &status, WNOHANG) == pid) statuses[pid] = status;
    }
    if (statuses.size() == children.size() && files_left().empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double took_s = std::chrono::duration<double>(Clock::now() - killed_at).count();
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
  std::cout << "kill -9 of the launcher to nothing left: " << took_s << " s\n";
  EXPECT_EQ(statuses.size(), children.size()) << "a child outlived its launcher by 5 s";
  bool orderly = true;
  for (const auto& [pid, status] : statuses) {
    // Died of the SIGTERM after an orderly end (SIGALRM: it hung; SIGKILL: it got no chance).
    const bool by_sigterm = WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM;
    EXPECT_TRUE(by_sigterm) << "child " << pid << " status " << status;
    orderly = orderly && by_sigterm;
  }
  if (!orderly) {
    // Where each one stopped, before the resume appends to the logs.
    for (const auto& log : fs::directory_iterator(run / "logs")) {
      std::cout << log.path() << ":\n" << read_file(log.path());
    }
  }
  EXPECT_TRUE(testing::role_processes_with("--run-id " + run_id + " ").empty());
  EXPECT_TRUE(files_left().empty()) << "left behind: " << files_left().front();
  for (const std::string& f : list_fastdds_shm_segments()) {
    EXPECT_NE(std::find(shm_before.begin(), shm_before.end(), f), shm_before.end())
        << "new since the run started: " << f;
  }
  EXPECT_LT(took_s, 5.0);

  // The directory says what happened, and a command that needs a finished run refuses it.
  EXPECT_EQ(read_run_state(run).status, RunStatus::kInterrupted);
  const auto plot = run_skyweave("plot " + run.string());
  EXPECT_EQ(plot.exit_code, 2) << plot.output;
  EXPECT_NE(plot.output.find(run.string() + " is interrupted"), std::string::npos) << plot.output;

  // No checkpoint yet: the resume starts over, from episode 0, and ends as the sim did.
  ASSERT_FALSE(fs::exists(run / "checkpoints" / "checkpoint.bin"));
  const auto resumed = run_skyweave("swarm --resume " + run.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expect_same_files(dir / "sim", run);
  EXPECT_EQ(read_run_state(run).status, RunStatus::kComplete);
  const auto again = run_skyweave("swarm --resume " + run.string());
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find(run.string() + " is complete"), std::string::npos) << again.output;
}

INSTANTIATE_TEST_SUITE_P(Restart, LauncherDeath, ::testing::Values("never", "on-failure"),
                         [](const auto& info) {
                           return info.param == "never" ? std::string("Never")
                                                        : std::string("OnFailure");
                         });

}  // namespace
}  // namespace skyweave
