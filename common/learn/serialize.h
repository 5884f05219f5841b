// Serialization of the learning state (docs/protocol.md, docs/extending.md):
//  - an MLP's weights to and from std::vector<float>, the payload of the Policy IDL type
//    (sequence<float> actor, critic) that the BS publishes every learn.sync_every slots;
//  - a byte stream (ByteWriter / ByteReader) of networks, Adam states, replay buffers and
//    generator states, from which checkpoint.h builds checkpoint files.
// All values are stored bit for bit (floats by memcpy, little-endian), so a round trip is exact.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/learn/adam.h"
#include "common/learn/mlp.h"
#include "common/learn/replay.h"
#include "common/util/rng.h"

namespace skyweave::learn {

// Layout: [format = 1, number of sizes S, sizes[0..S), output (0 linear, 1 tanh), params...],
// integers as floats (exact below 2^24).
std::vector<float> mlp_to_floats(const Mlp& mlp);
// Throws std::invalid_argument naming what is wrong (format, sizes, length).
Mlp mlp_from_floats(std::span<const float> floats);
// Whether the floats hold a network of mlp's layer sizes and output kind: throws as
// mlp_from_floats, or if the sizes or the output kind differ from mlp's; changes nothing.
void check_mlp_floats(std::span<const float> floats, const Mlp& mlp);
// Into an existing network (a UAV's actor): check_mlp_floats, then the parameters copied into
// mlp's own; mlp is left as it was when the check throws.
void load_mlp_floats(std::span<const float> floats, Mlp& mlp);

class ByteWriter {
 public:
  void put_u32(std::uint32_t v);
  void put_u64(std::uint64_t v);
  void put_f64(double v);
  void put_floats(std::span<const float> v);    // length-prefixed
  void put_doubles(std::span<const double> v);  // length-prefixed
  void put_bytes(std::string_view v);           // length-prefixed
  void put_mlp(const Mlp& mlp);
  void put_adam(const Adam& adam);
  void put_replay(const ReplayBuffer& replay);
  void put_rng(const Rng& rng);
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void put_raw(const void* data, std::size_t n);
  std::vector<std::uint8_t> bytes_;
};

// Reads what ByteWriter wrote, in the same order. Every failure throws std::runtime_error with
// `what` (e.g. the file name), the item and the byte offset.
class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> bytes, std::string what);
  std::uint32_t get_u32();
  std::uint64_t get_u64();
  double get_f64();
  std::vector<float> get_floats();
  std::vector<double> get_doubles();
  std::string get_bytes();
  // Into existing objects whose shapes must match what was written.
  void get_mlp(Mlp& mlp);
  void get_adam(Adam& adam);
  void get_replay(ReplayBuffer& replay);
  void get_rng(Rng& rng);
  bool at_end() const { return pos_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void get_raw(void* data, std::size_t n, const char* item);
  std::span<const std::uint8_t> bytes_;
  std::string what_;
  std::size_t pos_ = 0;
};

}  // namespace skyweave::learn
