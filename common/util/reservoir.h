// A uniform sample of at most `capacity` values from a stream of unknown length (Vitter's
// algorithm R): bounded memory for figures like per-hop latencies, whose percentiles a uniform
// sample estimates. Seeded: the same stream keeps the same values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/util/rng.h"

namespace skyweave {

class Reservoir {
 public:
  Reservoir(std::size_t capacity, std::uint64_t seed);

  void add(double value);
  // Every value while fewer than `capacity` came, in arrival order; then a uniform sample.
  const std::vector<double>& values() const { return values_; }
  std::uint64_t seen() const { return seen_; }

 private:
  std::size_t capacity_;
  Rng rng_;
  std::vector<double> values_;
  std::uint64_t seen_ = 0;
};

}  // namespace skyweave
