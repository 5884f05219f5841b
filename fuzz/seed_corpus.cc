// Writes the seed corpora of the binary fuzzers from a real run: the fixed small runs of
// fixtures.h (2 learning episodes, 1 scripted), every role in one process over the in-process bus
// and journaled as a swarm journals them. What it writes, under OUT/<target>/:
//   sample/      every topic's first sample, then runs of consecutive samples (split_pieces);
//   checkpoint/  the last checkpoint as a file (mode 0) and as a payload (1), the BS snapshot (2);
//   journal/     the BS's and the env's journals as files (mode 0) and as records (1);
//   config/      the scenario files of SOURCE/configs and SOURCE/experiments, and overrides.
//   seed_corpus SOURCE OUT
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bs_agent/bs_role.h"
#include "common/app/journaled_role.h"
#include "common/io/journal.h"
#include "common/learn/checkpoint.h"
#include "common/transport/dds/message_codec.h"
#include "common/transport/inprocess/bus.h"
#include "environment/env_role.h"
#include "fuzz/fixtures.h"
#include "uav_agent/uav_role.h"

namespace skyweave::fuzz {
namespace {

namespace fs = std::filesystem;

// Every sample of the run, in publication order; finished with the roles it watches (the bus
// delivers only to roles that are not finished).
class Tap final : public Role {
 public:
  explicit Tap(std::vector<const Role*> watched) : watched_(std::move(watched)) {}
  std::string name() const override { return "tap"; }
  TopicSet subscriptions() const override { return (1U << kTopicCount) - 1; }
  void start(Port&) override {}
  void on_message(const Message& m, Port&) override { seen.push_back(m); }
  bool finished() const override {
    return std::all_of(watched_.begin(), watched_.end(),
                       [](const Role* r) { return r->finished(); });
  }
  std::vector<Message> seen;

 private:
  std::vector<const Role*> watched_;
};

void write_file(const fs::path& path, std::string_view bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string_view as_chars(std::span<const std::uint8_t> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

struct RunOutput {
  std::vector<Message> samples;
  std::vector<std::uint8_t> checkpoint;  // the last one
  std::vector<std::uint8_t> snapshot;    // the BS's at the end; empty when it does not train
  std::string bs_journal, env_journal;
};

RunOutput run(const Config& config, int episodes, const fs::path& scratch) {
  RunOutput out;
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  EnvRole env(config, kRunId, episodes);
  BsRole bs(config, kRunId, episodes,
            [&out](std::span<const std::uint8_t> payload, int /*train_episodes*/) {
              out.checkpoint.assign(payload.begin(), payload.end());
            });
  std::vector<std::unique_ptr<UavRole>> uavs;
  for (int id = 1; id <= config.scenario.uavs.count; ++id) {
    uavs.push_back(std::make_unique<UavRole>(config, kRunId, id, "random", episodes));
  }
  JournaledRole journaled_bs(bs, scratch / "bs.journal");
  JournaledRole journaled_env(env, scratch / "env.journal");
  std::vector<const Role*> watched{&journaled_bs, &journaled_env};
  for (auto& u : uavs) watched.push_back(u.get());
  Tap tap(watched);
  InProcessBus bus;
  bus.add(tap);
  for (auto& u : uavs) bus.add(*u);
  bus.add(journaled_bs);
  bus.add(journaled_env);
  bus.run();
  out.samples = std::move(tap.seen);
  if (bs.saves_state()) out.snapshot = bs.save_state();
  out.bs_journal = read_file(scratch / "bs.journal");
  out.env_journal = read_file(scratch / "env.journal");
  return out;
}

// The journal's records as pieces of kind byte + payload.
std::string journal_records(const fs::path& scratch, std::string_view journal) {
  const fs::path file = scratch / "copy.journal";
  write_file(file, journal);
  std::string pieces;
  for (const JournalRecord& r : read_journal(file).records) {
    append_piece(pieces, std::string(1, static_cast<char>(r.kind)) + r.payload);
  }
  return pieces;
}

void write_samples(const fs::path& dir, const std::string& prefix,
                   const std::vector<Message>& samples) {
  const dds::MessageCodec codec;
  std::string bytes;
  bool first_of_topic[kTopicCount] = {};
  for (const Message& m : samples) {
    if (first_of_topic[m.index()]) continue;
    first_of_topic[m.index()] = true;
    codec.encode(m, bytes);
    std::string piece;
    append_piece(piece, bytes);
    const std::string topic = topic_name(topic_of(m));  // "skyweave/slot", ...
    write_file(dir / (prefix + "-" + topic.substr(topic.find('/') + 1)), piece);
  }
  // Runs of 12 consecutive samples: a slot's exchange, in order.
  constexpr std::size_t kRun = 12;
  for (std::size_t start = 0, n = 0; start < samples.size() && n < 6;
       start += samples.size() / 6 + 1, ++n) {
    std::string pieces;
    for (std::size_t k = start; k < samples.size() && k < start + kRun; ++k) {
      codec.encode(samples[k], bytes);
      append_piece(pieces, bytes);
    }
    write_file(dir / (prefix + "-run" + std::to_string(n)), pieces);
  }
}

void write_configs(const fs::path& source, const fs::path& dir) {
  for (const char* folder : {"configs", "experiments"}) {
    for (const auto& entry : fs::directory_iterator(source / folder)) {
      if (entry.path().extension() == ".yaml") {
        write_file(dir / entry.path().filename(), read_file(entry.path()));
      }
    }
  }
  // YAML, then NUL-separated overrides (config_fuzz.cc).
  using namespace std::string_literals;
  write_file(dir / "overrides",
             "uavs:\n  count: 2\n\0uavs.count=4\0bs.position=[0, 0]\0"s
             "learn.algo=bo_maddpg\0learn.actor_hidden=[16]"s);
  write_file(dir / "waypoints",
             "policy:\n  waypoints: [[[0, 0], [100, 100]], [[-50, 20]]]\n"
             "gus:\n  positions: [[1, 2], [3, 4]]\nuavs:\n  start: random\n");
}

}  // namespace
}  // namespace skyweave::fuzz

int main(int argc, char** argv) {
  using namespace skyweave;
  using namespace skyweave::fuzz;
  if (argc != 3) {
    std::cerr << "usage: seed_corpus SOURCE OUT\n";
    return 2;
  }
  const fs::path source = argv[1], out = argv[2], scratch = out / "scratch";
  const Config plain = small_config(false), learning = small_config(true);
  const RunOutput learned = run(learning, 2, scratch);
  const RunOutput scripted = run(plain, 1, scratch);

  write_samples(out / "sample", "learning", learned.samples);
  write_samples(out / "sample", "scripted", scripted.samples);

  const fs::path framed = scratch / "checkpoint.bin";
  learn::write_framed_file(framed, learned.checkpoint);
  write_file(out / "checkpoint" / "file", '\0' + read_file(framed));
  write_file(out / "checkpoint" / "payload", '\1' + std::string(as_chars(learned.checkpoint)));
  write_file(out / "checkpoint" / "snapshot", '\2' + std::string(as_chars(learned.snapshot)));

  write_file(out / "journal" / "bs-file", '\0' + learned.bs_journal);
  write_file(out / "journal" / "env-file", '\0' + scripted.env_journal);
  write_file(out / "journal" / "bs-records", '\1' + journal_records(scratch, learned.bs_journal));
  write_file(out / "journal" / "env-records",
             '\1' + journal_records(scratch, scripted.env_journal));

  write_configs(source, out / "config");
  fs::remove_all(scratch);
  std::cout << "seed corpora in " << out.string() << ": " << learned.samples.size() << " + "
            << scripted.samples.size() << " samples, checkpoint of " << learned.checkpoint.size()
            << " bytes, BS snapshot of " << learned.snapshot.size() << " bytes\n";
  return 0;
}
