// The launcher's hold on a DDS domain: one holder at a time, free again once the holder and the
// children it shared the lock with are gone.
// Domain 230 is beyond the launcher's own picks (1..200), so no swarm of the suite contends.
#include "launcher/domain_lock.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

namespace skyweave {
namespace {

TEST(DomainLock, OneHolderAtATimeAndFreeAgainAfterIt) {
  {
    auto first = DomainLock::try_take(230);
    ASSERT_TRUE(first.has_value());
    EXPECT_FALSE(DomainLock::try_take(230).has_value());
    EXPECT_TRUE(DomainLock::try_take(231).has_value());  // another domain is another lock
  }
  EXPECT_TRUE(DomainLock::try_take(230).has_value());
}

TEST(DomainLock, AnotherProcessCannotTakeAHeldDomain) {
  auto held = DomainLock::try_take(232);
  ASSERT_TRUE(held.has_value());
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(DomainLock::try_take(232).has_value() ? 1 : 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);  // the child found it held
}

TEST(DomainLock, AChildItIsSharedWithHoldsItAfterTheHolderIsGone) {
  // The orphan is handed to us when its parent ends, so that we can reap it.
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  int report[2];
  ASSERT_EQ(::pipe(report), 0);
  const pid_t holder = fork();
  ASSERT_GE(holder, 0);
  if (holder == 0) {
    // The launcher: takes the domain, starts a child through exec, and is gone.
    auto lock = DomainLock::try_take(233);
    if (!lock) _exit(2);
    lock->share_with_children();
    if (fork() == 0) {
      ::dup2(report[1], STDOUT_FILENO);
      execl("/bin/sh", "sh", "-c", "echo $$; exec sleep 30", static_cast<char*>(nullptr));
      _exit(127);
    }
    _exit(0);
  }
  ::close(report[1]);
  int status = 0;
  ASSERT_EQ(waitpid(holder, &status, 0), holder);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  char text[32] = {};
  ASSERT_GT(::read(report[0], text, sizeof text - 1), 0);
  ::close(report[0]);
  const pid_t child = std::atoi(text);  // sh's pid, which sleep keeps through exec
  ASSERT_GT(child, 0);
  EXPECT_FALSE(DomainLock::try_take(233).has_value());  // the holder is gone, its child holds it
  ::kill(child, SIGKILL);
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
  EXPECT_TRUE(DomainLock::try_take(233).has_value());
}

}  // namespace
}  // namespace skyweave
