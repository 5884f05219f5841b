// Writes held-back samples when they are due, on a thread of its own so that emulated latency
// stays accurate while the role's thread is busy (a BO step or a training step can take longer
// than the delay). The write function must be thread-safe (DataWriter::write is).
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "common/transport/dds/delay_queue.h"

namespace skyweave {

class DelayedWriter {
 public:
  using WriteFn = std::function<void(const Message&)>;
  explicit DelayedWriter(WriteFn write);
  // Drops what is still pending (only reached that way on errors; drain() first otherwise).
  ~DelayedWriter();
  DelayedWriter(const DelayedWriter&) = delete;
  DelayedWriter& operator=(const DelayedWriter&) = delete;

  void schedule(SteadyClock::time_point due, Message m);
  // Blocks until every scheduled sample has been written (each at its due time).
  void drain();
  // Rethrows, on the caller's thread, the first error a delayed write raised.
  void rethrow_error();

 private:
  void run();

  WriteFn write_;
  std::mutex mutex_;
  std::condition_variable changed_;
  DelayQueue queue_;
  int writing_ = 0;  // samples popped but not yet written, so drain() does not return early
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts after everything it uses exists
};

}  // namespace skyweave
