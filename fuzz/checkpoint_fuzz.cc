// Fuzzes the readers of the BS's saved training state: learn::read_framed_file (the checkpoint
// file's header, size and checksum, common/learn/checkpoint.h), Trainer::restore and start_of
// (the counters and decode_checkpoint's networks, Adam states, replay and generators,
// bs_agent/trainer.h) and BsRole::restore_state (the snapshot of its journal). Each must take the
// bytes or throw std::runtime_error naming what is wrong, never crash.
// Input: a mode byte, then the bytes: 0 a checkpoint file (restored when it passes the framing);
// 1 a checkpoint payload, framed with the right checksum first; 2 a BS snapshot.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "bs_agent/bs_role.h"
#include "bs_agent/trainer.h"
#include "common/learn/checkpoint.h"
#include "fuzz/fixtures.h"

namespace skyweave::fuzz {
namespace {

void restore(std::span<const std::uint8_t> payload, const Config& config) {
  const EpisodeSchedule schedule(2, config.learn);
  try {
    Trainer::start_of(payload, schedule, "fuzz checkpoint");
  } catch (const std::runtime_error&) {
  }
  Trainer trainer(config, 2);
  try {
    trainer.restore(payload, "fuzz checkpoint");
  } catch (const std::runtime_error&) {
  }
}

}  // namespace
}  // namespace skyweave::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace skyweave;
  using namespace skyweave::fuzz;
  static const Config config = small_config(true);
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("skyweave-fuzz-checkpoint-" + std::to_string(::getpid()));
  if (size == 0) return 0;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  switch (data[0] % 3) {
    case 0: {
      {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
      }
      std::vector<std::uint8_t> payload;
      try {
        payload = learn::read_framed_file(file);
      } catch (const std::runtime_error&) {
        return 0;
      }
      restore(payload, config);
      return 0;
    }
    case 1: {
      learn::write_framed_file(file, bytes);
      restore(learn::read_framed_file(file), config);
      return 0;
    }
    default: {
      BsRole bs(config, kRunId, 2);
      try {
        bs.restore_state(bytes);
      } catch (const std::runtime_error&) {
      }
      return 0;
    }
  }
}
