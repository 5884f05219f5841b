#include "common/util/reservoir.h"

namespace skyweave {

Reservoir::Reservoir(std::size_t capacity, std::uint64_t seed) : capacity_(capacity), rng_(seed) {
  values_.reserve(capacity);
}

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

}  // namespace skyweave
