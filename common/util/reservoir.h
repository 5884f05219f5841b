// A uniform sample of at most `capacity` values from a stream of unknown length (Vitter's
// algorithm R): bounded memory for figures like per-hop latencies, whose percentiles a uniform
// sample estimates. Seeded: the same stream keeps the same values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/util/rng.h"

namespace skyweave {

// How many values each process keeps of every figure it reports at a run's end (slot and hop
// latencies, report ages, policy lags, planner times): a run of any length and any N holds,
// snapshots and sends at most this many per figure. Nearest-rank percentiles of a uniform sample
// of 4096 miss the stream's by a standard deviation of sqrt(q (1 - q) / 4096) in rank: 0.8
// points at p50, 0.16 at p99.
inline constexpr std::size_t kFigureSample = 4096;

class Reservoir {
 public:
  Reservoir(std::size_t capacity, std::uint64_t seed);

  void add(double value);
  // Every value while fewer than `capacity` came, in arrival order; then a uniform sample.
  const std::vector<double>& values() const { return values_; }
  std::uint64_t seen() const { return seen_; }

  // All a reservoir of this capacity needs to go on as if it had never stopped (a snapshot).
  struct State {
    std::vector<double> values;
    std::uint64_t seen = 0;
    Rng rng{0};  // the generator as it stands
  };
  State state() const { return {values_, seen_, rng_}; }
  // Throws std::invalid_argument when `s` cannot be this capacity's: values are every value seen
  // up to the capacity, no more and no fewer.
  void restore(State s);

 private:
  std::size_t capacity_;
  Rng rng_;
  std::vector<double> values_;
  std::uint64_t seen_ = 0;
};

}  // namespace skyweave
