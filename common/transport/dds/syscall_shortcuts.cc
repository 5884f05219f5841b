#include "common/transport/dds/syscall_shortcuts.h"

#include <dlfcn.h>
#include <pthread.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdarg>

namespace {

using SyscallFn = long (*)(long, ...);
using SetsockoptFn = int (*)(int, int, int, const void*, socklen_t);

// The C library's functions, looked up on first use: a static initializer might run too late (a
// library's constructor may make a system call first), and a function-local static would take a
// guard whose contention path is itself a syscall(SYS_futex). Two threads that race here store
// the same pointer.
template <typename Fn>
Fn next_definition(std::atomic<Fn>& cached, const char* name) {
  Fn next = cached.load(std::memory_order_acquire);
  if (next == nullptr) {
    next = reinterpret_cast<Fn>(::dlsym(RTLD_NEXT, name));
    cached.store(next, std::memory_order_release);
  }
  return next;
}

std::atomic<SyscallFn> g_syscall{nullptr};
std::atomic<SetsockoptFn> g_setsockopt{nullptr};
std::atomic<std::uint64_t> g_tid_kernel_calls{0};
std::atomic<std::uint64_t> g_timeouts_refused{0};
thread_local long t_tid = 0;

// The child of a fork is a new thread of a new process: its id is not its parent's.
void forget_tid_in_child() { t_tid = 0; }
[[maybe_unused]] const int g_at_fork = ::pthread_atfork(nullptr, nullptr, forget_tid_in_child);

}  // namespace

// The C library's declarations (unistd.h, sys/socket.h) give both C linkage.

// Six arguments are read whatever the call passed, as the C library's own generic wrapper does: a
// system call takes at most six and ignores those its number does not use. Reading those not
// passed reads the caller's stack where AddressSanitizer sees a redzone (a call with fewer than
// six on x86-64 passes the sixth nowhere): that read is meant, so it is not instrumented.
__attribute__((no_sanitize("address"))) long syscall(long number, ...) noexcept {
  va_list args;
  va_start(args, number);
  long a[6];
  for (long& x : a) x = va_arg(args, long);
  va_end(args);
  if (number == SYS_gettid) {
    if (t_tid == 0) {
      t_tid = next_definition(g_syscall, "syscall")(SYS_gettid);
      g_tid_kernel_calls.fetch_add(1, std::memory_order_relaxed);
    }
    return t_tid;
  }
  return next_definition(g_syscall, "syscall")(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}

int setsockopt(int fd, int level, int name, const void* value, socklen_t length) noexcept {
  // The kernel's own check of a timeout (net/core/sock.c). It would first refuse a descriptor
  // that is not an open socket (EBADF, ENOTSOCK); Fast DDS passes only its own sockets.
  if (level == SOL_SOCKET && name == SO_SNDTIMEO && value != nullptr && length == sizeof(timeval)) {
    const auto* timeout = static_cast<const timeval*>(value);
    if (timeout->tv_usec < 0 || timeout->tv_usec >= 1000000) {
      g_timeouts_refused.fetch_add(1, std::memory_order_relaxed);
      errno = EDOM;
      return -1;
    }
  }
  return next_definition(g_setsockopt, "setsockopt")(fd, level, name, value, length);
}

namespace skyweave::dds {

bool syscall_shortcuts_in_use() {
  return ::dlsym(RTLD_DEFAULT, "syscall") == reinterpret_cast<void*>(&::syscall) &&
         ::dlsym(RTLD_DEFAULT, "setsockopt") == reinterpret_cast<void*>(&::setsockopt);
}

std::uint64_t thread_id_kernel_calls() {
  return g_tid_kernel_calls.load(std::memory_order_relaxed);
}

std::uint64_t send_timeouts_refused() { return g_timeouts_refused.load(std::memory_order_relaxed); }

}  // namespace skyweave::dds
