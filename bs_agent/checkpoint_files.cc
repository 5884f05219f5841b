#include "bs_agent/checkpoint_files.h"

#include "common/learn/checkpoint.h"

namespace skyweave {

BsRole::CheckpointSink checkpoint_sink(const std::filesystem::path& dir) {
  return [dir](std::span<const std::uint8_t> payload, int) {
    std::filesystem::create_directories(dir);
    learn::write_framed_file(dir / kCheckpointFile, payload);
  };
}

}  // namespace skyweave
