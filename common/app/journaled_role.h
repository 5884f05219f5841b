// A role that survives the death of its process (docs/protocol.md "Crash survival"): every event
// the role handles (its start, each message, each deadline) goes into a journal (common/io/
// journal.h) before the role sees it. A process started again on the same journal rebuilds the
// role's exact state by replaying the journal into a fresh role (a role's outputs depend only on
// the messages it received, port.h), then goes on live.
//
// What the replay publishes: nothing, except the outputs of the last event journaled, which the
// dead process may have sent in part or not at all (it died while handling it, or just after);
// their receivers drop what they already have (`duplicate`, `stale_slot`; the collector, rows it
// already wrote). What the dead process never received its peers still hold: the topics a
// restarted role reads are transient local (qos.cc), so its new readers get the last samples of
// every writer; the ones it had already journaled are dropped here unseen.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "common/io/journal.h"
#include "common/transport/dds/message_codec.h"
#include "common/transport/port.h"

namespace skyweave {

struct ReplaySummary {
  std::size_t events = 0;        // journaled events replayed
  std::uint64_t torn_bytes = 0;  // the torn record cut off the journal's end
  std::size_t resent = 0;        // outputs of the last event published again
  double seconds = 0;
};

// The wire episode and slot of the last message in `journal` that has one (a policy's training
// slot is not one): where its role had got to. nullopt: no such message (or no journal).
struct JournalPosition {
  std::uint32_t episode = 0;
  std::uint32_t slot = 0;
  bool operator==(const JournalPosition&) const = default;
};
std::optional<JournalPosition> journal_position(const std::filesystem::path& journal);

// One journaled event as text: "start", "deadline 1797470559951000000", or a message's topic with
// its episode, slot and UAV where it has them ("skyweave/policy uav 2 slot 14").
std::vector<std::string> describe_journal(const std::filesystem::path& journal);

class JournaledRole final : public Role {
 public:
  // Reads `file` if it exists (a restart); throws std::runtime_error for a file that is not a
  // journal or a record that does not decode.
  JournaledRole(Role& role, const std::filesystem::path& file);

  std::string name() const override { return role_.name(); }
  TopicSet subscriptions() const override { return role_.subscriptions(); }
  void start(Port& out) override;
  void on_message(const Message& m, Port& out) override;
  bool wants(const Message& m) const override { return role_.wants(m); }
  std::optional<TimeNs> next_deadline() const override { return role_.next_deadline(); }
  void on_deadline(TimeNs now, Port& out) override;
  bool finished() const override { return role_.finished(); }
  std::string waiting_for() const override { return role_.waiting_for(); }

  // Whether the journal has events: this process continues one that died.
  bool restarting() const { return !existing_.records.empty(); }
  // Set by start() when it replayed a journal.
  const std::optional<ReplaySummary>& replayed() const { return replayed_; }
  // Samples dropped because the journal already had them (redelivered to the restarted reader).
  std::uint64_t dropped_as_journaled() const { return dropped_; }
  std::uint64_t journal_bytes() const { return writer_->bytes_written(); }

 private:
  void replay(Port& out);

  Role& role_;
  dds::MessageCodec codec_;
  JournalContents existing_;
  std::optional<JournalWriter> writer_;
  std::string buffer_;
  // Hashes of the replayed messages' bytes: a redelivered sample is byte for byte the same.
  std::unordered_set<std::size_t> journaled_;
  std::optional<ReplaySummary> replayed_;
  std::uint64_t dropped_ = 0;
};

}  // namespace skyweave
