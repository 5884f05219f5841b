// The worker pool (worker_pool.h). One job at a time, published through two atomics:
//   ticket     = count << 32 | next index; a worker claims task `next` with one fetch_add, and
//                a claim past count (a late or idle worker) is simply void;
//   generation = bumped per job, the futex the idle helpers sleep on.
// The caller writes the job (function, argument), resets `done`, stores the ticket (release) and
// bumps the generation; it returns once done == count. A job's fields are therefore only
// rewritten when no task of the previous job can still be running.
#include "common/learn/worker_pool.h"

#include <chrono>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace skyweave::learn {
namespace {

using Clock = std::chrono::steady_clock;

// How long a thread spins before it sleeps. Between two updates of a training loop the helpers
// spin through the caller's serial part and the loop's own work, so that the next job does not
// pay a futex wake-up (some 10-50 us on this VM); a dependency wait is at most one task long.
constexpr std::chrono::microseconds kIdleSpin{200};
constexpr std::chrono::microseconds kDependencySpin{50};

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins until pred() or the budget is spent; true if pred() held.
template <typename Pred>
bool spin(Pred pred, std::chrono::microseconds budget) {
  const auto deadline = Clock::now() + budget;
  while (true) {
    for (int k = 0; k < 64; ++k) {
      if (pred()) return true;
      cpu_relax();
    }
    if (Clock::now() > deadline) return false;
  }
}

}  // namespace

struct WorkerPool::State {
  std::atomic<std::uint64_t> ticket{0};
  std::atomic<std::uint32_t> generation{0};
  std::atomic<std::uint32_t> done{0};
  std::atomic<bool> stop{false};
  Erased fn = nullptr;
  void* task = nullptr;
  std::mutex error_mutex;
  std::exception_ptr error;
  std::vector<std::thread> helpers;

  // Runs tasks of the current job until none is left to claim.
  void work(int worker) {
    while (true) {
      const std::uint64_t t = ticket.fetch_add(1, std::memory_order_acq_rel);
      const auto index = static_cast<std::uint32_t>(t);
      const auto count = static_cast<std::uint32_t>(t >> 32);
      if (index >= count) return;
      try {
        fn(task, static_cast<int>(index), worker);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
      if (done.fetch_add(1, std::memory_order_acq_rel) + 1 == count) done.notify_all();
    }
  }

  void helper_loop(int worker) {
    while (true) {
      // Read before claiming: a job published after this load wakes the wait below.
      const std::uint32_t seen = generation.load(std::memory_order_acquire);
      if (stop.load(std::memory_order_acquire)) return;
      work(worker);
      if (!spin([&] { return generation.load(std::memory_order_acquire) != seen; }, kIdleSpin)) {
        generation.wait(seen, std::memory_order_acquire);
      }
    }
  }
};

WorkerPool::WorkerPool(int threads) : threads_(threads) {
  if (threads < 1) {
    throw std::invalid_argument("WorkerPool: threads must be >= 1, got " + std::to_string(threads));
  }
  if (threads == 1) return;
  state_ = std::make_unique<State>();
  state_->helpers.reserve(threads - 1);
  for (int w = 1; w < threads; ++w) {
    state_->helpers.emplace_back([s = state_.get(), w] { s->helper_loop(w); });
  }
}

WorkerPool::~WorkerPool() {
  if (!state_) return;
  state_->stop.store(true, std::memory_order_release);
  state_->generation.fetch_add(1, std::memory_order_acq_rel);
  state_->generation.notify_all();
  for (std::thread& t : state_->helpers) t.join();
}

WorkerPool& WorkerPool::operator=(const WorkerPool& other) {
  if (this != &other && threads_ != other.threads_) *this = WorkerPool(other.threads_);
  return *this;
}

WorkerPool::WorkerPool(WorkerPool&& other) noexcept
    : threads_(other.threads_), state_(std::move(other.state_)) {
  other.threads_ = 1;
}

WorkerPool& WorkerPool::operator=(WorkerPool&& other) noexcept {
  if (this != &other) {
    WorkerPool old(std::move(*this));  // joins this pool's helpers on return
    threads_ = other.threads_;
    state_ = std::move(other.state_);
    other.threads_ = 1;
  }
  return *this;
}

void WorkerPool::run_erased(int count, Erased fn, void* task) {
  if (count <= 0) return;
  if (!state_) {
    for (int t = 0; t < count; ++t) fn(task, t, 0);
    return;
  }
  State& s = *state_;
  s.fn = fn;
  s.task = task;
  s.error = nullptr;
  s.done.store(0, std::memory_order_relaxed);
  s.ticket.store(std::uint64_t(count) << 32, std::memory_order_release);
  s.generation.fetch_add(1, std::memory_order_acq_rel);
  s.generation.notify_all();
  s.work(0);
  const auto all = static_cast<std::uint32_t>(count);
  wait_until(s.done, all);
  if (s.error) std::rethrow_exception(s.error);
}

void wait_until(const std::atomic<std::uint32_t>& flag, std::uint32_t value) {
  if (spin([&] { return flag.load(std::memory_order_acquire) == value; }, kDependencySpin)) return;
  for (std::uint32_t v = flag.load(std::memory_order_acquire); v != value;
       v = flag.load(std::memory_order_acquire)) {
    flag.wait(v, std::memory_order_acquire);
  }
}

}  // namespace skyweave::learn
