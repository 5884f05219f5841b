#include "common/transport/dds/delayed_writer.h"

#include <utility>

namespace skyweave {

DelayedWriter::DelayedWriter(WriteFn write)
    : write_(std::move(write)), thread_([this] { run(); }) {}

DelayedWriter::~DelayedWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void DelayedWriter::schedule(SteadyClock::time_point due, Message m) {
  {
    std::lock_guard lock(mutex_);
    queue_.push(due, std::move(m));
  }
  changed_.notify_all();
}

void DelayedWriter::drain() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && writing_ == 0) || error_; });
}

void DelayedWriter::rethrow_error() {
  std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void DelayedWriter::run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    const auto due = queue_.next_due();
    if (!due) {
      changed_.wait(lock);
      continue;
    }
    if (changed_.wait_until(lock, *due) == std::cv_status::no_timeout) continue;
    auto ready = queue_.pop_due(SteadyClock::now());
    writing_ += static_cast<int>(ready.size());
    lock.unlock();
    std::exception_ptr error;
    try {
      for (const auto& m : ready) write_(m);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    writing_ -= static_cast<int>(ready.size());
    if (error && !error_) error_ = error;
    changed_.notify_all();
  }
}

}  // namespace skyweave
