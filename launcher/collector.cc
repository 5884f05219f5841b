#include "launcher/collector.h"

#include <algorithm>
#include <optional>

#include "common/io/csv.h"
#include "common/protocol/learning.h"
#include "common/protocol/metrics.h"
#include "common/protocol/records.h"
#include "common/transport/topology.h"

namespace skyweave {

Collector::Collector(const Config& config, RunDirectory& run, CollectorOptions options)
    : config_(config),
      run_(run),
      options_(std::move(options)),
      episodes_csv_(prepare(run, "episodes.csv", episodes_csv_header(config.scenario.uavs.count),
                            options_.resumed_after)),
      slots_csv_(prepare(run, "slots.csv", slots_csv_header(), options_.resumed_after)),
      rules_(sample_rules(config, options_.run_id)) {
  if (options_.resumed_after < 0) {
    run_.write_file("config.yaml", to_yaml(config_));
  } else {
    // The summary of a resumed run covers the whole run, the episodes before the checkpoint too.
    episodes_ =
        read_episode_rows((run.path() / "episodes.csv").string(), config_.scenario.uavs.count);
  }
  if (config_.learn.eval_every > 0) {
    eval_csv_.emplace(prepare(run, "eval.csv", eval_csv_header(), options_.resumed_after));
    // Its `episode` is eval.csv's, so a resumed run cuts both back to the same evaluations.
    eval_slots_csv_.emplace(
        prepare(run, "eval_slots.csv", eval_slots_csv_header(), options_.resumed_after));
  }
  if (uavs_arbitrate(config_)) {
    decisions_csv_.emplace(
        prepare(run, "decisions.csv", decisions_csv_header(), options_.resumed_after));
  }
  if (options_.progress) progress_.emplace(options_.episodes);
  for (const Participant& p : swarm_topology(config_.scenario.uavs.count)) {
    if (p.name != name()) sources_.push_back(p.name);
  }
}

std::filesystem::path Collector::prepare(RunDirectory& run, const std::string& name,
                                         const std::string& header, int resumed_after) {
  // A run that starts over (resumed after 0 episodes) may have been killed before the file was.
  if (resumed_after <= 0) {
    run.write_file(name, header);
  } else {
    run.keep_rows_before_episode(name, resumed_after);
  }
  return run.path() / name;
}

void Collector::on_message(const Message& m, Port&) {
  const auto* metrics = std::get_if<msg::Metrics>(&m);
  if (!metrics || finished_) return;
  // Validated like every sample from another process; the final figures only from a role of the
  // run (the rows only from the env, validate.h).
  if (const Rejection why = validate(*metrics, rules_)) return rejects_.reject(*why);
  if (std::find(sources_.begin(), sources_.end(), metrics->source().to_string()) ==
      sources_.end()) {
    return rejects_.reject("wrong_source");
  }
  if (metrics->kind() != msg::MetricsKind::FINAL) {
    std::uint32_t& last = last_seq_[metrics->source().to_string()];
    if (metrics->seq() <= last) {
      ++duplicates_;
      return;
    }
    last = metrics->seq();
  } else if (finals_.count(metrics->source().to_string())) {
    return;
  }
  ++progress_count_;
  switch (metrics->kind()) {
    case msg::MetricsKind::SLOT:
      return on_slot_rows(*metrics);
    case msg::MetricsKind::EPISODE:
      return on_episode(*metrics);
    case msg::MetricsKind::FINAL:
      return on_final(*metrics);
    case msg::MetricsKind::EVAL_EPISODE:
      return on_eval_episode(*metrics);
    case msg::MetricsKind::EVAL_SLOT:
      return on_eval_slot_rows(*metrics);
  }
}

void Collector::on_slot_rows(const msg::Metrics& m) {
  // Every UAV's row of one or more consecutive slots, each row naming its slot.
  std::optional<std::uint32_t> slot;
  for (const msg::SlotRow& row : m.rows()) {
    if (row.slot() != slot) ++slots_;
    slot = row.slot();
    const SlotRecord record = slot_record(row);
    append_slot_row(static_cast<int>(m.episode()), static_cast<int>(row.slot()), record, rows_);
    if (decisions_csv_) {
      append_decision_row(
          static_cast<int>(m.episode()), static_cast<int>(row.slot()), record,
          {row.actor_ax(), row.actor_ay(), row.bo_ax(), row.bo_ay(), row.q_actor(), row.q_bo()},
          decisions_);
    }
  }
}

void Collector::on_episode(const msg::Metrics& m) {
  // The env publishes an episode's slot rows before its episode row on one reliable writer, so
  // this episode's rows are all in rows_.
  slots_csv_.append(rows_);
  rows_.clear();
  if (decisions_csv_) decisions_csv_->append(decisions_);
  decisions_.clear();
  const EpisodeStats e = episode_stats(static_cast<int>(m.episode()), m.episode_row());
  std::string row;
  append_episode_row(e, row);
  episodes_csv_.append(row);
  episodes_.push_back(e);
  if (progress_) {
    progress_->episode_done(static_cast<int>(episodes_.size()), slots_, e.reward_total());
  }
}

void Collector::on_eval_slot_rows(const msg::Metrics& m) {
  if (!eval_slots_csv_) return;
  // An evaluation's episodes come one after the other, each one's rows before its EVAL_EPISODE
  // row (one reliable writer), so the trial is the count of that evaluation's episodes in so far.
  // Its slots are not counted in slots_: summary.json's slots/s is over the training slots.
  const int trial = static_cast<int>(eval_batch_.size());
  for (const msg::SlotRow& row : m.rows()) {
    append_eval_slot_row(static_cast<int>(m.episode()), trial, static_cast<int>(row.slot()),
                         slot_record(row), eval_rows_);
  }
}

void Collector::on_eval_episode(const msg::Metrics& m) {
  if (!eval_csv_) return;
  // Like slots.csv per training episode: the episode's rows in one block, before its summary.
  eval_slots_csv_->append(eval_rows_);
  eval_rows_.clear();
  eval_batch_.push_back(episode_stats(static_cast<int>(m.episode()), m.episode_row()));
  if (static_cast<int>(eval_batch_.size()) < config_.learn.eval_episodes) return;
  std::string row;
  append_eval_row(static_cast<int>(m.episode()), eval_batch_, row);
  eval_csv_->append(row);
  eval_batch_.clear();
}

void Collector::on_final(const msg::Metrics& m) {
  const std::string source = m.source().to_string();
  if (finals_.count(source)) return;
  finals_.insert(source);
  auto& mine = counters_[source];
  for (const msg::Counter& c : m.counters()) mine[c.name().to_string()] += c.value();
  for (const msg::Sample& s : m.samples()) {
    auto& merged = samples_[s.name().to_string()];
    merged.insert(merged.end(), s.values().begin(), s.values().end());
  }
  bool all = true;
  for (const auto& s : sources_) all = all && finals_.count(s);
  if (all) {
    finished_ = true;
    progress_.reset();  // ends the progress line
  }
}

void Collector::add_foreign(const TransportStats& stats) {
  for (int k = 0; k < kTopicCount; ++k) {
    const std::uint64_t n = stats.topics[k].foreign_samples;
    if (n > 0) own_foreign_[topic_name(static_cast<Topic>(k))] += n;
  }
}

std::string Collector::waiting_for() const {
  std::string missing;
  for (const auto& s : sources_) {
    if (!finals_.count(s)) missing += (missing.empty() ? "the final metrics of " : ", ") + s;
  }
  return missing;
}

void Collector::write_summary(bool keep_slot_latency, const std::optional<std::string>& error,
                              const std::vector<Restart>& restarts) {
  RunSummary summary;
  summary.restarts = restarts;
  if (duplicates_ > 0) summary.rejected["duplicate"] += duplicates_;
  for (const auto& [reason, n] : rejects_.counts()) summary.rejected[reason] += n;
  summary.mode = options_.mode;
  summary.clock = config_.clock.mode == ClockMode::kLockstep ? "lockstep" : "realtime";
  summary.uavs = config_.scenario.uavs.count;
  summary.episodes = static_cast<int>(episodes_.size());
  summary.seed = config_.scenario.seed;
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  summary.slots = slots_;
  summary.slot_latency_us =
      keep_slot_latency ? percentiles(samples_["slot_latency_us"]) : std::nullopt;
  summary.error = error;
  summary.report_age_ms = percentiles(samples_["report_age_ms"]);
  summary.report_age_slots = percentiles(samples_["report_age_slots"]);
  summary.policy_lag_slots = percentiles(samples_["policy_lag_slots"]);
  if (options_.mode == "swarm") summary.planner_us = percentiles(samples_["planner_us"]);
  for (const auto& [name, values] : samples_) {
    if (!name.starts_with(kHopLatencyPrefix)) continue;
    if (auto p = percentiles(values))
      summary.hop_latency_us[name.substr(kHopLatencyPrefix.size())] = *p;
  }
  constexpr std::string_view kRejected = "rejected.", kTopic = "topic.", kForeign = "foreign.",
                             kReceived = "received.";
  for (const auto& [topic, n] : own_foreign_) {
    summary.foreign_samples[topic] += n;
    summary.rejected["foreign_writer"] += n;
  }
  double cpu_us = 0, stepped = 0;
  for (const auto& [source, counters] : counters_) {
    for (const auto& [name, value] : counters) {
      if (name.starts_with(kRejected)) summary.rejected[name.substr(kRejected.size())] += value;
      if (name.starts_with(kForeign)) {
        summary.foreign_samples[name.substr(kForeign.size())] += value;
        summary.rejected["foreign_writer"] += value;
      }
      if (name == "rss_kb") {
        summary.rss_mb_max = std::max(summary.rss_mb_max, value / 1024.0);
        // "uav 3" -> "uav": the largest of a role's processes.
        double& role = summary.rss_mb_by_role[source.substr(0, source.find(' '))];
        role = std::max(role, value / 1024.0);
      }
      if (name == "formations_on_stale_reports") summary.formations_on_stale_reports += value;
      if (name == "maddpg_updates") summary.maddpg_updates += value;
      if (name == "transitions_skipped") summary.transitions_skipped += value;
      if (name == "training_thread") summary.training_thread = value != 0;
      if (name == "lost_uav_slots") summary.lost_uav_slots += value;
      if (name == "stranded_bits_max")
        summary.stranded_bits_max = std::max(summary.stranded_bits_max, value);
      if (name == "stepping_cpu_us") cpu_us += static_cast<double>(value);
      if (name == "slots_stepped") stepped += static_cast<double>(value);
      if (name == "stepping_us" && options_.mode == "swarm") summary.stepping_s = value / 1e6;
      // topic.NAME.messages / topic.NAME.bytes (received. likewise), NAME containing a '/'.
      const auto count_into = [&](std::string_view prefix, auto& topics) {
        const std::size_t dot = name.rfind('.');
        auto& entry = topics[name.substr(prefix.size(), dot - prefix.size())];
        (name.ends_with(".bytes") ? entry.second : entry.first) += value;
      };
      if (name.starts_with(kTopic)) count_into(kTopic, summary.topics);
      if (name.starts_with(kReceived)) count_into(kReceived, summary.received[source]);
    }
  }
  if (cpu_us > 0 && stepped > 0) summary.cpu_us_per_slot = cpu_us / stepped;
  summary.udp_receive_buffer_errors = udp_receive_buffer_errors_;
  run_.write_file("summary.json", summary_json(summary, episodes_));
}

}  // namespace skyweave
