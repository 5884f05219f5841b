// Where the BS's training runs (docs/learning.md "Training beside the slots"): inline, in the
// event that handed over the report (`skyweave sim`, one thread), or on a thread of its own, so
// that in a swarm the BS forms the next slots while it trains (its formations and the reports it
// serves never wait for an update in progress).
//
// Either way the trainer sees the same reports in the same order and does the same work, so its
// outcomes (the policies of each sync point, the checkpoints, the rejections) are the same bits
// in the same order; only when they are ready differs. In lockstep the UAVs wait for exactly the
// policy version their sync point needs (learning.h), so a swarm that trains beside its slots ends
// identical to `skyweave sim`.
//
// Threads: submit(), take() and the accessors are for the role's thread alone; the training
// thread touches only the trainer and the two queues. `wake` (from the transport, port.h
// Role::set_wake) is called on the training thread when outcomes are ready.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bs_agent/trainer.h"
#include "common/io/config.h"
#include "common/transport/message.h"

namespace skyweave {

class TrainingWorker {
 public:
  // What one report led to, in the order the trainer produced it.
  struct Outcome {
    std::optional<std::string> rejected;   // the report was not kept (Trainer::accept)
    std::vector<msg::Policy> policies;     // a sync point: every UAV's weights
    std::vector<std::uint8_t> checkpoint;  // a checkpoint's training episode ended (non-empty)
    int train_episodes = 0;                // training episodes done after it
  };

  TrainingWorker(Trainer& trainer, const Config& config, std::string run_id);
  ~TrainingWorker();
  TrainingWorker(const TrainingWorker&) = delete;
  TrainingWorker& operator=(const TrainingWorker&) = delete;

  // From now on reports are trained on a thread of its own; `wake` announces outcomes (called
  // with the worker's lock held: it must not call back). An empty `wake` stops the announcing.
  void run_in_background(std::function<void()> wake);
  bool background() const { return thread_.joinable(); }

  // Hands over a report valid as a sample (validate.h). Inline, its outcomes are ready on return.
  void submit(const msg::Experience& e);
  // The outcomes ready so far, oldest first; rethrows what the training thread threw.
  std::vector<Outcome> take();
  // Whether take() would return something or rethrow (any thread: the transport asks
  // next_deadline()).
  bool has_outcomes() const;

  // Waits until every report submitted is trained on (their outcomes wait in take()).
  void drain();
  // Whether nothing is being trained or waits to be, and no outcome waits in take().
  bool settled() const;
  // The trainer, for the role's thread while settled() (start, snapshots, the end of the run).
  Trainer& trainer() { return trainer_; }
  const Trainer& trainer() const { return trainer_; }
  // The slot whose reports the trainer awaits (as of the last report trained on).
  SlotId next() const;
  // The trainer's state was replaced (a snapshot restored) while settled().
  void restored();

 private:
  // Trains on one report; the outcomes go to `out`. Only one thread at a time.
  void train(const msg::Experience& e, std::vector<Outcome>& out);
  void loop();
  // With mutex_ held: what one report led to, and where the trainer stands after it.
  void keep(std::vector<Outcome>& out);

  Trainer& trainer_;
  const Config& config_;
  std::string run_id_;

  mutable std::mutex mutex_;  // the queues, busy_, next_, error_
  std::condition_variable submitted_;
  std::condition_variable trained_;
  std::deque<msg::Experience> reports_;
  std::vector<Outcome> outcomes_;
  bool busy_ = false;  // the training thread holds a report it took
  bool stop_ = false;
  SlotId next_{};
  std::exception_ptr error_;
  std::function<void()> wake_;
  std::thread thread_;
};

}  // namespace skyweave
