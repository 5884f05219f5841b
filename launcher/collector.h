// The launcher's role (docs/outputs.md): gathers the metrics topic into the run directory.
// slots.csv and episodes.csv grow episode by episode, eval_slots.csv evaluation episode by
// evaluation episode and eval.csv evaluation by evaluation (whole blocks, never a torn line), the
// FINAL figures of every process go into summary.json when the last one is in. Run in-process by
// `skyweave sim` and over DDS by `skyweave swarm`, so both write the very same bytes.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/io/run_directory.h"
#include "common/io/summary.h"
#include "common/protocol/validate.h"
#include "common/transport/dds/transport_stats.h"
#include "common/transport/port.h"
#include "launcher/progress.h"

namespace skyweave {

struct CollectorOptions {
  std::string mode;  // sim | swarm
  int episodes = 1;
  bool progress = true;
  // A resumed run (`--resume`): the training episodes already done. The run directory's files are
  // kept up to them and continued (0: written afresh, config.yaml kept); -1 = a new run.
  int resumed_after = -1;
  std::string run_id = "sim";  // the run id every metrics sample must carry
};

class Collector final : public Role {
 public:
  // Writes config.yaml and the CSV headers into `run` right away (a resumed run: cuts the CSVs
  // back to the episodes before the checkpoint instead).
  Collector(const Config& config, RunDirectory& run, CollectorOptions options);

  std::string name() const override { return "launcher"; }
  TopicSet subscriptions() const override { return topic_bit(Topic::kMetrics); }
  void start(Port&) override {}
  void on_message(const Message& m, Port& out) override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;
  std::uint64_t progress() const override { return progress_count_; }

  // The counters of every FINAL sample, by source ("env" -> "rejected.stale_slot" -> 3).
  const std::map<std::string, std::map<std::string, std::uint64_t>>& counters() const {
    return counters_;
  }
  // The foreign samples the launcher's own transport dropped (TransportStats), for the summary.
  void add_foreign(const TransportStats& stats);
  // swarm: the host's UDP receive-buffer drops during the run (host_udp.h), for the summary.
  void set_udp_receive_buffer_errors(std::uint64_t n) { udp_receive_buffer_errors_ = n; }
  // Called by the runner once every role finished: writes summary.json.
  // `error`: the run failed; the summary covers the episodes it finished.
  void write_summary(bool keep_slot_latency = true,
                     const std::optional<std::string>& error = std::nullopt,
                     const std::vector<Restart>& restarts = {});

 private:
  // The CSV `name` ready to be appended to: a new file with its header, or a resumed run's cut
  // back.
  static std::filesystem::path prepare(RunDirectory& run, const std::string& name,
                                       const std::string& header, int resumed_after);
  void on_slot_rows(const msg::Metrics& m);
  void on_episode(const msg::Metrics& m);
  void on_eval_slot_rows(const msg::Metrics& m);
  void on_eval_episode(const msg::Metrics& m);
  void on_final(const msg::Metrics& m);

  const Config& config_;
  RunDirectory& run_;
  CollectorOptions options_;
  RunDirectory::AppendFile episodes_csv_;
  RunDirectory::AppendFile slots_csv_;
  std::optional<RunDirectory::AppendFile> eval_csv_;        // runs with evaluations only
  std::optional<RunDirectory::AppendFile> eval_slots_csv_;  // the same
  std::optional<RunDirectory::AppendFile> decisions_csv_;   // BO-MADDPG runs only
  std::string decisions_;                                   // this episode's decisions.csv rows
  std::vector<EpisodeStats> eval_batch_;                    // the evaluation in progress
  std::string eval_rows_;  // this evaluation episode's eval_slots.csv rows
  std::string rows_;       // this episode's slots.csv rows
  std::vector<EpisodeStats> episodes_;
  long long slots_ = 0;
  std::optional<Progress> progress_;
  std::set<std::string> finals_;
  // Metrics.seq of the last rows or episode sample written, per source: a restarted role sends
  // its last ones again, and they are dropped (counted as rejected `duplicate`).
  std::map<std::string, std::uint32_t> last_seq_;
  std::uint64_t duplicates_ = 0;
  std::map<std::string, std::map<std::string, std::uint64_t>> counters_;
  std::map<std::string, std::vector<double>> samples_;  // merged over sources
  std::vector<std::string> sources_;  // every role of the run: their FINAL metrics complete it
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();  // wall_s
  std::optional<std::uint64_t> udp_receive_buffer_errors_;
  bool finished_ = false;
  SampleRules rules_;
  RejectCounter rejects_;  // metrics samples refused (validate.h), for summary.json
  std::map<std::string, std::uint64_t> own_foreign_;  // by topic: add_foreign
  std::uint64_t progress_count_ = 0;                  // samples that went into a file
};

}  // namespace skyweave
