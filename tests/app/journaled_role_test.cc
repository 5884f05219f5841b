#include "common/app/journaled_role.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/io/journal.h"
#include "tests/transport/recording_port.h"

namespace skyweave {
namespace {

namespace fs = std::filesystem;

// A role that keeps no snapshots (Role::saves_state is false), as the env and the UAVs.
class PlainRole final : public Role {
 public:
  std::string name() const override { return "plain"; }
  TopicSet subscriptions() const override { return topic_bit(Topic::kSlot); }
  void start(Port&) override {}
  void on_message(const Message&, Port&) override {}
  bool finished() const override { return false; }
};

// A journal that begins with a snapshot (record kind 4, a BS's journal or a corrupt one) given to
// a role that keeps none: refused as a journal error, not the role's std::logic_error.
TEST(JournaledRole, SnapshotForARoleThatKeepsNoneIsAJournalError) {
  const fs::path file =
      fs::temp_directory_path() / ("skyweave_journaled_role_" + std::to_string(::getpid()));
  fs::remove(file);
  JournalWriter(file).append(4, "state");
  PlainRole role;
  testing::RecordingPort port;
  JournaledRole journaled(role, file);
  try {
    journaled.start(port);
    FAIL() << "replayed";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "journal: begins with a snapshot, and plain keeps none");
  }
  fs::remove(file);
}

}  // namespace
}  // namespace skyweave
