// Checkpoint framing and atomic file writing (see checkpoint.h).
#include "common/learn/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "common/learn/serialize.h"

namespace skyweave::learn {
namespace {

constexpr char kMagic[8] = {'S', 'K', 'Y', 'W', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeaderBytes = 32;

std::uint64_t fnv1a64(std::span<const std::uint8_t> bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::uint8_t b : bytes) h = (h ^ b) * 0x100000001b3ULL;
  return h;
}

[[noreturn]] void io_error(const std::string& what, const std::filesystem::path& path) {
  throw std::runtime_error("checkpoint " + path.string() + ": " + what + ": " +
                           std::strerror(errno));
}

void write_all(int fd, const std::uint8_t* p, std::size_t n, const std::filesystem::path& path) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) io_error("write", path);
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

std::vector<std::uint8_t> encode_checkpoint(const Maddpg& maddpg, const ReplayBuffer& replay,
                                            std::span<const Rng> rngs) {
  ByteWriter w;
  w.put_u32(static_cast<std::uint32_t>(maddpg.agents()));
  for (int i = 0; i < maddpg.agents(); ++i) {
    const MaddpgAgent& a = maddpg.agent(i);
    w.put_mlp(a.actor);
    w.put_mlp(a.critic);
    w.put_mlp(a.target_actor);
    w.put_mlp(a.target_critic);
    w.put_adam(a.actor_opt);
    w.put_adam(a.critic_opt);
  }
  w.put_replay(replay);
  w.put_u32(static_cast<std::uint32_t>(rngs.size()));
  for (const Rng& r : rngs) w.put_rng(r);
  return w.bytes();
}

void decode_checkpoint(std::span<const std::uint8_t> bytes, const std::string& what, Maddpg& maddpg,
                       ReplayBuffer& replay, std::span<Rng> rngs) {
  ByteReader r(bytes, what);
  if (r.get_u32() != static_cast<std::uint32_t>(maddpg.agents())) {
    r.fail("agent count differs from the configured " + std::to_string(maddpg.agents()));
  }
  for (int i = 0; i < maddpg.agents(); ++i) {
    MaddpgAgent& a = maddpg.agent(i);
    r.get_mlp(a.actor);
    r.get_mlp(a.critic);
    r.get_mlp(a.target_actor);
    r.get_mlp(a.target_critic);
    r.get_adam(a.actor_opt);
    r.get_adam(a.critic_opt);
  }
  r.get_replay(replay);
  if (r.get_u32() != rngs.size()) {
    r.fail("generator count differs from the " + std::to_string(rngs.size()) + " expected");
  }
  for (Rng& g : rngs) r.get_rng(g);
  if (!r.at_end()) r.fail("trailing bytes after the last item");
}

void write_framed_file(const std::filesystem::path& path, std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> header(kHeaderBytes, 0);
  const std::uint64_t size = payload.size(), sum = fnv1a64(payload);
  std::memcpy(header.data(), kMagic, 8);
  std::memcpy(header.data() + 8, &kCheckpointVersion, 4);
  std::memcpy(header.data() + 16, &size, 8);
  std::memcpy(header.data() + 24, &sum, 8);

  // A crash at any point leaves either the old file or the complete new one under `path`.
  const std::filesystem::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) io_error("open " + tmp.string(), path);
  write_all(fd, header.data(), header.size(), path);
  write_all(fd, payload.data(), payload.size(), path);
  if (::fsync(fd) != 0) io_error("fsync", path);
  if (::close(fd) != 0) io_error("close", path);
  if (::rename(tmp.c_str(), path.c_str()) != 0) io_error("rename", path);
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: makes the rename itself durable
    ::close(dfd);
  }
}

std::vector<std::uint8_t> read_framed_file(const std::filesystem::path& path) {
  const std::string name = "checkpoint " + path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(name + ": cannot open");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderBytes) {
    throw std::runtime_error(name + ": truncated: " + std::to_string(bytes.size()) +
                             " bytes, shorter than the " + std::to_string(kHeaderBytes) +
                             "-byte header");
  }
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) {
    throw std::runtime_error(name + ": not a skyweave checkpoint (bad magic)");
  }
  std::uint32_t version;
  std::uint64_t size, sum;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&size, bytes.data() + 16, 8);
  std::memcpy(&sum, bytes.data() + 24, 8);
  if (version != kCheckpointVersion) {
    throw std::runtime_error(name + ": version " + std::to_string(version) + ", this build reads " +
                             std::to_string(kCheckpointVersion));
  }
  if (bytes.size() - kHeaderBytes != size) {
    throw std::runtime_error(name + ": truncated or torn: the header announces " +
                             std::to_string(size) + " payload bytes, the file holds " +
                             std::to_string(bytes.size() - kHeaderBytes));
  }
  bytes.erase(bytes.begin(), bytes.begin() + kHeaderBytes);
  if (fnv1a64(bytes) != sum) throw std::runtime_error(name + ": corrupt: checksum mismatch");
  return bytes;
}

void write_checkpoint(const std::filesystem::path& path, const Maddpg& maddpg,
                      const ReplayBuffer& replay, std::span<const Rng> rngs) {
  write_framed_file(path, encode_checkpoint(maddpg, replay, rngs));
}

void read_checkpoint(const std::filesystem::path& path, Maddpg& maddpg, ReplayBuffer& replay,
                     std::span<Rng> rngs) {
  decode_checkpoint(read_framed_file(path), "checkpoint " + path.string(), maddpg, replay, rngs);
}

}  // namespace skyweave::learn
