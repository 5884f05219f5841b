// How a role program ends on SIGTERM, in forked processes: the signal only sets the flag, end()
// dies of it, a second SIGINT kills at once and a process that hangs dies of SIGALRM.
#include "common/app/termination.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace skyweave {
namespace {

using namespace std::chrono_literals;

// Runs `body` in a child process and returns its wait status and how long it lived.
template <typename Body>
std::pair<int, std::chrono::duration<double>> in_child(Body body) {
  const auto begin = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {status, std::chrono::steady_clock::now() - begin};
}

bool died_of(int status, int sig) { return WIFSIGNALED(status) && WTERMSIG(status) == sig; }

TEST(TerminationSignal, ASignalSetsTheFlagAndEndDiesOfIt) {
  const auto [status, lived] = in_child([] {
    TerminationSignal termination;
    if (termination.requested() || termination.stop_reason()) ::_exit(3);
    ::raise(SIGTERM);  // handled: the process goes on
    if (!termination.requested() || termination.signal_number() != SIGTERM) ::_exit(4);
    if (termination.stop_reason() != "stopped by SIGTERM") ::_exit(5);
    // No process of this run id exists to wait for; the files to clean are a test's own.
    termination.end("uav 1", "termination-test-no-such-run", ::testing::TempDir());
  });
  EXPECT_TRUE(died_of(status, SIGTERM)) << "status " << status;
  EXPECT_LT(lived, 2s);
}

TEST(TerminationSignal, MoreSigtermsAreTheSameRequest) {
  // A multi-threaded launcher that dies sends PR_SET_PDEATHSIG once per thread.
  const auto [status, lived] = in_child([] {
    TerminationSignal termination;
    for (int k = 0; k < 4; ++k) ::raise(SIGTERM);
    ::_exit(termination.signal_number() == SIGTERM ? 7 : 8);
  });
  ASSERT_TRUE(WIFEXITED(status)) << "status " << status;
  EXPECT_EQ(WEXITSTATUS(status), 7);
}

TEST(TerminationSignal, ASecondSigintKillsAtOnce) {
  const auto [status, lived] = in_child([] {
    TerminationSignal termination;
    ::raise(SIGINT);
    ::raise(SIGINT);
    ::_exit(6);
  });
  EXPECT_TRUE(died_of(status, SIGINT)) << "status " << status;
  EXPECT_LT(lived, 1s);
}

TEST(TerminationSignal, AProcessThatHangsAfterTheSignalDiesOfSigalrm) {
  int err[2];
  ASSERT_EQ(::pipe(err), 0);
  const auto [status, lived] = in_child([&] {
    ::dup2(err[1], STDERR_FILENO);
    TerminationSignal termination(std::chrono::seconds(1), "uav 7");
    ::raise(SIGTERM);
    for (;;) std::this_thread::sleep_for(10ms);  // never gets to end()
  });
  ::close(err[1]);
  std::string said;
  char buffer[256];
  for (ssize_t n; (n = ::read(err[0], buffer, sizeof buffer)) > 0;) said.append(buffer, n);
  ::close(err[0]);
  EXPECT_TRUE(died_of(status, SIGALRM)) << "status " << status;
  EXPECT_GE(lived, 900ms);
  EXPECT_LT(lived, 3s);
  // Its last words name it and say why it died.
  EXPECT_EQ(said,
            "uav 7: still running 1 s after the signal to stop: it hung; killed by SIGALRM\n");
}

TEST(TerminationSignal, OneAtATime) {
  TerminationSignal termination;
  EXPECT_THROW(TerminationSignal second, std::logic_error);
}

}  // namespace
}  // namespace skyweave
