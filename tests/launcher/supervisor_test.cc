// The supervisor and the shm cleanup against real processes: children that sleep, fail, crash,
// and a launcher that is itself SIGKILLed.
#include "launcher/supervisor.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/transport/dds/shm_cleanup.h"

namespace skyweave {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// kill(pid, 0) fails with ESRCH only once the process is gone and reaped.
bool gone(pid_t pid) { return ::kill(pid, 0) == -1 && errno == ESRCH; }

fs::path fresh_dir(const std::string& tag) {
  fs::path dir =
      fs::temp_directory_path() / ("skyweave_" + tag + "_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Polls until `done` or the deadline; returns done().
template <typename Done>
bool wait_until(Done done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

TEST(Supervisor, AFailureHandlerStartsTheChildAgainUntilItGivesUp) {
  const fs::path dir = fresh_dir("restart");
  const std::string marker = (dir / "second-life").string();
  // "bs" fails once (no marker yet) and succeeds when started again; "uav 1" always fails, and
  // the handler lets it die 3 times before it reports its own verdict.
  std::vector<std::string> causes;
  int uav_deaths = 0;
  Supervisor supervisor(
      {{"bs",
        {"/bin/sh", "-c",
         "if [ -f " + marker + " ]; then exit 0; fi; touch " + marker + "; exit 5"},
        {},
        ""},
       {"uav 1", {"/bin/sh", "-c", "kill -9 $$"}, {}, ""}},
      [&](const ChildSpec& child, const std::string& cause) -> std::optional<std::string> {
        causes.push_back(child.name + ": " + cause);
        if (child.name == "uav 1" && ++uav_deaths == 3) return "uav 1 gave up";
        return std::nullopt;
      });
  supervisor.start();
  ASSERT_TRUE(wait_until(
      [&] {
        supervisor.poll();
        return !supervisor.failures().empty();
      },
      5s));
  supervisor.stop_all(500ms);
  EXPECT_EQ(supervisor.failures(), std::vector<std::string>{"uav 1 gave up"});
  // bs once, uav 1 three times; the handler is told the cause without the child's name.
  EXPECT_EQ(std::count(causes.begin(), causes.end(), "bs: exited with status 5"), 1);
  EXPECT_EQ(std::count(causes.begin(), causes.end(), "uav 1: killed by signal 9 (SIGKILL)"), 3);
  EXPECT_EQ(causes.size(), 4u);
  EXPECT_TRUE(fs::exists(marker));
}

TEST(Supervisor, ARestartDelayKeepsTheChildDownThatLong) {
  const fs::path dir = fresh_dir("restart_delay");
  const std::string starts = (dir / "starts").string();
  // Each start appends its time in ms; the first fails, the second succeeds.
  const std::string script =
      "date +%s%3N >> " + starts + "; [ $(wc -l < " + starts + ") -ge 2 ] && exit 0; exit 5";
  Supervisor supervisor(
      {{"uav 2", {"/bin/sh", "-c", script}, {}, ""}},
      [](const ChildSpec&, const std::string&) { return std::nullopt; }, 600ms);
  supervisor.start();
  ASSERT_TRUE(wait_until(
      [&] {
        supervisor.poll();
        return supervisor.all_exited_ok();
      },
      5s));
  std::ifstream in(starts);
  long long first = 0, second = 0;
  in >> first >> second;
  // Down at least the 600 ms (the first run itself takes some ms more).
  EXPECT_GE(second - first, 600);
  EXPECT_LT(second - first, 3000);
  EXPECT_TRUE(supervisor.failures().empty());
}

TEST(Supervisor, StopAllEndsAChildWaitingForItsRestart) {
  Supervisor supervisor(
      {{"uav 2", {"/bin/sh", "-c", "exit 5"}, {}, ""}},
      [](const ChildSpec&, const std::string&) { return std::nullopt; }, 60s);
  supervisor.start();
  std::this_thread::sleep_for(200ms);
  EXPECT_FALSE(supervisor.poll().has_value());  // died, waits for its restart: no failure
  const auto t0 = std::chrono::steady_clock::now();
  supervisor.stop_all(500ms);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2s);
  EXPECT_FALSE(supervisor.all_exited_ok());
  EXPECT_TRUE(supervisor.failures().empty());
}

TEST(Supervisor, PollNamesTheChildAndHowItFailed) {
  Supervisor supervisor({{"env", {"/bin/sleep", "30"}, {}, ""},
                         {"bs", {"/bin/sh", "-c", "exit 3"}, {}, ""},
                         {"uav 2", {"/bin/sh", "-c", "kill -9 $$"}, {}, ""}});
  supervisor.start();
  ASSERT_TRUE(wait_until(
      [&] {
        supervisor.poll();
        return supervisor.failures().size() == 2;
      },
      2s));
  // Which of the two is reaped first depends on scheduling; poll() returns that one.
  const std::set<std::string> failures(supervisor.failures().begin(), supervisor.failures().end());
  EXPECT_EQ(failures, (std::set<std::string>{"bs exited with status 3",
                                             "uav 2 was killed by signal 9 (SIGKILL)"}));
  EXPECT_EQ(supervisor.poll(), supervisor.failures().front());
  EXPECT_FALSE(supervisor.all_exited_ok());
  const pid_t env = supervisor.pids().at(0);
  EXPECT_EQ(::kill(env, 0), 0);  // the sleeper is untouched by the others' failures
  supervisor.stop_all(500ms);
  EXPECT_TRUE(gone(env));
  EXPECT_EQ(supervisor.failures().size(), 2u);  // being stopped is not a failure
}

TEST(Supervisor, AChildThatFailedHasExitedToo) {
  Supervisor supervisor({{"env", {"/bin/sh", "-c", "exit 0"}, {}, ""},
                         {"bs", {"/bin/sh", "-c", "exit 3"}, {}, ""},
                         {"uav 1", {"/bin/sh", "-c", "sleep 0.5"}, {}, ""}});
  supervisor.start();
  ASSERT_TRUE(wait_until(
      [&] {
        supervisor.poll();
        return supervisor.failures().size() == 1;
      },
      2s));
  EXPECT_FALSE(supervisor.all_exited());  // the sleeper still runs
  ASSERT_TRUE(wait_until(
      [&] {
        supervisor.poll();
        return supervisor.all_exited();
      },
      5s));
  EXPECT_FALSE(supervisor.all_exited_ok());  // bs failed
  EXPECT_EQ(supervisor.failures(), std::vector<std::string>{"bs exited with status 3"});
}

TEST(Supervisor, AfterStopRestartingAFailureIsReportedWithoutAskingTheHandler) {
  int asked = 0;
  Supervisor supervisor({{"env", {"/bin/sh", "-c", "sleep 0.3; exit 4"}, {}, ""}},
                        [&](const ChildSpec&, const std::string&) {
                          ++asked;
                          return std::nullopt;  // would start it again
                        });
  supervisor.start();
  supervisor.stop_restarting();
  ASSERT_TRUE(wait_until(
      [&] {
        supervisor.poll();
        return supervisor.all_exited();
      },
      5s));
  EXPECT_EQ(asked, 0);
  EXPECT_EQ(supervisor.failures(), std::vector<std::string>{"env exited with status 4"});
}

TEST(Supervisor, StopRestartingKeepsAChildWaitingOutItsDelayDown) {
  int asked = 0;
  Supervisor supervisor(
      {{"uav 1", {"/bin/sh", "-c", "exit 4"}, {}, ""}},
      [&](const ChildSpec&, const std::string&) {
        ++asked;
        return std::nullopt;  // start it again, after the delay
      },
      std::chrono::milliseconds(300));
  supervisor.start();
  ASSERT_TRUE(wait_until(
      [&] {
        supervisor.poll();
        return asked == 1;
      },
      5s));
  EXPECT_FALSE(supervisor.all_exited());  // waiting out its delay
  const pid_t first = supervisor.pids().front();
  supervisor.stop_restarting();
  EXPECT_TRUE(supervisor.all_exited());
  EXPECT_EQ(supervisor.failures(), std::vector<std::string>{"uav 1 exited with status 4"});
  // Past the delay, polled, it is still the one process that ran.
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(supervisor.poll(), std::optional<std::string>("uav 1 exited with status 4"));
  EXPECT_EQ(supervisor.pids().front(), first);
  EXPECT_EQ(asked, 1);
}

TEST(Supervisor, StopAllLeavesNoChildAliveEvenOneIgnoringSigterm) {
  Supervisor supervisor({{"uav 1", {"sleep", "30"}, {}, ""},
                         {"uav 2", {"/bin/sh", "-c", "trap '' TERM; sleep 30"}, {}, ""}});
  supervisor.start();
  const std::vector<pid_t> pids = supervisor.pids();
  ASSERT_EQ(pids.size(), 2u);
  for (pid_t pid : pids) {
    // Own process group: the terminal's Ctrl-C reaches the launcher only.
    EXPECT_EQ(::getpgid(pid), pid);
    EXPECT_NE(::getpgid(pid), ::getpgrp());
  }
  std::this_thread::sleep_for(50ms);  // let the shell install its trap
  const auto begin = std::chrono::steady_clock::now();
  supervisor.stop_all(300ms);
  const auto took = std::chrono::steady_clock::now() - begin;
  EXPECT_GE(took, 300ms);  // uav 2 ignored SIGTERM, so the grace ran out before SIGKILL
  EXPECT_LT(took, 1500ms);
  for (pid_t pid : pids) EXPECT_TRUE(gone(pid)) << pid;
  EXPECT_TRUE(supervisor.failures().empty());
  supervisor.stop_all();  // idempotent
}

TEST(Supervisor, ExecFailureThrowsNamingTheChildAndStopsTheOthers) {
  Supervisor supervisor({{"env", {"/bin/sleep", "30"}, {}, ""},
                         {"uav 7", {"/nonexistent/skyweave-uav", "--id", "7"}, {}, ""}});
  try {
    supervisor.start();
    FAIL() << "start() did not throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("uav 7"), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  ASSERT_EQ(supervisor.pids().size(), 2u);
  for (pid_t pid : supervisor.pids()) EXPECT_TRUE(gone(pid)) << pid;
}

TEST(Supervisor, ProgramNotInPathThrows) {
  Supervisor supervisor({{"bs", {"skyweave-no-such-program"}, {}, ""}});
  EXPECT_THROW(supervisor.start(), std::runtime_error);
}

TEST(Supervisor, DestructorKillsARunningChild) {
  pid_t pid = 0;
  {
    Supervisor supervisor({{"env", {"/bin/sleep", "30"}, {}, ""}});
    supervisor.start();
    pid = supervisor.pids().at(0);
    ASSERT_EQ(::kill(pid, 0), 0);
  }
  EXPECT_TRUE(gone(pid));
}

TEST(Supervisor, LogFileReceivesStdoutStderrAndTheExtraEnvironment) {
  const fs::path dir = fresh_dir("sup");
  const fs::path log = dir / "uav1.log";
  std::ofstream(log) << "earlier run\n";
  Supervisor supervisor({{"uav 1",
                          {"/bin/sh", "-c", "echo out; echo err >&2; echo \"$SKYWEAVE_TEST_VAR\""},
                          {{"SKYWEAVE_TEST_VAR", "uav-one"}},
                          log.string()}});
  supervisor.start();
  ASSERT_TRUE(wait_until([&] { return !supervisor.poll() && supervisor.all_exited_ok(); }, 2s));
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "earlier run\nout\nerr\nuav-one\n");  // appended, both streams
  fs::remove_all(dir);
}

TEST(Supervisor, ChildrenDieWhenTheLauncherIsKilled) {
  // The orphaned grandchild is re-parented to us instead of init, so we can reap it and see how
  // it died (an unreaped zombie would still answer kill(pid, 0)).
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  int pid_pipe[2];
  ASSERT_EQ(::pipe(pid_pipe), 0);
  const pid_t launcher = ::fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    ::close(pid_pipe[0]);
    Supervisor supervisor({{"env", {"/bin/sleep", "30"}, {}, ""}});
    supervisor.start();
    const pid_t child = supervisor.pids().at(0);
    [[maybe_unused]] ssize_t n = ::write(pid_pipe[1], &child, sizeof child);
    ::raise(SIGKILL);  // no destructor runs: only PDEATHSIG can take the child down
  }
  ::close(pid_pipe[1]);
  pid_t child = 0;
  ASSERT_EQ(::read(pid_pipe[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  ::close(pid_pipe[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(launcher, &status, 0), launcher);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  const bool reaped =
      wait_until([&] { return ::waitpid(child, &status, WNOHANG) == child; }, 1000ms);
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
  ASSERT_TRUE(reaped) << "the child outlived its launcher";
  // SIGTERM, which the role programs turn into an orderly end (common/app/termination.h).
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
  EXPECT_TRUE(gone(child));
}

TEST(Supervisor, AChildThatEndsInOrderOnSigtermIsStoppedNotFailed) {
  // Like a role program: SIGTERM handled, then an exit of its own, status 1 here.
  Supervisor supervisor(
      {{"uav 1", {"/bin/sh", "-c", "trap 'sleep 0.1; exit 1' TERM; sleep 30 & wait"}, {}, ""}});
  supervisor.start();
  std::this_thread::sleep_for(50ms);  // let the shell install its trap
  supervisor.stop_all(2000ms);
  EXPECT_TRUE(gone(supervisor.pids().at(0)));
  EXPECT_TRUE(supervisor.failures().empty()) << supervisor.failures().front();
  EXPECT_FALSE(supervisor.poll());
}

TEST(SupervisorInterruptFlag, SigintSetsTheFlagInsteadOfKilling) {
  InterruptFlag flag;
  EXPECT_FALSE(flag.requested());
  EXPECT_THROW(InterruptFlag second, std::logic_error);  // the flag is process-wide
  ::raise(SIGINT);
  EXPECT_TRUE(flag.requested());
  EXPECT_EQ(flag.signal_number(), SIGINT);
}

TEST(SupervisorSignalName, NamesKnownSignals) {
  EXPECT_EQ(signal_name(SIGKILL), "SIGKILL");
  EXPECT_EQ(signal_name(SIGSEGV), "SIGSEGV");
}

// ---- shm cleanup ----

void touch(const fs::path& file, std::size_t size = 0) {
  std::ofstream(file) << std::string(size, '\0');
}

// A process that holds `how` (LOCK_EX / LOCK_SH) on `lock`, or maps `mapped`, until killed; the
// Fast DDS side of a segment, reduced to what the cleanup looks at.
pid_t hold(const fs::path& file, int how) {
  int ready[2];
  if (::pipe(ready) != 0) throw std::runtime_error("pipe");
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(file.c_str(), O_RDWR);
    bool ok = fd >= 0;
    if (ok && how == 0) {
      ok = ::mmap(nullptr, 4096, PROT_READ, MAP_SHARED, fd, 0) != MAP_FAILED;
      ::close(fd);  // only the mapping keeps it in use
    } else if (ok) {
      ok = ::flock(fd, how | LOCK_NB) == 0;
    }
    const char c = ok ? 'y' : 'n';
    [[maybe_unused]] ssize_t n = ::write(ready[1], &c, 1);
    ::pause();
    ::_exit(0);
  }
  ::close(ready[1]);
  char c = 'n';
  [[maybe_unused]] ssize_t n = ::read(ready[0], &c, 1);
  ::close(ready[0]);
  if (c != 'y') throw std::runtime_error("holder failed on " + file.string());
  return pid;
}

void kill_and_reap(pid_t pid) {
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

TEST(ShmCleanup, ListsOnlyFastDdsFiles) {
  const fs::path dir = fresh_dir("shm");
  for (const char* name :
       {"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_port7410",
        "sem.fastrtps_port7410_mutex", "other_file", "sem.other_mutex", "fastrtps_"}) {
    touch(dir / name);
  }
  EXPECT_EQ(list_fastdds_shm_segments(dir),
            (std::vector<std::string>{"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el",
                                      "fastrtps_port7410", "sem.fastrtps_port7410_mutex"}));
  fs::remove_all(dir);
}

TEST(ShmCleanup, RemovesASegmentWhoseLockHolderWasKilledAndKeepsLiveOnes) {
  const fs::path dir = fresh_dir("shm");
  for (const char* name :
       {"fastrtps_aaaaaaaaaaaaaaaa", "fastrtps_aaaaaaaaaaaaaaaa_el", "fastrtps_bbbbbbbbbbbbbbbb",
        "fastrtps_bbbbbbbbbbbbbbbb_el", "fastrtps_port7411", "fastrtps_port7411_sl",
        "sem.fastrtps_port7411_mutex"}) {
    touch(dir / name, 4096);
  }
  const pid_t crashed = hold(dir / "fastrtps_aaaaaaaaaaaaaaaa_el", LOCK_EX);
  const pid_t alive = hold(dir / "fastrtps_bbbbbbbbbbbbbbbb_el", LOCK_EX);
  const pid_t listener = hold(dir / "fastrtps_port7411_sl", LOCK_SH);
  kill_and_reap(crashed);  // kill -9: its flock is gone, its files are not

  EXPECT_EQ(remove_stale_fastdds_shm(dir), 2);  // the segment and its lock file
  EXPECT_EQ(list_fastdds_shm_segments(dir),
            (std::vector<std::string>{"fastrtps_bbbbbbbbbbbbbbbb", "fastrtps_bbbbbbbbbbbbbbbb_el",
                                      "fastrtps_port7411", "fastrtps_port7411_sl",
                                      "sem.fastrtps_port7411_mutex"}));
  kill_and_reap(alive);
  kill_and_reap(listener);
  EXPECT_EQ(remove_stale_fastdds_shm(dir), 5);  // port with its lock and semaphore too
  EXPECT_TRUE(list_fastdds_shm_segments(dir).empty());
  fs::remove_all(dir);
}

TEST(ShmCleanup, RemovesALocklessPortOnlyWhenNoProcessMapsIt) {
  // Every Fast DDS 2.9.1 exit leaves fastrtps_port7410 and its semaphore without a lock file.
  const fs::path dir = fresh_dir("shm");
  for (const char* name : {"fastrtps_port7410", "sem.fastrtps_port7410_mutex", "fastrtps_port7412",
                           "sem.fastrtps_port7412_mutex"}) {
    touch(dir / name, 4096);
  }
  const pid_t sender = hold(dir / "fastrtps_port7410", 0);
  EXPECT_EQ(remove_stale_fastdds_shm(dir), 2);
  EXPECT_EQ(list_fastdds_shm_segments(dir),
            (std::vector<std::string>{"fastrtps_port7410", "sem.fastrtps_port7410_mutex"}));
  kill_and_reap(sender);
  EXPECT_EQ(remove_stale_fastdds_shm(dir), 2);
  EXPECT_TRUE(list_fastdds_shm_segments(dir).empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skyweave
