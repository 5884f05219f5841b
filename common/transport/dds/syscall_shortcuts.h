// Two system calls that Debian's Fast DDS 2.9.1 makes for every sample, answered here without the
// kernel, with the answers the kernel would give. On a 2-core VM, where a system call also costs
// the hypervisor's interrupt enabling on its way back, the two were a quarter of a swarm's CPU
// (docs/performance.md "What made it faster", items 9 and 10).
//
// - syscall(SYS_gettid): Debian builds Fast DDS with its assertions on, and WriterProxy checks
//   that the thread holding its reader's mutex is the caller some four to five times for every
//   sample a reader receives, asking the kernel for the caller's id each time. The answer comes
//   from a per-thread cache, filled by each thread's first call (and emptied in the child of a
//   fork); the ids are the kernel's, so the assertions check what they checked before.
// - setsockopt(SOL_SOCKET, SO_SNDTIMEO): before each UDP datagram Fast DDS sets the socket's send
//   timeout to the time left until the write's max_blocking_time, seconds in microseconds
//   (tv_sec 0), which the kernel refuses with EDOM whenever it is a second or more, as it is for
//   every write of ours (a 5 s max_blocking_time). Such a value gets that refusal here; one the
//   kernel would take goes to it.
//
// Every other call goes to the C library. The definitions live in syscall_shortcuts.cc, an
// object of a static library, so they are linked only into a program that uses something of it:
// the adapter's participant set-up calls syscall_shortcuts_in_use(), which keeps them there.
#pragma once

#include <cstdint>

namespace skyweave::dds {

// Whether this program's syscall() and setsockopt() are these: true wherever this file is linked,
// unless a preloaded library's definitions take precedence.
bool syscall_shortcuts_in_use();

// How many times this process asked the kernel for a thread id through syscall() (once per
// thread, and per thread after a fork).
std::uint64_t thread_id_kernel_calls();

// How many SO_SNDTIMEO settings were refused here, without the kernel.
std::uint64_t send_timeouts_refused();

}  // namespace skyweave::dds
