// What a process's transport measured of the run so far, as its port reports it
// (Port::traffic): per topic the samples written and their bytes, the one-way latencies of the
// samples read, and the CPU spent since the run went live. The role puts them into its FINAL
// metrics (summary.json "topics", "hop_latency_us", "cpu_us_per_slot"): only the adapter sees
// the wire, and only the role knows which of its samples is the last.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/transport/message.h"

namespace skyweave {

struct TopicFigures {
  std::uint64_t messages_written = 0;
  std::uint64_t bytes_written = 0;  // serialized size on the wire
  // Samples this process's readers received from the participants that may write them.
  std::uint64_t messages_received = 0;
  std::uint64_t bytes_received = 0;
  std::vector<double> hop_latency_us;  // of the samples read, as far as the transport keeps them
  // Samples of participants that may not write them, dropped unseen (writer_binding.h).
  std::uint64_t foreign_samples = 0;
};

struct Traffic {
  std::array<TopicFigures, kTopicCount> topics{};
  // Process CPU time from the moment every participant was ready; nullopt before that.
  std::optional<std::uint64_t> stepping_cpu_us;

  TopicFigures& operator[](Topic t) { return topics[static_cast<int>(t)]; }
  const TopicFigures& operator[](Topic t) const { return topics[static_cast<int>(t)]; }
};

}  // namespace skyweave
