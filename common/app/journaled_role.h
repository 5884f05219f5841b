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
// restarted role reads are transient local (common/transport/topic_history.h), so its new readers
// get the last samples of every writer; the ones it had already journaled are dropped here
// unseen. A role that works on a thread of its own as well (port.h Role::set_wake) publishes,
// after the replay, what that thread produced during it (Role::after_replay).
//
// Snapshots: after an event that leaves a role able to write its whole state due to (port.h
// Role::snapshot_due; the BS at its checkpoints), the journal starts over from one snapshot
// record: that state, the hashes of every message journaled so far (redeliveries are still
// dropped) and the event's outputs (sent again on a restart that has no later event). A restart
// then restores the snapshot and replays only what followed it: its time and the journal's size
// stay bounded by the snapshot period instead of growing with the run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "common/io/journal.h"
#include "common/transport/dds/message_codec.h"
#include "common/transport/port.h"

namespace skyweave {

struct ReplaySummary {
  bool from_snapshot = false;    // restored a snapshot, then replayed what followed it
  std::size_t events = 0;        // journaled events replayed
  std::uint64_t torn_bytes = 0;  // the torn record cut off the journal's end
  std::size_t resent = 0;        // outputs published again: the last event's, Role::after_replay's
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

// One journaled event as text: "start", "deadline 1797470559951000000", a message's topic with
// its episode, slot and UAV where it has them ("skyweave/policy uav 2 slot 14"), or "snapshot"
// with its size and the position it was taken at.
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
  void set_wake(std::function<void()> wake) override { role_.set_wake(std::move(wake)); }
  std::string waiting_for() const override { return role_.waiting_for(); }
  std::uint64_t progress() const override { return role_.progress(); }

  // Whether the journal has events: this process continues one that died.
  bool restarting() const { return !existing_.records.empty(); }
  // Set by start() when it replayed a journal.
  const std::optional<ReplaySummary>& replayed() const { return replayed_; }
  // Samples dropped because the journal already had them (redelivered to the restarted reader).
  std::uint64_t dropped_as_journaled() const { return dropped_; }
  std::uint64_t journal_bytes() const { return writer_->bytes_written(); }
  std::uint64_t snapshots() const { return snapshots_; }

 private:
  void replay(Port& out);
  // A live event, journaled: `event(port)` runs the role; a role that saves its state keeps the
  // event's outputs and may snapshot after it.
  template <class Event>
  void handle(Port& out, Event&& event);
  // What every live event ends with: the outputs kept for a snapshot, and the snapshot if due.
  void after_event();
  void write_snapshot();
  void note_position(const Message& m);

  Role& role_;
  dds::MessageCodec codec_;
  JournalContents existing_;
  std::optional<JournalWriter> writer_;
  std::string buffer_;
  // Hashes of the replayed messages' bytes: a redelivered sample is byte for byte the same.
  std::unordered_set<std::uint64_t> journaled_;
  std::optional<ReplaySummary> replayed_;
  std::uint64_t dropped_ = 0;
  // A role that saves its state: the outputs of the event being handled, and the wire position
  // of the last message journaled (for the snapshot record).
  std::vector<std::pair<Message, PublishOptions>> outputs_;
  std::vector<std::uint64_t> live_;  // hashes of the messages journaled live, for the snapshot
  std::optional<JournalPosition> position_;
  std::uint64_t snapshots_ = 0;
};

}  // namespace skyweave
