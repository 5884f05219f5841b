#include "common/transport/dds/thread_id_cache.h"

#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdarg>

namespace {

using SyscallFn = long (*)(long, ...);

// The C library's syscall(), looked up on first use: a static initializer might run too late (a
// library's constructor may make a system call first), and a function-local static would take a
// guard whose contention path is itself a syscall(SYS_futex).
std::atomic<SyscallFn> g_next{nullptr};
std::atomic<std::uint64_t> g_kernel_calls{0};
thread_local long t_tid = 0;

SyscallFn next_syscall() {
  SyscallFn next = g_next.load(std::memory_order_acquire);
  if (next == nullptr) {
    next = reinterpret_cast<SyscallFn>(::dlsym(RTLD_NEXT, "syscall"));
    g_next.store(next, std::memory_order_release);
  }
  return next;
}

// The child of a fork is a new thread of a new process: its id is not its parent's.
void forget_tid_in_child() { t_tid = 0; }
[[maybe_unused]] const int g_at_fork = ::pthread_atfork(nullptr, nullptr, forget_tid_in_child);

}  // namespace

// The C library's declaration (unistd.h) gives it C linkage. Six arguments are read whatever the
// call passed, as the C library's own generic wrapper does: a system call takes at most six and
// ignores those its number does not use.
long syscall(long number, ...) noexcept {
  va_list args;
  va_start(args, number);
  long a[6];
  for (long& x : a) x = va_arg(args, long);
  va_end(args);
  if (number == SYS_gettid) {
    if (t_tid == 0) {
      t_tid = next_syscall()(SYS_gettid);
      g_kernel_calls.fetch_add(1, std::memory_order_relaxed);
    }
    return t_tid;
  }
  return next_syscall()(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}

namespace skyweave::dds {

bool thread_ids_cached() {
  return reinterpret_cast<void*>(::dlsym(RTLD_DEFAULT, "syscall")) ==
         reinterpret_cast<void*>(&::syscall);
}

std::uint64_t thread_id_kernel_calls() { return g_kernel_calls.load(std::memory_order_relaxed); }

}  // namespace skyweave::dds
