// Fuzzes the journal a restarted role replays (common/io/journal.h, common/app/journaled_role.h):
// read_journal, describe_journal and journal_position, then JournaledRole's replay into a fresh
// BS of a learning run (which restores snapshots) and a fresh env. Each must replay the journal
// or throw std::runtime_error, never crash.
// Input: a mode byte, then 0: the journal file's bytes; 1: records (fixtures.h split_pieces, each
// its kind byte and payload) written with their right checksums by JournalWriter.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "bs_agent/bs_role.h"
#include "common/app/journaled_role.h"
#include "common/io/journal.h"
#include "environment/env_role.h"
#include "fuzz/fixtures.h"

namespace skyweave::fuzz {
namespace {

void write_journal(const std::filesystem::path& file, std::uint8_t mode, std::string_view bytes) {
  std::filesystem::remove(file);
  if (mode % 2 == 0) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return;
  }
  JournalWriter writer(file);
  for (std::string_view piece : split_pieces(bytes)) {
    if (piece.empty()) continue;
    writer.append(static_cast<std::uint8_t>(piece[0]), piece.substr(1));
  }
}

void replay(Role& role, const std::filesystem::path& file) {
  RecordingPort port;
  try {
    JournaledRole journaled(role, file);
    journaled.start(port);
  } catch (const std::runtime_error&) {
  }
}

}  // namespace
}  // namespace skyweave::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace skyweave;
  using namespace skyweave::fuzz;
  static const Config plain = small_config(false), learning = small_config(true);
  static const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                            ("skyweave-fuzz-journal-" + std::to_string(::getpid()));
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  write_journal(file, data[0], bytes);
  try {
    read_journal(file);
    describe_journal(file);
    journal_position(file);
  } catch (const std::runtime_error&) {
  }
  {
    BsRole bs(learning, kRunId, 2);
    replay(bs, file);
  }
  write_journal(file, data[0], bytes);
  {
    EnvRole env(plain, kRunId, 1);
    replay(env, file);
  }
  return 0;
}
