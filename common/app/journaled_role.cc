#include "common/app/journaled_role.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/learn/serialize.h"

namespace skyweave {
namespace {

enum RecordKind : std::uint8_t { kStart = 1, kMessage = 2, kDeadline = 3, kSnapshot = 4 };

std::string time_bytes(TimeNs t) {
  std::string out(8, '\0');
  for (int k = 0; k < 8; ++k)
    out[k] = static_cast<char>((static_cast<std::uint64_t>(t) >> (8 * k)) & 0xFFU);
  return out;
}

TimeNs time_of(const std::string& bytes) {
  if (bytes.size() != 8) throw std::runtime_error("journal: a deadline record of the wrong size");
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[k])) << (8 * k);
  return static_cast<TimeNs>(v);
}

std::size_t hash_of(const std::string& bytes) { return std::hash<std::string>{}(bytes); }

// What the role publishes while its journal is replayed: kept, per event, so that the last
// event's outputs can go out again.
class CapturePort final : public Port {
 public:
  explicit CapturePort(Port& real) : real_(real) {}
  void publish(const Message& m, const PublishOptions& options) override {
    outputs_.emplace_back(m, options);
  }
  TimeNs now() const override { return real_.now(); }
  Traffic traffic() const override { return real_.traffic(); }
  void next_event() { outputs_.clear(); }
  // The outputs of the event a snapshot was taken after (sent again if no event follows it).
  void set(std::vector<std::pair<Message, PublishOptions>> outputs) {
    outputs_ = std::move(outputs);
  }
  const std::vector<std::pair<Message, PublishOptions>>& outputs() const { return outputs_; }

 private:
  Port& real_;
  std::vector<std::pair<Message, PublishOptions>> outputs_;
};

// The live port of a role that saves its state: publishes, and keeps what the event published.
class KeepingPort final : public Port {
 public:
  KeepingPort(Port& real, std::vector<std::pair<Message, PublishOptions>>& kept)
      : real_(real), kept_(kept) {}
  void publish(const Message& m, const PublishOptions& options) override {
    kept_.emplace_back(m, options);
    real_.publish(m, options);
  }
  TimeNs now() const override { return real_.now(); }
  Traffic traffic() const override { return real_.traffic(); }

 private:
  Port& real_;
  std::vector<std::pair<Message, PublishOptions>>& kept_;
};

template <class T>
constexpr bool kHasWirePosition = requires(const T& t) {
  t.episode();
  t.slot();
}
&&!std::is_same_v<T, msg::Policy> && !std::is_same_v<T, msg::Metrics>;

std::optional<JournalPosition> wire_position(const Message& m) {
  return std::visit(
      [](const auto& s) -> std::optional<JournalPosition> {
        if constexpr (kHasWirePosition<std::decay_t<decltype(s)>>) {
          return JournalPosition{s.episode(), static_cast<std::uint32_t>(s.slot())};
        }
        return std::nullopt;
      },
      m);
}

// The snapshot record's payload: u32 format (1); u32 has position, u32 episode, u32 slot; the
// hashes of the messages journaled before it (u64 count, u64 each); the outputs of the event it
// followed (u64 count, each the encoded message and its f64 delay_ms); the role's state.
struct Snapshot {
  std::optional<JournalPosition> position;
  std::vector<std::uint64_t> hashes;
  std::vector<std::pair<std::string, double>> outputs;
  std::string state;
};
constexpr std::uint32_t kSnapshotFormat = 1;

std::string encode_snapshot(const Snapshot& s) {
  learn::ByteWriter w;
  w.put_u32(kSnapshotFormat);
  w.put_u32(s.position ? 1 : 0);
  w.put_u32(s.position ? s.position->episode : 0);
  w.put_u32(s.position ? s.position->slot : 0);
  w.put_u64(s.hashes.size());
  for (const std::uint64_t h : s.hashes) w.put_u64(h);
  w.put_u64(s.outputs.size());
  for (const auto& [bytes, delay_ms] : s.outputs) {
    w.put_bytes(bytes);
    w.put_f64(delay_ms);
  }
  w.put_bytes(s.state);
  return {w.bytes().begin(), w.bytes().end()};
}

Snapshot decode_snapshot(const std::string& payload) {
  const std::span bytes(reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size());
  learn::ByteReader r(bytes, "journal snapshot");
  if (const std::uint32_t format = r.get_u32(); format != kSnapshotFormat) {
    r.fail("format " + std::to_string(format) + ", expected " + std::to_string(kSnapshotFormat));
  }
  Snapshot s;
  const bool has_position = r.get_u32() != 0;
  const std::uint32_t episode = r.get_u32(), slot = r.get_u32();
  if (has_position) s.position = JournalPosition{episode, slot};
  const std::uint64_t hashes = r.get_u64();
  if (hashes > payload.size() / 8) r.fail("more hashes than bytes");
  s.hashes.reserve(hashes);
  for (std::uint64_t k = 0; k < hashes; ++k) s.hashes.push_back(r.get_u64());
  const std::uint64_t outputs = r.get_u64();
  if (outputs > payload.size() / 16) r.fail("more outputs than bytes");
  for (std::uint64_t k = 0; k < outputs; ++k) {
    std::string bytes = r.get_bytes();
    s.outputs.emplace_back(std::move(bytes), r.get_f64());
  }
  s.state = r.get_bytes();
  if (!r.at_end()) r.fail("bytes after the state");
  return s;
}

}  // namespace

std::optional<JournalPosition> journal_position(const std::filesystem::path& journal) {
  const JournalContents contents = read_journal(journal);
  const dds::MessageCodec codec;
  for (auto r = contents.records.rbegin(); r != contents.records.rend(); ++r) {
    if (r->kind == kSnapshot) return decode_snapshot(r->payload).position;
    if (r->kind != kMessage) continue;
    if (const auto position = wire_position(codec.decode(r->payload))) return position;
  }
  return std::nullopt;
}

std::vector<std::string> describe_journal(const std::filesystem::path& journal) {
  const JournalContents contents = read_journal(journal);
  const dds::MessageCodec codec;
  std::vector<std::string> out;
  for (const JournalRecord& r : contents.records) {
    if (r.kind == kStart) {
      out.push_back("start");
    } else if (r.kind == kDeadline) {
      out.push_back("deadline " + std::to_string(time_of(r.payload)));
    } else if (r.kind == kSnapshot) {
      const Snapshot s = decode_snapshot(r.payload);
      std::string text = "snapshot of " + std::to_string(s.state.size()) + " bytes";
      if (s.position) {
        text += " at episode " + std::to_string(s.position->episode) + " slot " +
                std::to_string(s.position->slot);
      }
      out.push_back(text + " (" + std::to_string(s.hashes.size()) + " messages before it)");
    } else if (r.kind == kMessage) {
      const Message m = codec.decode(r.payload);
      std::string text = topic_name(topic_of(m));
      std::visit(
          [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (requires { s.uav(); }) text += " uav " + std::to_string(s.uav());
            if constexpr (requires { s.episode(); }) {
              text += " episode " + std::to_string(s.episode());
            }
            if constexpr (requires { s.slot(); }) text += " slot " + std::to_string(s.slot());
            if constexpr (std::is_same_v<T, msg::Ready> || std::is_same_v<T, msg::Metrics>) {
              text += " from " + s.source().to_string();
            }
          },
          m);
      out.push_back(std::move(text));
    }
  }
  return out;
}

JournaledRole::JournaledRole(Role& role, const std::filesystem::path& file)
    : role_(role), existing_(read_journal(file)) {
  writer_.emplace(file);
}

void JournaledRole::start(Port& out) {
  if (!existing_.records.empty()) {
    replay(out);
    return;
  }
  writer_->append(kStart, {});
  handle(out, [&](Port& port) { role_.start(port); });
}

template <class Event>
void JournaledRole::handle(Port& out, Event&& event) {
  if (!role_.saves_state()) {
    event(out);
    return;
  }
  outputs_.clear();
  KeepingPort keep(out, outputs_);
  event(keep);
  after_event();
}

void JournaledRole::replay(Port& out) {
  const auto began = std::chrono::steady_clock::now();
  ReplaySummary summary;
  summary.torn_bytes = existing_.torn_bytes;
  CapturePort capture(out);
  const auto& records = existing_.records;
  std::size_t first = 0;
  if (records.front().kind == kSnapshot) {
    // Only a role that saves its state writes snapshots: another role's journal, or a corrupt
    // one, is refused as such (Role::restore_state would throw std::logic_error).
    if (!role_.saves_state()) {
      throw std::runtime_error("journal: begins with a snapshot, and " + role_.name() +
                               " keeps none");
    }
    Snapshot snapshot = decode_snapshot(records.front().payload);
    role_.restore_state(std::span(reinterpret_cast<const std::uint8_t*>(snapshot.state.data()),
                                  snapshot.state.size()));
    journaled_.insert(snapshot.hashes.begin(), snapshot.hashes.end());
    std::vector<std::pair<Message, PublishOptions>> outputs;
    for (const auto& [bytes, delay_ms] : snapshot.outputs) {
      outputs.emplace_back(codec_.decode(bytes), PublishOptions{delay_ms});
    }
    capture.set(std::move(outputs));
    position_ = snapshot.position;
    summary.from_snapshot = true;
    first = 1;
  } else if (records.front().kind != kStart) {
    throw std::runtime_error("journal: begins with neither the start nor a snapshot");
  }
  for (std::size_t k = first; k < records.size(); ++k) {
    const JournalRecord& r = records[k];
    capture.next_event();
    if (k > 0 && (r.kind == kStart || r.kind == kSnapshot)) {
      throw std::runtime_error(std::string("journal: a ") +
                               (r.kind == kStart ? "second start" : "snapshot after events"));
    }
    if (r.kind == kStart) {
      role_.start(capture);
    } else if (r.kind == kMessage) {
      journaled_.insert(hash_of(r.payload));
      const Message m = codec_.decode(r.payload);
      if (role_.saves_state()) note_position(m);
      role_.on_message(m, capture);
    } else if (r.kind == kDeadline) {
      role_.on_deadline(time_of(r.payload), capture);
    } else {
      throw std::runtime_error("journal: unknown record kind " + std::to_string(r.kind));
    }
    ++summary.events;
  }
  for (const auto& [m, options] : capture.outputs()) out.publish(m, options);
  // The next snapshot keeps these outputs too if it follows at once.
  outputs_ = capture.outputs();
  KeepingPort keep(out, outputs_);
  role_.after_replay(keep);
  summary.resent = outputs_.size();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  existing_ = {};  // replayed: the memory goes
  replayed_ = summary;
}

void JournaledRole::on_message(const Message& m, Port& out) {
  codec_.encode(m, buffer_);
  const std::size_t hash = hash_of(buffer_);
  if (!journaled_.empty() && journaled_.count(hash)) {
    ++dropped_;
    return;
  }
  writer_->append(kMessage, buffer_);
  if (role_.saves_state()) {
    live_.push_back(hash);
    note_position(m);
  }
  handle(out, [&](Port& port) { role_.on_message(m, port); });
}

void JournaledRole::on_deadline(TimeNs now, Port& out) {
  writer_->append(kDeadline, time_bytes(now));
  handle(out, [&](Port& port) { role_.on_deadline(now, port); });
}

void JournaledRole::note_position(const Message& m) {
  if (const auto position = wire_position(m)) position_ = position;
}

void JournaledRole::after_event() {
  if (role_.snapshot_due()) write_snapshot();
}

void JournaledRole::write_snapshot() {
  Snapshot s;
  s.position = position_;
  s.hashes.reserve(journaled_.size() + live_.size());
  s.hashes.assign(journaled_.begin(), journaled_.end());
  s.hashes.insert(s.hashes.end(), live_.begin(), live_.end());
  // Sorted: the record does not depend on the hash set's iteration order.
  std::sort(s.hashes.begin(), s.hashes.end());
  for (const auto& [m, options] : outputs_) {
    codec_.encode(m, buffer_);
    s.outputs.emplace_back(buffer_, options.delay_ms);
  }
  const std::vector<std::uint8_t> state = role_.save_state();
  s.state.assign(state.begin(), state.end());
  writer_->replace(kSnapshot, encode_snapshot(s));
  ++snapshots_;
}

}  // namespace skyweave
