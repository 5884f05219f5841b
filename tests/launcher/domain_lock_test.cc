// The launcher's hold on a DDS domain: one holder at a time, free again once the holder is gone.
// Domain 230 is beyond the launcher's own picks (1..200), so no swarm of the suite contends.
#include "launcher/domain_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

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

}  // namespace
}  // namespace skyweave
