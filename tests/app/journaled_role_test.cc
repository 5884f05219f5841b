#include "common/app/journaled_role.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/io/journal.h"
#include "common/transport/topic_history.h"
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

// A port that, at each publish, counts the records the journal file holds then.
class FileCountingPort final : public testing::RecordingPort {
 public:
  explicit FileCountingPort(fs::path file) : file_(std::move(file)) {}
  void publish(const Message& m, const PublishOptions& options) override {
    on_file.push_back(read_journal(file_).records.size());
    RecordingPort::publish(m, options);
  }
  std::vector<std::size_t> on_file;

 private:
  fs::path file_;
};

// The events behind an output are on file before it goes out, and the ones that published
// nothing wait in memory: after slot starts 1..7, outputs at 3 and 6 found the start and 3 and 6
// messages on file; after the role is gone, all 8 events are.
TEST(JournaledRole, EventsAreWrittenBeforeTheFirstOutputThatFollowsThem) {
  const fs::path file = fresh_journal("outputs");
  EveryThirdRole role;
  FileCountingPort port(file);
  {
    JournaledRole journaled(role, file);
    journaled.start(port);
    for (std::uint32_t k = 1; k <= 7; ++k) {
      journaled.on_message(slot(k), port);
      // Written at the outputs of slots 3 and 6 only.
      EXPECT_EQ(read_journal(file).records.size(), k < 3 ? 0U : k < 6 ? 4U : 7U) << "slot " << k;
    }
  }
  EXPECT_EQ(port.on_file, (std::vector<std::size_t>{4, 7}));
  EXPECT_EQ(read_journal(file).records.size(), 8U);
  fs::remove(file);
}

// A role that publishes nothing still has its samples of a topic written by the time their count
// reaches the topic's history depth: more could not all come back to a restarted reader.
TEST(JournaledRole, NoMoreSamplesOfATopicStayUnwrittenThanItsDepth) {
  const fs::path file = fresh_journal("depth");
  const int depth = topic_history(Topic::kSlot).depth;
  ASSERT_GT(depth, 1);
  PlainRole role;
  testing::RecordingPort port;
  JournaledRole journaled(role, file);
  journaled.start(port);
  for (int k = 1; k <= 2 * depth + 1; ++k) {
    journaled.on_message(slot(static_cast<std::uint32_t>(k)), port);
    // The start and the first `depth` samples at the depth-th, the next `depth` at 2 x depth.
    const std::size_t expected = k < depth ? 0 : k < 2 * depth ? 1 + depth : 1 + 2 * depth;
    ASSERT_EQ(read_journal(file).records.size(), expected) << "sample " << k;
  }
  fs::remove(file);
}

// A process killed between outputs (here: it ends with _exit, no destructor runs) loses the events
// since its last output and nothing before: the restarted role replays the start and slot starts
// 1..6, and sends again the output of the last of them (slot 6's), not knowing of 7 and 8 (which
// their writers' histories give back to a restarted reader).
TEST(JournaledRole, ADeathLosesOnlyTheEventsAfterTheLastOutput) {
  const fs::path file = fresh_journal("death");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    EveryThirdRole role;
    testing::RecordingPort port;
    JournaledRole journaled(role, file);
    journaled.start(port);
    for (std::uint32_t k = 1; k <= 8; ++k) journaled.on_message(slot(k), port);
    ::_exit(port.sent.size() == 2 ? 0 : 1);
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
  EXPECT_EQ(journaled.replayed()->events, 7U);
  EXPECT_EQ(journaled.replayed()->resent, 1U);
  ASSERT_EQ(port.all<msg::SlotStart>().size(), 1U);
  EXPECT_EQ(port.all<msg::SlotStart>()[0].slot(), 106U);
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
