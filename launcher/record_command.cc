#include "launcher/record_command.h"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/io/config.h"
#include "common/transport/dds/recorder.h"
#include "common/transport/topology.h"
#include "launcher/common_options.h"
#include "launcher/supervisor.h"

namespace skyweave {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(50);
// After the last process's final metrics: how long the run's writers may take to go away (they
// wait for the acknowledgement of their last samples first).
constexpr auto kEndGrace = std::chrono::seconds(5);

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

// What to join: the run's configuration, id and XML profile.
struct RunToJoin {
  Config config;
  std::string run_id;
  std::string dds_profile;
};

nlohmann::json read_json_file(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// A swarm writes run.json and config.yaml (each whole, by rename) before it starts any process:
// wait for them, so the recorder can be started together with the swarm.
RunToJoin run_from_directory(const RecordOptions& o, const InterruptFlag& interrupt) {
  const fs::path dir = o.run_dir, run_json = dir / "run.json", config = dir / "config.yaml";
  const auto give_up = Clock::now() + seconds(o.discovery_timeout_s);
  while (!fs::exists(run_json) || !fs::exists(config)) {
    if (interrupt.requested()) throw std::runtime_error("record: interrupted");
    if (Clock::now() >= give_up) {
      throw std::runtime_error("record: no " + run_json.string() + " and " + config.string() +
                               " after " + seconds_text(o.discovery_timeout_s) +
                               " s (--discovery-timeout): is a swarm writing to " + dir.string() +
                               "?");
    }
    std::this_thread::sleep_for(kPoll);
  }
  const nlohmann::json record = read_json_file(run_json);
  if (!record.is_object() || !record.contains("run_id") || !record["run_id"].is_string()) {
    throw std::runtime_error("record: " + run_json.string() + " names no run_id");
  }
  RunToJoin run{load_config(config.string(), o.sets), record["run_id"].get<std::string>(),
                o.dds_profile};
  // The run's own XML profile (the same transports), unless --dds-profile names another.
  const auto& dds = record.contains("dds") ? record["dds"] : nlohmann::json();
  if (run.dds_profile.empty() && dds.is_object() && dds.contains("profile_file") &&
      dds["profile_file"].is_string()) {
    run.dds_profile = dds["profile_file"].get<std::string>();
  }
  return run;
}

RunToJoin run_to_join(const RecordOptions& o, const InterruptFlag& interrupt) {
  if (o.run_dir.empty() == o.config.empty()) {
    throw std::invalid_argument("record: give either --run DIR or --config FILE with --run-id");
  }
  if (!o.run_dir.empty()) {
    if (!o.run_id.empty())
      throw std::invalid_argument("record: --run-id goes with --config; --run reads it");
    return run_from_directory(o, interrupt);
  }
  if (o.run_id.empty()) throw std::invalid_argument("record: --config needs the run's --run-id");
  RunToJoin run{load_config(o.config, o.sets), o.run_id, o.dds_profile};
  // Roles started by hand take dds.discovery auto as simple discovery (docs/protocol.md).
  if (run.config.dds.discovery == "auto") run.config.dds.discovery = "simple";
  return run;
}

// The samples as they arrive, one JSON object a line, and what the end of the run needs.
class SampleFile {
 public:
  explicit SampleFile(const fs::path& path) : out_(path) {
    if (!out_) throw std::runtime_error("record: cannot write " + path.string());
  }

  void add(dds::RecordedSample&& sample) {
    nlohmann::ordered_json line;
    line["topic"] = topic_name(sample.topic);
    line["source_ns"] = sample.source_ns;
    line["data"] = std::move(sample.data);
    std::lock_guard lock(mutex_);
    out_ << line.dump() << '\n';
    counts_[static_cast<int>(sample.topic)] += 1;
    const auto& data = line["data"];
    if (sample.topic == Topic::kMetrics && data.value("kind", "") == "FINAL") {
      finals_.insert(data.value("source", ""));
      last_final_ = Clock::now();
    }
  }

  std::size_t finals() const {
    std::lock_guard lock(mutex_);
    return finals_.size();
  }
  Clock::time_point last_final() const {
    std::lock_guard lock(mutex_);
    return last_final_;
  }
  std::string counts_text() const {
    std::lock_guard lock(mutex_);
    std::string text;
    std::uint64_t all = 0;
    for (int k = 0; k < kTopicCount; ++k) {
      all += counts_[k];
      if (counts_[k] == 0) continue;
      text += std::string(text.empty() ? "" : ", ") + topic_name(static_cast<Topic>(k)) + " " +
              std::to_string(counts_[k]);
    }
    return std::to_string(all) + " samples" + (text.empty() ? "" : " (" + text + ")");
  }
  void close() {
    std::lock_guard lock(mutex_);
    out_.close();
    if (!out_) throw std::runtime_error("record: writing the samples failed");
  }

 private:
  mutable std::mutex mutex_;
  std::ofstream out_;
  std::array<std::uint64_t, kTopicCount> counts_{};
  std::set<std::string> finals_;
  Clock::time_point last_final_;
};

}  // namespace

void run_record(const RecordOptions& o) {
  if (o.out.empty()) throw std::invalid_argument("record: --out FILE is required");
  const fs::path out = o.out, partial = o.out + ".tmp";
  if (fs::exists(out)) {
    throw std::invalid_argument("record: --out " + o.out +
                                " exists; a recording never overwrites another");
  }
  if (!(o.discovery_timeout_s > 0))
    throw std::invalid_argument("record: --discovery-timeout must be > 0");
  InterruptFlag interrupt;
  const RunToJoin run = run_to_join(o, interrupt);
  const DdsConfig& dds = run.config.dds;
  if (dds.endpoint_discovery == "static") {
    throw std::invalid_argument(
        "record: run " + run.run_id +
        " has dds.endpoint_discovery static (what auto becomes in a swarm with hub discovery "
        "and no extra readers): its processes tell only each other of their readers and "
        "writers, and a recorder's would never match; record a swarm started with --set "
        "dds.extra_readers=1 (which also waits for the recorder before the first slot) or "
        "dds.endpoint_discovery simple");
  }
  const int uavs = run.config.scenario.uavs.count;
  // env, bs and every UAV send their final metrics last (the collector sends none).
  const std::size_t processes = static_cast<std::size_t>(uavs) + 2;

  SampleFile file(partial);
  const dds::RecorderOptions recorder_options{dds, run.dds_profile, run.run_id,
                                              static_cast<int>(swarm_topology(uavs).size())};
  std::optional<dds::Recorder> joined;
  try {
    joined.emplace(recorder_options,
                   [&](dds::RecordedSample&& sample) { file.add(std::move(sample)); });
  } catch (...) {
    fs::remove(partial);  // nothing was recorded: leave nothing behind
    throw;
  }
  dds::Recorder& recorder = *joined;
  spdlog::info("record: run {} on DDS domain {}, discovery {}: joined as a recorder", run.run_id,
               dds.domain, dds.discovery);
  if (dds.extra_readers == 0) {
    spdlog::warn(
        "record: the run has dds.extra_readers 0: it does not wait for this recorder, and what it "
        "wrote before the recorder matched is lost");
  }

  std::string failure;
  const auto start = Clock::now();
  // When the writers went away (not std::optional: GCC 12 -O3 warns of its use as uninitialized).
  bool writers_went = false;
  Clock::time_point writers_gone{};
  bool matched_once = false;
  for (;; std::this_thread::sleep_for(kPoll)) {
    if (interrupt.requested()) {
      failure = "interrupted by " + signal_name(interrupt.signal_number());
      break;
    }
    const int matched = recorder.matched_writers();
    matched_once = matched_once || matched > 0;
    if (file.finals() >= processes) {
      if (matched == 0 || Clock::now() - file.last_final() >= kEndGrace) break;
      continue;
    }
    if (!matched_once && Clock::now() - start >= seconds(o.discovery_timeout_s)) {
      failure = "no writer of run " + run.run_id + " matched after " +
                seconds_text(o.discovery_timeout_s) + " s on DDS domain " +
                std::to_string(dds.domain) + " (discovery " + dds.discovery + ")";
      break;
    }
    // Writers gone before every final metrics: the run ended early (or died).
    if (matched_once && matched == 0) {
      if (!writers_went) {
        writers_went = true;
        writers_gone = Clock::now();
      }
      if (Clock::now() - writers_gone >= kEndGrace) {
        failure = "the run's writers went away after the final metrics of " +
                  std::to_string(file.finals()) + " of its " + std::to_string(processes) +
                  " processes";
        break;
      }
    } else {
      writers_went = false;
    }
  }
  file.close();
  fs::rename(partial, out);
  spdlog::info("record: run {}: {} in {}", run.run_id, file.counts_text(), o.out);
  if (recorder.other_run_samples() > 0) {
    spdlog::warn("record: {} samples of other runs on the domain were left out",
                 recorder.other_run_samples());
  }
  if (!failure.empty()) throw std::runtime_error("record stopped: " + failure);
}

void add_record(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<RecordOptions>();
  CLI::App* cmd = app.add_subcommand(
      "record", "join a run over DDS and write every sample of its topics to a JSON lines file");
  cmd->add_option("--run", o->run_dir,
                  "a swarm's run directory: its run.json and config.yaml say what to join "
                  "(waits for them)");
  cmd->add_option("--config", o->config, "the run's configuration (roles started by hand)");
  cmd->add_option("--run-id", o->run_id, "the run's id (with --config)");
  cmd->add_option("--set", o->sets, "override a config key, KEY=VALUE");
  cmd->add_option("--out", o->out, "the JSON lines file to write (must not exist)")->required();
  cmd->add_option("--dds-profile", o->dds_profile,
                  "Fast DDS XML profiles file (default: the run's, from run.json)");
  cmd->add_option("--discovery-timeout", o->discovery_timeout_s,
                  "seconds to wait for the run's files and for its first writer");
  commands.add(cmd, [o] {
    run_record(*o);
    std::cout << "record file: " << o->out << "\n";
    return 0;
  });
}

}  // namespace skyweave
