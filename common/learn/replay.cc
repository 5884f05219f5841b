// Ring storage and uniform batch sampling of the replay buffer B (eq. 16-18's expectation).
// The gather is one Eigen indexed view per field (Eigen 3.4 slicing), not a loop over samples.
#include "common/learn/replay.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace skyweave::learn {

ReplayBuffer::ReplayBuffer(ReplayShape shape, std::size_t capacity)
    : shape_(shape), capacity_(capacity) {
  if (shape.agents <= 0 || shape.obs_dim <= 0 || shape.act_dim <= 0 || capacity == 0) {
    throw std::invalid_argument("ReplayBuffer: agents, obs_dim, act_dim and capacity must be > 0");
  }
}

void ReplayBuffer::add(const Eigen::Ref<const Eigen::VectorXf>& obs,
                       const Eigen::Ref<const Eigen::VectorXf>& act,
                       const Eigen::Ref<const Eigen::VectorXf>& reward,
                       const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool done) {
  const int no = shape_.agents * shape_.obs_dim;
  const int na = shape_.agents * shape_.act_dim;
  if (obs.size() != no || next_obs.size() != no || act.size() != na ||
      reward.size() != shape_.agents) {
    throw std::invalid_argument("ReplayBuffer::add: expected obs/next_obs of " +
                                std::to_string(no) + ", act of " + std::to_string(na) +
                                ", reward of " + std::to_string(shape_.agents) + " values");
  }
  const std::size_t rd = shape_.record_dim();
  std::size_t slot;
  if (size_ < capacity_) {
    slot = size_++;
    data_.resize(size_ * rd);
  } else {
    slot = head_;
    head_ = (head_ + 1) % capacity_;
  }
  Eigen::Map<Eigen::VectorXf> rec(data_.data() + slot * rd, rd);
  rec << obs, act, reward, next_obs, (done ? 1.0f : 0.0f);
}

ReplayBatch ReplayBuffer::make_batch(int batch) const {
  const int no = shape_.agents * shape_.obs_dim;
  ReplayBatch b;
  b.obs.resize(no, batch);
  b.act.resize(shape_.agents * shape_.act_dim, batch);
  b.reward.resize(shape_.agents, batch);
  b.next_obs.resize(no, batch);
  b.done.resize(1, batch);
  b.index.resize(batch);
  return b;
}

void ReplayBuffer::sample(Rng& rng, ReplayBatch& batch) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::sample: the buffer is empty");
  for (auto& i : batch.index) i = static_cast<Eigen::Index>(rng.below(size_));
  const Eigen::Map<const Eigen::MatrixXf> store(data_.data(), shape_.record_dim(),
                                                static_cast<Eigen::Index>(size_));
  const int no = shape_.agents * shape_.obs_dim;
  const int na = shape_.agents * shape_.act_dim;
  // A Map, not the std::vector itself: an indexed view keeps its index list by value, and a
  // copied vector would allocate on every call.
  const Eigen::Map<const Eigen::Matrix<Eigen::Index, Eigen::Dynamic, 1>> idx(
      batch.index.data(), static_cast<Eigen::Index>(batch.index.size()));
  batch.obs = store(Eigen::seqN(0, no), idx);
  batch.act = store(Eigen::seqN(no, na), idx);
  batch.reward = store(Eigen::seqN(no + na, shape_.agents), idx);
  batch.next_obs = store(Eigen::seqN(no + na + shape_.agents, no), idx);
  batch.done = store(Eigen::seqN(2 * no + na + shape_.agents, 1), idx);
}

void ReplayBuffer::restore(std::size_t size, std::size_t head, std::vector<float> data) {
  if (size > capacity_ || data.size() != size * shape_.record_dim() ||
      (size < capacity_ ? head != 0 : head >= capacity_)) {
    throw std::invalid_argument("ReplayBuffer::restore: size " + std::to_string(size) + ", head " +
                                std::to_string(head) + " and " + std::to_string(data.size()) +
                                " floats do not fit capacity " + std::to_string(capacity_) +
                                " x record " + std::to_string(shape_.record_dim()));
  }
  size_ = size;
  head_ = head;
  data_ = std::move(data);
}

}  // namespace skyweave::learn
