#include "bs_agent/training_worker.h"

#include <utility>

namespace skyweave {

TrainingWorker::TrainingWorker(Trainer& trainer, const Config& config, std::string run_id)
    : trainer_(trainer), config_(config), run_id_(std::move(run_id)), next_(trainer.next()) {}

TrainingWorker::~TrainingWorker() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  submitted_.notify_one();
  thread_.join();
}

void TrainingWorker::run_in_background(std::function<void()> wake) {
  std::lock_guard lock(mutex_);
  wake_ = std::move(wake);
  if (!wake_ || thread_.joinable()) return;
  next_ = trainer_.next();
  thread_ = std::thread([this] { loop(); });
}

void TrainingWorker::submit(const msg::Experience& e) {
  if (!thread_.joinable()) {
    std::vector<Outcome> out;
    train(e, out);
    std::lock_guard lock(mutex_);
    keep(out);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    reports_.push_back(e);
  }
  submitted_.notify_one();
}

std::vector<TrainingWorker::Outcome> TrainingWorker::take() {
  std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  std::vector<Outcome> out;
  out.swap(outcomes_);
  return out;
}

void TrainingWorker::drain() {
  std::unique_lock lock(mutex_);
  trained_.wait(lock, [this] { return (reports_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void TrainingWorker::keep(std::vector<Outcome>& out) {
  next_ = trainer_.next();
  for (Outcome& o : out) outcomes_.push_back(std::move(o));
}

bool TrainingWorker::has_outcomes() const {
  std::lock_guard lock(mutex_);
  return !outcomes_.empty() || error_;
}

bool TrainingWorker::settled() const {
  std::lock_guard lock(mutex_);
  return reports_.empty() && !busy_ && outcomes_.empty();
}

SlotId TrainingWorker::next() const {
  std::lock_guard lock(mutex_);
  return next_;
}

void TrainingWorker::restored() {
  std::lock_guard lock(mutex_);
  next_ = trainer_.next();
}

void TrainingWorker::train(const msg::Experience& e, std::vector<Outcome>& out) {
  if (auto why = trainer_.accept(e)) {
    Outcome o;
    o.rejected = std::move(why);
    o.train_episodes = trainer_.train_episodes();
    out.push_back(std::move(o));
    return;
  }
  while (trainer_.ready()) {
    const Trainer::Step step = trainer_.step();
    Outcome o;
    if (step.sync) {
      for (int i = 1; i <= config_.scenario.uavs.count; ++i) {
        o.policies.push_back(trainer_.policy(i, run_id_));
      }
    }
    const int every = config_.learn.checkpoint_every;
    if (step.episode_end && every > 0 && trainer_.train_episodes() % every == 0) {
      o.checkpoint = trainer_.checkpoint();
    }
    o.train_episodes = trainer_.train_episodes();
    if (step.sync || !o.checkpoint.empty()) out.push_back(std::move(o));
  }
}

void TrainingWorker::loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    submitted_.wait(lock, [this] { return stop_ || !reports_.empty(); });
    if (stop_) return;
    const msg::Experience e = std::move(reports_.front());
    reports_.pop_front();
    busy_ = true;
    lock.unlock();
    std::vector<Outcome> out;
    std::exception_ptr error;
    try {
      train(e, out);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    // Announced once, by the report that led to them: the role's thread takes them all at once.
    const bool announce = !out.empty() || error;
    keep(out);
    if (error) error_ = error;
    trained_.notify_all();
    // Under the lock: the transport takes `wake` back (an empty one) before it goes away.
    if (announce && wake_) wake_();
    if (error_) return;
  }
}

}  // namespace skyweave
