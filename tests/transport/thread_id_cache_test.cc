// The program's syscall() answers SYS_gettid from a per-thread cache (thread_id_cache.h): the id
// must be the kernel's, checked against /proc/thread-self, in every thread and in a forked child;
// the kernel is asked once per thread; every other system call passes through unchanged.
#include "common/transport/dds/thread_id_cache.h"

#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <thread>

namespace skyweave::dds {
namespace {

// The calling thread's id as the kernel names its /proc entry: /proc/thread-self -> PID/task/TID.
long tid_from_proc() {
  return std::stol(std::filesystem::read_symlink("/proc/thread-self").filename().string());
}

TEST(ThreadIdCache, ThisProgramsSyscallIsTheCachingOne) { EXPECT_TRUE(thread_ids_cached()); }

TEST(ThreadIdCache, EachThreadGetsItsOwnIdAndAsksTheKernelOnce) {
  const long main_tid = ::syscall(SYS_gettid);
  EXPECT_EQ(main_tid, tid_from_proc());
  long worker_tid = 0, worker_proc = 0, again = 0;
  std::uint64_t asked = 0;
  std::thread worker([&] {
    const std::uint64_t before = thread_id_kernel_calls();
    worker_tid = ::syscall(SYS_gettid);
    for (int k = 0; k < 1000; ++k) again = ::syscall(SYS_gettid);
    asked = thread_id_kernel_calls() - before;
    worker_proc = tid_from_proc();
  });
  worker.join();
  EXPECT_EQ(worker_tid, worker_proc);
  EXPECT_EQ(again, worker_tid);
  EXPECT_NE(worker_tid, main_tid);
  EXPECT_EQ(asked, 1u) << "1001 calls in a new thread";
  EXPECT_EQ(::syscall(SYS_gettid), main_tid);
}

TEST(ThreadIdCache, AForkedChildHasItsOwnId) {
  const long parent_tid = ::syscall(SYS_gettid);  // cached in this thread before the fork
  const pid_t pid = ::fork();
  if (pid == 0) {
    // A single-threaded child's only thread has the process's id.
    ::_exit(::syscall(SYS_gettid) == ::getpid() && ::syscall(SYS_gettid) != parent_tid ? 0 : 1);
  }
  int status = -1;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

TEST(ThreadIdCache, OtherCallsPassThroughWithTheirErrors) {
  EXPECT_EQ(::syscall(SYS_getpid), ::getpid());
  errno = 0;
  EXPECT_EQ(::syscall(SYS_close, -1), -1);
  EXPECT_EQ(errno, EBADF);
  // Arguments reach the kernel: read(2) through syscall().
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ASSERT_EQ(::write(fds[1], "sky", 3), 3);
  char got[4] = {};
  EXPECT_EQ(::syscall(SYS_read, fds[0], got, 3), 3);
  EXPECT_EQ(std::string(got), "sky");
  ::close(fds[0]);
  ::close(fds[1]);
}

}  // namespace
}  // namespace skyweave::dds
