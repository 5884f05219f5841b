// A fixed set of threads that runs the tasks of one job at a time: the parallel part of the
// MADDPG update (maddpg.h, learn.threads). The pool has `threads - 1` helper threads; the
// calling thread is worker 0 and takes tasks too, so a pool of 1 runs everything inline.
//
// Why a pool and not a std::jthread per update: starting and joining a thread costs 38 us here
// against 0.5 us for a round of the pool (bench/learn_bench.cc BM_JthreadSpawnJoin,
// BM_WorkerPoolRun), and an update at N = 3 on 2 threads takes 0.5 ms. Idle helpers spin briefly
// after a job (updates come back to back in training) and then sleep on a futex
// (std::atomic::wait), so an idle pool costs no CPU.
//
// Tasks are claimed in increasing index order and a claimed task is run at once by the thread
// that claimed it, so a task may wait (wait_until) for a task of lower index: it is already
// running or done. Copying a pool makes a fresh pool of the same size (threads are not shared).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

namespace skyweave::learn {

class WorkerPool {
 public:
  explicit WorkerPool(int threads = 1);
  ~WorkerPool();
  WorkerPool(const WorkerPool& other) : WorkerPool(other.threads()) {}
  WorkerPool& operator=(const WorkerPool& other);
  WorkerPool(WorkerPool&& other) noexcept;
  WorkerPool& operator=(WorkerPool&& other) noexcept;

  int threads() const { return threads_; }

  // Calls task(t, worker) once for every t in [0, count), spread over the workers; `worker` in
  // [0, threads()) names the thread running it (0 = the caller), so that a task can use that
  // worker's own scratch. Returns when every task has finished; rethrows the first exception a
  // task threw (the other tasks still run). Not reentrant: one job at a time.
  template <typename Task>
  void run(int count, Task& task) {
    run_erased(count, &call<Task>, &task);
  }

 private:
  struct State;
  using Erased = void (*)(void* task, int index, int worker);
  template <typename Task>
  static void call(void* task, int index, int worker) {
    (*static_cast<Task*>(task))(index, worker);
  }
  void run_erased(int count, Erased fn, void* task);

  int threads_ = 1;
  std::unique_ptr<State> state_;  // null for a pool of 1
};

// Blocks until flag == value: spins for a few microseconds, then sleeps on the futex. The
// writer must call flag.notify_all() after storing.
void wait_until(const std::atomic<std::uint32_t>& flag, std::uint32_t value);

}  // namespace skyweave::learn
