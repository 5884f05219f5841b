// Validation of samples from other processes (docs/protocol.md): every sample that arrives is
// validated before use; a sample with a wrong run id, an unknown UAV, a slot from the past or too
// far ahead, or a NaN / infinite / out-of-range value is rejected, counted by reason, and never
// applied. The counts go to the metrics topic and summary.json ("rejected").
#pragma once

#include <cmath>
#include <compare>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace skyweave {

// A slot of a run: episodes in order, slots in order within an episode.
struct SlotId {
  std::uint32_t episode = 0;
  std::uint32_t slot = 0;
  auto operator<=>(const SlotId&) const = default;
};

// Whether `s` may follow `last`: the next slot of the episode or the first of the next episode.
inline bool is_successor(SlotId last, SlotId s) {
  return (s.episode == last.episode && s.slot == last.slot + 1) ||
         (s.episode == last.episode + 1 && s.slot == 0);
}

class RejectCounter {
 public:
  // Reasons used across roles: wrong_run, unknown_uav, stale_slot, future_slot, non_finite,
  // out_of_range, duplicate, bad_formation.
  void reject(std::string_view reason) { ++counts_[std::string(reason)]; }
  // `n` rejections at once (a role's state restored from a snapshot).
  void add(std::string_view reason, std::uint64_t n) { counts_[std::string(reason)] += n; }
  const std::map<std::string, std::uint64_t>& counts() const { return counts_; }
  std::uint64_t total() const {
    std::uint64_t t = 0;
    for (const auto& [reason, n] : counts_) t += n;
    return t;
  }

 private:
  std::map<std::string, std::uint64_t> counts_;  // ordered by name: deterministic output
};

// Every float of a sequence (features, weights) is finite.
template <class Sequence>
bool all_finite_floats(const Sequence& values) {
  for (float v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

inline bool all_finite() { return true; }
template <typename... T>
bool all_finite(double v, T... rest) {
  return std::isfinite(v) && all_finite(rest...);
}

}  // namespace skyweave
