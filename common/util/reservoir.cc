#include "common/util/reservoir.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace skyweave {

Reservoir::Reservoir(std::size_t capacity, std::uint64_t seed) : capacity_(capacity), rng_(seed) {}

void Reservoir::add(double value) {
  ++seen_;
  if (values_.size() < capacity_) {
    values_.push_back(value);
    return;
  }
  // The seen_-th value replaces a kept one with probability capacity / seen_.
  const std::uint64_t slot = rng_.below(seen_);
  if (slot < capacity_) values_[slot] = value;
}

void Reservoir::restore(State s) {
  const std::uint64_t kept = std::min<std::uint64_t>(s.seen, capacity_);
  if (s.values.size() != kept) {
    throw std::invalid_argument("a sample of " + std::to_string(s.values.size()) +
                                " values after " + std::to_string(s.seen) +
                                " seen; a capacity of " + std::to_string(capacity_) + " keeps " +
                                std::to_string(kept));
  }
  values_ = std::move(s.values);
  seen_ = s.seen;
  rng_ = s.rng;
}

}  // namespace skyweave
