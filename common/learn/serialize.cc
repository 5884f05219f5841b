// Bit-exact encodings of MLPs, Adam, replay and Rng states (see serialize.h).
#include "common/learn/serialize.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace skyweave::learn {

static_assert(std::endian::native == std::endian::little,
              "checkpoints are little-endian memcpy images");

namespace {

constexpr float kMlpFormat = 1.0f;
// Integers are stored as floats, exact up to 2^24.
constexpr float kMaxLayerSize = 16777216.0f;

// Whether v is a whole number in [lo, hi] (NaN is not).
bool whole_in(float v, float lo, float hi) { return v >= lo && v <= hi && v == std::floor(v); }

void check_sizes(const std::vector<int>& got, const std::vector<int>& want, const char* what) {
  if (got != want) {
    auto str = [](const std::vector<int>& v) {
      std::string s;
      for (int x : v) s += (s.empty() ? "" : "-") + std::to_string(x);
      return s;
    };
    throw std::invalid_argument(std::string(what) + ": layer sizes " + str(got) +
                                " do not match the network's " + str(want));
  }
}

}  // namespace

std::vector<float> mlp_to_floats(const Mlp& mlp) {
  std::vector<float> out{kMlpFormat, static_cast<float>(mlp.sizes().size())};
  for (int s : mlp.sizes()) out.push_back(static_cast<float>(s));
  out.push_back(static_cast<float>(mlp.output()));
  out.insert(out.end(), mlp.params().data(), mlp.params().data() + mlp.num_params());
  return out;
}

namespace {

// What the header of an MLP's floats says, checked against the floats there are.
struct FloatsLayout {
  std::vector<int> sizes;
  Output output = Output::kLinear;
  std::size_t header = 0;  // floats before the parameters
};

FloatsLayout layout_of(std::span<const float> f) {
  if (f.size() < 2 || f[0] != kMlpFormat) {
    throw std::invalid_argument("policy weights: not an MLP of format 1 (" +
                                std::to_string(f.size()) + " floats)");
  }
  // The counts come from a Policy sample or a checkpoint: each is checked to be a whole number
  // in range before it is converted (a float beyond int does not convert: undefined behaviour),
  // and the parameters the sizes need against the floats there are before the network is built
  // (sizes of 10^5 would allocate 10^10 parameters).
  if (!whole_in(f[1], 2, 64) || f.size() < 3 + static_cast<std::size_t>(f[1])) {
    throw std::invalid_argument("policy weights: bad layer count " + std::to_string(f[1]));
  }
  FloatsLayout layout;
  const auto n_sizes = static_cast<std::size_t>(f[1]);
  for (std::size_t k = 0; k < n_sizes; ++k) {
    if (!whole_in(f[2 + k], 1, kMaxLayerSize)) {
      throw std::invalid_argument("policy weights: layer size " + std::to_string(f[2 + k]) +
                                  " is not a whole number in [1, 2^24]");
    }
    layout.sizes.push_back(static_cast<int>(f[2 + k]));
  }
  const float output = f[2 + n_sizes];
  if (output != 0.0f && output != 1.0f) {
    throw std::invalid_argument("policy weights: output kind " + std::to_string(output) +
                                " is neither 0 (linear) nor 1 (tanh)");
  }
  layout.output = output == 1.0f ? Output::kTanh : Output::kLinear;
  layout.header = 3 + n_sizes;
  std::uint64_t needed = 0;  // below 64 * 2^48
  for (std::size_t l = 0; l + 1 < n_sizes; ++l) {
    needed += std::uint64_t(layout.sizes[l + 1]) * std::uint64_t(layout.sizes[l]) +
              std::uint64_t(layout.sizes[l + 1]);
  }
  if (f.size() - layout.header != needed) {
    throw std::invalid_argument("policy weights: " + std::to_string(f.size() - layout.header) +
                                " parameters, layer sizes need " + std::to_string(needed));
  }
  return layout;
}

}  // namespace

Mlp mlp_from_floats(std::span<const float> f) {
  const FloatsLayout layout = layout_of(f);
  Mlp mlp(layout.sizes, layout.output);
  std::memcpy(mlp.params().data(), f.data() + layout.header, sizeof(float) * mlp.num_params());
  return mlp;
}

namespace {

// layout_of, and the network's sizes and output kind against it.
FloatsLayout layout_for(std::span<const float> floats, const Mlp& mlp) {
  FloatsLayout layout = layout_of(floats);
  check_sizes(layout.sizes, mlp.sizes(), "policy weights");
  if (layout.output != mlp.output()) throw std::invalid_argument("policy weights: output kind");
  return layout;
}

}  // namespace

void check_mlp_floats(std::span<const float> floats, const Mlp& mlp) { layout_for(floats, mlp); }

void load_mlp_floats(std::span<const float> floats, Mlp& mlp) {
  const FloatsLayout layout = layout_for(floats, mlp);
  // In place: a UAV takes a policy every sync point, and a network built for each would be fresh
  // memory each time (the first touch of a page is dear on a VM).
  std::memcpy(mlp.params().data(), floats.data() + layout.header, sizeof(float) * mlp.num_params());
}

void ByteWriter::put_raw(const void* data, std::size_t n) {
  if (n == 0) return;  // an empty vector's data() may be null, which memcpy-like code rejects
  const auto* p = static_cast<const std::uint8_t*>(data);
  bytes_.insert(bytes_.end(), p, p + n);
}

void ByteWriter::put_u32(std::uint32_t v) { put_raw(&v, sizeof v); }
void ByteWriter::put_u64(std::uint64_t v) { put_raw(&v, sizeof v); }

void ByteWriter::put_f64(double v) { put_raw(&v, sizeof v); }

void ByteWriter::put_floats(std::span<const float> v) {
  put_u64(v.size());
  put_raw(v.data(), v.size_bytes());
}

void ByteWriter::put_doubles(std::span<const double> v) {
  put_u64(v.size());
  put_raw(v.data(), v.size_bytes());
}

void ByteWriter::put_bytes(std::string_view v) {
  put_u64(v.size());
  put_raw(v.data(), v.size());
}

void ByteWriter::put_mlp(const Mlp& mlp) { put_floats(mlp_to_floats(mlp)); }

void ByteWriter::put_adam(const Adam& adam) {
  put_u64(adam.t());
  put_floats({adam.m().data(), static_cast<std::size_t>(adam.m().size())});
  put_floats({adam.v().data(), static_cast<std::size_t>(adam.v().size())});
}

void ByteWriter::put_replay(const ReplayBuffer& replay) {
  const ReplayShape& s = replay.shape();
  put_u32(s.agents);
  put_u32(s.obs_dim);
  put_u32(s.act_dim);
  put_u64(replay.capacity());
  put_u64(replay.size());
  put_u64(replay.head());
  put_floats(replay.data());
}

void ByteWriter::put_rng(const Rng& rng) {
  for (std::uint64_t w : rng.state()) put_u64(w);
}

ByteReader::ByteReader(std::span<const std::uint8_t> bytes, std::string what)
    : bytes_(bytes), what_(std::move(what)) {}

void ByteReader::fail(const std::string& message) const {
  throw std::runtime_error(what_ + ": " + message + " (at byte " + std::to_string(pos_) + ")");
}

void ByteReader::get_raw(void* data, std::size_t n, const char* item) {
  if (bytes_.size() - pos_ < n) {
    fail(std::string("truncated: ") + item + " needs " + std::to_string(n) + " bytes, " +
         std::to_string(bytes_.size() - pos_) + " left");
  }
  if (n > 0) std::memcpy(data, bytes_.data() + pos_, n);
  pos_ += n;
}

std::uint32_t ByteReader::get_u32() {
  std::uint32_t v;
  get_raw(&v, sizeof v, "u32");
  return v;
}

std::uint64_t ByteReader::get_u64() {
  std::uint64_t v;
  get_raw(&v, sizeof v, "u64");
  return v;
}

double ByteReader::get_f64() {
  double v;
  get_raw(&v, sizeof v, "f64");
  return v;
}

std::vector<double> ByteReader::get_doubles() {
  const std::uint64_t n = get_u64();
  if (n > (bytes_.size() - pos_) / sizeof(double)) {
    fail("truncated: a double array of " + std::to_string(n) + " values does not fit");
  }
  std::vector<double> v(n);
  get_raw(v.data(), n * sizeof(double), "double array");
  return v;
}

std::string ByteReader::get_bytes() {
  const std::uint64_t n = get_u64();
  if (n > bytes_.size() - pos_) {
    fail("truncated: a byte string of " + std::to_string(n) + " bytes does not fit");
  }
  std::string v(n, '\0');
  get_raw(v.data(), n, "byte string");
  return v;
}

std::vector<float> ByteReader::get_floats() {
  const std::uint64_t n = get_u64();
  if (n > (bytes_.size() - pos_) / sizeof(float)) {
    fail("truncated: a float array of " + std::to_string(n) + " values does not fit");
  }
  std::vector<float> v(n);
  get_raw(v.data(), n * sizeof(float), "float array");
  return v;
}

void ByteReader::get_mlp(Mlp& mlp) {
  try {
    load_mlp_floats(get_floats(), mlp);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

void ByteReader::get_adam(Adam& adam) {
  const std::uint64_t t = get_u64();
  std::vector<float> m = get_floats(), v = get_floats();
  if (m.size() != static_cast<std::size_t>(adam.size()) || v.size() != m.size()) {
    fail("Adam state of " + std::to_string(m.size()) + " values, the optimizer has " +
         std::to_string(adam.size()));
  }
  adam.t() = t;
  adam.m() = Eigen::Map<const Eigen::VectorXf>(m.data(), adam.size());
  adam.v() = Eigen::Map<const Eigen::VectorXf>(v.data(), adam.size());
}

void ByteReader::get_replay(ReplayBuffer& replay) {
  const ReplayShape& s = replay.shape();
  const std::uint32_t agents = get_u32(), obs_dim = get_u32(), act_dim = get_u32();
  const std::uint64_t capacity = get_u64(), size = get_u64(), head = get_u64();
  if (int(agents) != s.agents || int(obs_dim) != s.obs_dim || int(act_dim) != s.act_dim ||
      capacity != replay.capacity()) {
    fail("replay of " + std::to_string(agents) + " agents, obs " + std::to_string(obs_dim) +
         ", act " + std::to_string(act_dim) + ", capacity " + std::to_string(capacity) +
         " does not match the configured buffer");
  }
  try {
    replay.restore(size, head, get_floats());
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

void ByteReader::get_rng(Rng& rng) {
  Rng::State s;
  for (auto& w : s) w = get_u64();
  rng.set_state(s);
}

}  // namespace skyweave::learn
