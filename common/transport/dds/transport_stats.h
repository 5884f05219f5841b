// What a process moved over Fast DDS, per topic (docs/protocol.md, "latency and overhead are
// first-class outputs"), as the adapter counts it. Roles see the written part through
// Port::traffic (common/transport/traffic.h) for their FINAL metrics.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "common/transport/message.h"

namespace skyweave {

struct TopicTraffic {
  std::uint64_t messages_written = 0;
  std::uint64_t bytes_written = 0;  // serialized CDR size, encapsulation included
  std::uint64_t samples_taken = 0;  // every valid sample read, wrong run_id and ready included
  // Samples of participants that may not write them (writer_binding.h), not in samples_taken;
  // set when the run ends.
  std::uint64_t foreign_samples = 0;
  // What the readers received from the participants that may write it (every sample admitted,
  // also one the role then declines), and its serialized CDR size: counted on Fast DDS's
  // listener threads, hence atomic.
  std::atomic<std::uint64_t> messages_received{0};
  std::atomic<std::uint64_t> bytes_received{0};
};

// Written only by the thread that runs the role at the time (Role::on_message and publish run
// under the dispatcher's lock, dispatcher.h), so a role may read it from its callbacks without
// locking; the received counts excepted (atomic).
struct TransportStats {
  std::array<TopicTraffic, kTopicCount> topics{};

  TopicTraffic& operator[](Topic t) { return topics[static_cast<int>(t)]; }
  const TopicTraffic& operator[](Topic t) const { return topics[static_cast<int>(t)]; }
};

}  // namespace skyweave
