// What every fuzzer of fuzz/ shares: the fixed small run its inputs are checked against, a port
// that keeps what a role publishes, and the framing of an input that holds several pieces.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/io/config.h"
#include "common/transport/message.h"
#include "common/transport/port.h"

namespace skyweave::fuzz {

inline constexpr const char* kRunId = "fuzz";

// 3 UAVs, 10 GUs, episodes of 4 slots; `learning`: BO-MADDPG with small networks and replay, so
// that every role is built in well under a millisecond and observations carry features.
inline Config small_config(bool learning) {
  std::string yaml = "uavs:\n  count: 3\nepisode:\n  slots: 4\n";
  if (learning) {
    yaml +=
        "learn:\n  algo: bo_maddpg\n  batch: 4\n  replay_capacity: 64\n  actor_hidden: [8]\n"
        "  critic_hidden: [8]\n  sync_every: 2\n  checkpoint_every: 1\n";
  }
  return parse_config(yaml, learning ? "fuzz-learning.yaml" : "fuzz.yaml");
}

class RecordingPort final : public Port {
 public:
  void publish(const Message& m, const PublishOptions& /*options*/ = {}) override {
    published.push_back(m);
  }
  TimeNs now() const override { return 0; }
  std::vector<Message> published;
};

// An input of several pieces: each [u16 length, little-endian][that many bytes]; a length past
// the end takes what is left. Seeds are written this way by fuzz/seed_corpus.cc.
inline std::vector<std::string_view> split_pieces(std::string_view input) {
  std::vector<std::string_view> pieces;
  while (input.size() >= 2) {
    const std::size_t n = static_cast<unsigned char>(input[0]) |
                          static_cast<std::size_t>(static_cast<unsigned char>(input[1])) << 8;
    input.remove_prefix(2);
    pieces.push_back(input.substr(0, n));
    input.remove_prefix(pieces.back().size());
  }
  return pieces;
}

inline void append_piece(std::string& out, std::string_view piece) {
  const std::size_t n = piece.size() < 0xffff ? piece.size() : 0xffff;
  out.push_back(static_cast<char>(n & 0xff));
  out.push_back(static_cast<char>(n >> 8));
  out.append(piece.substr(0, n));
}

}  // namespace skyweave::fuzz
