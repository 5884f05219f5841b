// The in-process transport of `skyweave sim`: every role in one thread, messages delivered in
// publication order to the subscribed roles in the order they were added. Time is virtual: a
// message published with a delay is due that much later, and when nothing is due the clock jumps
// to the earliest role deadline; so realtime runs with emulated latency are deterministic too.
#pragma once

#include <array>
#include <cstdint>
#include <queue>
#include <vector>

#include "common/transport/port.h"

namespace skyweave {

class InProcessBus final : public Port {
 public:
  void add(Role& role) { roles_.push_back(&role); }

  // Starts every role and delivers until all are finished. Throws std::runtime_error naming the
  // waiting role when nothing is left to deliver and no deadline is pending (a lockstep stall).
  void run();

  void publish(const Message& m, const PublishOptions& options = {}) override;
  TimeNs now() const override { return now_; }

  // Messages published per topic (bytes exist only on a wire).
  const std::array<std::uint64_t, kTopicCount>& messages() const { return messages_; }

 private:
  struct Pending {
    TimeNs due;
    std::uint64_t seq;  // publication order breaks ties
    Message message;
  };
  struct Later {
    bool operator()(const Pending& a, const Pending& b) const {
      return a.due != b.due ? a.due > b.due : a.seq > b.seq;
    }
  };
  bool all_finished() const;
  void deliver(const Message& m);

  std::vector<Role*> roles_;
  std::priority_queue<Pending, std::vector<Pending>, Later> queue_;
  std::uint64_t seq_ = 0;
  TimeNs now_ = 0;
  std::array<std::uint64_t, kTopicCount> messages_{};
};

}  // namespace skyweave
