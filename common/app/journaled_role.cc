#include "common/app/journaled_role.h"

#include <chrono>
#include <functional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace skyweave {
namespace {

enum RecordKind : std::uint8_t { kStart = 1, kMessage = 2, kDeadline = 3 };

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
  const std::vector<std::pair<Message, PublishOptions>>& outputs() const { return outputs_; }

 private:
  Port& real_;
  std::vector<std::pair<Message, PublishOptions>> outputs_;
};

template <class T>
constexpr bool kHasWirePosition = requires(const T& t) {
  t.episode();
  t.slot();
}
&&!std::is_same_v<T, msg::Policy> && !std::is_same_v<T, msg::Metrics>;

}  // namespace

std::optional<JournalPosition> journal_position(const std::filesystem::path& journal) {
  const JournalContents contents = read_journal(journal);
  const dds::MessageCodec codec;
  for (auto r = contents.records.rbegin(); r != contents.records.rend(); ++r) {
    if (r->kind != kMessage) continue;
    const Message m = codec.decode(r->payload);
    const auto position = std::visit(
        [](const auto& s) -> std::optional<JournalPosition> {
          if constexpr (kHasWirePosition<std::decay_t<decltype(s)>>) {
            return JournalPosition{s.episode(), static_cast<std::uint32_t>(s.slot())};
          }
          return std::nullopt;
        },
        m);
    if (position) return position;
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
  role_.start(out);
}

void JournaledRole::replay(Port& out) {
  const auto began = std::chrono::steady_clock::now();
  ReplaySummary summary;
  summary.torn_bytes = existing_.torn_bytes;
  CapturePort capture(out);
  const auto& records = existing_.records;
  if (records.front().kind != kStart)
    throw std::runtime_error("journal: does not begin with the start");
  for (std::size_t k = 0; k < records.size(); ++k) {
    const JournalRecord& r = records[k];
    capture.next_event();
    if (k > 0 && r.kind == kStart) throw std::runtime_error("journal: a second start");
    if (r.kind == kStart) {
      role_.start(capture);
    } else if (r.kind == kMessage) {
      journaled_.insert(hash_of(r.payload));
      role_.on_message(codec_.decode(r.payload), capture);
    } else if (r.kind == kDeadline) {
      role_.on_deadline(time_of(r.payload), capture);
    } else {
      throw std::runtime_error("journal: unknown record kind " + std::to_string(r.kind));
    }
    ++summary.events;
  }
  for (const auto& [m, options] : capture.outputs()) out.publish(m, options);
  summary.resent = capture.outputs().size();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  existing_ = {};  // replayed: the memory goes
  replayed_ = summary;
}

void JournaledRole::on_message(const Message& m, Port& out) {
  codec_.encode(m, buffer_);
  if (!journaled_.empty() && journaled_.count(hash_of(buffer_))) {
    ++dropped_;
    return;
  }
  writer_->append(kMessage, buffer_);
  role_.on_message(m, out);
}

void JournaledRole::on_deadline(TimeNs now, Port& out) {
  writer_->append(kDeadline, time_bytes(now));
  role_.on_deadline(now, out);
}

}  // namespace skyweave
