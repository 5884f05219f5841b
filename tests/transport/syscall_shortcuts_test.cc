// The program's syscall() and setsockopt() (syscall_shortcuts.h): a thread id must be the
// kernel's, checked against /proc/thread-self, in every thread and in a forked child, and the
// kernel is asked once per thread; a send timeout the kernel refuses (checked against the kernel
// itself, through syscall(SYS_setsockopt)) is refused the same way without it; every other call
// passes through unchanged.
#include "common/transport/dds/syscall_shortcuts.h"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/time.h>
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

TEST(SyscallShortcuts, ThisProgramsDefinitionsAreThese) { EXPECT_TRUE(syscall_shortcuts_in_use()); }

TEST(SyscallShortcuts, EachThreadGetsItsOwnIdAndAsksTheKernelOnce) {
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

TEST(SyscallShortcuts, AForkedChildHasItsOwnId) {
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

TEST(SyscallShortcuts, OtherCallsPassThroughWithTheirErrors) {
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

// What the kernel answers, and what this program's setsockopt() answers, with their errno.
std::pair<long, int> kernel_sets(int fd, const timeval& t) {
  errno = 0;
  const long r = ::syscall(SYS_setsockopt, fd, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
  return {r, r == 0 ? 0 : errno};
}
std::pair<long, int> shortcut_sets(int fd, const timeval& t) {
  errno = 0;
  const long r = ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
  return {r, r == 0 ? 0 : errno};
}

TEST(SyscallShortcuts, ASendTimeoutTheKernelRefusesIsRefusedTheSameWithoutIt) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  // Fast DDS's form: tv_sec 0, all of it in microseconds (5 s, the writers' max_blocking_time).
  for (const timeval t : {timeval{0, 5000000}, timeval{0, 1000000}, timeval{0, -1}}) {
    const std::uint64_t before = send_timeouts_refused();
    EXPECT_EQ(shortcut_sets(fd, t), kernel_sets(fd, t)) << t.tv_usec << " us";
    EXPECT_EQ(shortcut_sets(fd, t), (std::pair<long, int>{-1, EDOM})) << t.tv_usec << " us";
    EXPECT_EQ(send_timeouts_refused() - before, 2u) << t.tv_usec << " us";
  }
  // One the kernel takes reaches it: the socket then reports it.
  const std::uint64_t before = send_timeouts_refused();
  EXPECT_EQ(shortcut_sets(fd, timeval{0, 500000}), (std::pair<long, int>{0, 0}));
  EXPECT_EQ(send_timeouts_refused(), before);
  timeval got{};
  socklen_t length = sizeof got;
  ASSERT_EQ(::getsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &got, &length), 0);
  EXPECT_EQ(got.tv_sec, 0);
  EXPECT_EQ(got.tv_usec, 500000);  // kept in jiffies: half a second is whole ones
  // Other options and a bad descriptor are the kernel's.
  const int reuse = 1;
  EXPECT_EQ(::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &reuse, sizeof reuse), 0);
  errno = 0;
  EXPECT_EQ(::setsockopt(-1, SOL_SOCKET, SO_SNDTIMEO, &got, sizeof got), -1);
  EXPECT_EQ(errno, EBADF);
  ::close(fd);
}

}  // namespace
}  // namespace skyweave::dds
