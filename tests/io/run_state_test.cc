// state.json and its lock: what a reader concludes, and that a run whose process is SIGKILLed
// reads interrupted (the kernel lets go of its flock; no pid is trusted).
#include "common/io/run_state.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace skyweave {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("skyweave-run-state-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(RunDirectoryState, RunningWithoutALockHolderIsInterrupted) {
  EXPECT_EQ(effective_status(RunStatus::kRunning, true), RunStatus::kRunning);
  EXPECT_EQ(effective_status(RunStatus::kRunning, false), RunStatus::kInterrupted);
  // An end recorded is the end, whoever holds the lock (the runner lets go just after).
  for (const RunStatus ended :
       {RunStatus::kComplete, RunStatus::kFailed, RunStatus::kInterrupted}) {
    EXPECT_EQ(effective_status(ended, true), ended);
    EXPECT_EQ(effective_status(ended, false), ended);
  }
}

TEST(RunDirectoryState, ParsesTheRecordAndRejectsWhatIsNone) {
  const RunStateRecord s = parse_run_state(
      R"({"state":"failed","command":"swarm","pid":4242,"host":"h","started":"2026-01-02T03:04:05Z",)"
      R"("ended":"2026-01-02T03:05:00Z","error":"swarm stopped: uav 2 exited with status 1"})",
      "d/state.json");
  EXPECT_EQ(s.status, RunStatus::kFailed);
  EXPECT_EQ(s.command, "swarm");
  EXPECT_EQ(s.pid, 4242);
  EXPECT_EQ(s.host, "h");
  EXPECT_EQ(s.ended, "2026-01-02T03:05:00Z");
  EXPECT_EQ(describe_run_state("d", s),
            "d is failed (skyweave swarm, pid 4242 on host h, started 2026-01-02T03:04:05Z, ended "
            "2026-01-02T03:05:00Z: swarm stopped: uav 2 exited with status 1)");
  for (const char* bad : {"", "[1]", R"({"state":"done"})", R"({"pid":1})"}) {
    try {
      parse_run_state(bad, "d/state.json");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("d/state.json"), std::string::npos) << e.what();
    }
  }
}

TEST(RunDirectoryState, ADirectoryWithoutStateJsonIsUnmarked) {
  const fs::path dir = fresh_dir("unmarked");
  EXPECT_EQ(read_run_state(dir).status, RunStatus::kUnmarked);
  EXPECT_FALSE(run_lock_held(dir));
}

TEST(RunDirectoryState, TheMarkerRecordsTheEndAndLetsGoOfTheLock) {
  const fs::path dir = fresh_dir("ends");
  const RunDirectory run = RunDirectory::reopen(dir);
  {
    RunStateMarker marker(run, "sim");
    const RunStateRecord s = read_run_state(dir);
    EXPECT_EQ(s.status, RunStatus::kRunning);
    EXPECT_EQ(s.command, "sim");
    EXPECT_EQ(s.pid, ::getpid());
    EXPECT_TRUE(s.ended.empty());
    // A second runner of the same directory is refused, naming it and its state.
    try {
      RunStateMarker second(run, "sim");
      ADD_FAILURE() << "a second marker took the lock";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(dir.string() + " is running"), std::string::npos)
          << e.what();
    }
    marker.complete();
    EXPECT_EQ(read_run_state(dir).status, RunStatus::kComplete);  // lock still held: complete
  }
  EXPECT_FALSE(run_lock_held(dir));
  EXPECT_EQ(read_run_state(dir).status, RunStatus::kComplete);
  {
    RunStateMarker marker(run, "swarm");  // a resume: the directory's next run
    marker.fail("swarm stopped: bs exited with status 1");
  }
  const RunStateRecord failed = read_run_state(dir);
  EXPECT_EQ(failed.status, RunStatus::kFailed);
  EXPECT_EQ(failed.error, "swarm stopped: bs exited with status 1");
  EXPECT_FALSE(failed.ended.empty());
  { RunStateMarker marker(run, "sim"); }  // ended without recording it (an exception, say)
  EXPECT_EQ(read_run_state(dir).status, RunStatus::kInterrupted);
}

TEST(RunDirectoryState, ARunWhoseProcessIsKilledReadsInterrupted) {
  const fs::path dir = fresh_dir("killed");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    RunStateMarker marker(RunDirectory::reopen(dir), "swarm");
    const char byte = 1;
    [[maybe_unused]] ssize_t n = ::write(ready[1], &byte, 1);
    for (;;) ::pause();  // until SIGKILLed: no destructor, no end recorded
  }
  ::close(ready[1]);
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  const RunStateRecord live = read_run_state(dir);
  EXPECT_EQ(live.status, RunStatus::kRunning);
  EXPECT_EQ(live.pid, child);
  EXPECT_TRUE(run_lock_held(dir));
  ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  const RunStateRecord dead = read_run_state(dir);
  EXPECT_EQ(dead.status, RunStatus::kInterrupted);
  EXPECT_EQ(dead.pid, child);  // the record stays as the dead process left it
  EXPECT_NE(describe_run_state(dir, dead).find("ended without recording the run's end"),
            std::string::npos)
      << describe_run_state(dir, dead);
  // The directory can be run again (a resume): the dead process's lock is gone.
  RunStateMarker again(RunDirectory::reopen(dir), "swarm");
  EXPECT_EQ(read_run_state(dir).status, RunStatus::kRunning);
}

}  // namespace
}  // namespace skyweave
