// Debian's Fast DDS 2.9.1 is built with its assertions on, and on Linux those assertions ask the
// kernel for the calling thread's id: WriterProxy checks that the thread holding its reader's
// mutex is the caller, some four to five times for every sample a reader receives, each time
// with syscall(SYS_gettid). On a 2-core VM that was a fifth of a swarm's CPU (bench swarm
// N = 8: 1165-1212 us of CPU a slot with it, 909-954 without; docs/performance.md).
//
// thread_id_cache.cc therefore defines syscall() for every program that links the DDS adapter:
// SYS_gettid is answered from a per-thread cache, filled by the first call of each thread (and
// emptied in the child of a fork), and every other call goes to the C library's syscall(). The
// ids are the kernel's, so the assertions check what they checked before. Being an object of a
// static library, the definition is linked only into a program that uses something of it: the
// adapter's participant set-up asks thread_ids_cached(), which keeps it there.
#pragma once

#include <cstdint>

namespace skyweave::dds {

// Whether this program's syscall() is the caching one: true wherever this file is linked, unless
// another definition (a preloaded library's) takes precedence.
bool thread_ids_cached();

// How many times this process asked the kernel for a thread id through syscall() (one per thread,
// and per thread after a fork), for the tests.
std::uint64_t thread_id_kernel_calls();

}  // namespace skyweave::dds
