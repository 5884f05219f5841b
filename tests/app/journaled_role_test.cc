#include "common/app/journaled_role.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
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

fs::path fresh_journal(const std::string& name) {
  const fs::path file = fs::temp_directory_path() /
                        ("skyweave_journaled_role_" + name + "_" + std::to_string(::getpid()));
  fs::remove(file);
  return file;
}

msg::SlotStart slot(std::uint32_t k) {
  msg::SlotStart s;
  s.slot(k);
  return s;
}

// Publishes a slot start for every third slot start it gets (slots 3, 6, ...), nothing otherwise.
class EveryThirdRole final : public Role {
 public:
  std::string name() const override { return "every third"; }
  TopicSet subscriptions() const override { return topic_bit(Topic::kSlot); }
  void start(Port&) override {}
  void on_message(const Message& m, Port& out) override {
    const std::uint32_t k = std::get<msg::SlotStart>(m).slot();
    if (k % 3 == 0) out.publish(slot(100 + k), {});
  }
  bool finished() const override { return false; }
};

// Counts, whenever the role sees an event, the records the journal file holds then.
class FileCountingRole final : public Role {
 public:
  explicit FileCountingRole(fs::path file) : file_(std::move(file)) {}
  std::string name() const override { return "file counting"; }
  TopicSet subscriptions() const override { return topic_bit(Topic::kSlot); }
  void start(Port&) override { on_file.push_back(read_journal(file_).records.size()); }
  void on_message(const Message&, Port&) override {
    on_file.push_back(read_journal(file_).records.size());
  }
  bool finished() const override { return false; }
  std::vector<std::size_t> on_file;

 private:
  fs::path file_;
};

// Each event is in the file before the role sees it: the start finds 1 record, slot start k
// finds k + 1, and the writer, still open, needs no flush for a reader to see them.
TEST(JournaledRole, EveryEventIsOnFileBeforeTheRoleSeesIt) {
  const fs::path file = fresh_journal("on_file");
  FileCountingRole role(file);
  testing::RecordingPort port;
  JournaledRole journaled(role, file);
  journaled.start(port);
  for (std::uint32_t k = 1; k <= 4; ++k) journaled.on_message(slot(k), port);
  EXPECT_EQ(role.on_file, (std::vector<std::size_t>{1, 2, 3, 4, 5}));
  fs::remove(file);
}

// A process killed (here: it ends with _exit, no destructor runs) loses no event: the restarted
// role replays the start and slot starts 1..9 and sends again the last event's output (slot 9's).
TEST(JournaledRole, ADeathLosesNoEventAndTheLastOutputGoesOutAgain) {
  const fs::path file = fresh_journal("death");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    EveryThirdRole role;
    testing::RecordingPort port;
    JournaledRole journaled(role, file);
    journaled.start(port);
    for (std::uint32_t k = 1; k <= 9; ++k) journaled.on_message(slot(k), port);
    ::_exit(port.sent.size() == 3 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  EveryThirdRole role;
  testing::RecordingPort port;
  JournaledRole journaled(role, file);
  ASSERT_TRUE(journaled.restarting());
  journaled.start(port);
  ASSERT_TRUE(journaled.replayed());
  EXPECT_EQ(journaled.replayed()->events, 10U);
  EXPECT_EQ(journaled.replayed()->torn_bytes, 0U);  // the zeros after the records are not torn
  EXPECT_EQ(journaled.replayed()->resent, 1U);
  ASSERT_EQ(port.all<msg::SlotStart>().size(), 1U);
  EXPECT_EQ(port.all<msg::SlotStart>()[0].slot(), 109U);
  fs::remove(file);
}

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
