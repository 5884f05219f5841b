#include "common/transport/discovery_patience.h"

#include <algorithm>

namespace skyweave {

namespace {

DiscoveryPatience::Clock::duration seconds(double s) {
  return std::chrono::duration_cast<DiscoveryPatience::Clock::duration>(
      std::chrono::duration<double>(s));
}

}  // namespace

DiscoveryPatience::DiscoveryPatience(double timeout_s, std::size_t participants,
                                     Clock::time_point start, long progress)
    : window_s_(timeout_s *
                std::max(1.0, static_cast<double>(participants) / kParticipantsPerTimeout)),
      window_end_(start + seconds(window_s_)),
      progress_(progress) {}

bool DiscoveryPatience::exhausted(Clock::time_point now, long progress) {
  if (!due(now)) return false;
  if (progress == progress_) return true;
  restart(now, progress);
  return false;
}

void DiscoveryPatience::restart(Clock::time_point now, long progress) {
  progress_ = progress;
  window_end_ = now + seconds(window_s_);
}

}  // namespace skyweave
