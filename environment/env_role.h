// The environment role over the port (docs/model.md, docs/protocol.md): publishes every UAV's
// observation of each slot (and, in realtime, the slot's start), collects the UAVs' actions and the
// BS's formation for that slot, steps the model and publishes the slot's rows on the metrics topic.
// lockstep: steps when every action and the formation of the slot are in; realtime: steps at the
// slot deadline (`clock.slot_ms`) with what arrived (a missing action = hover, which the UAV's next
// observation reports as missed; a missing formation = the last one; a UAV silent for
// `clock.lost_ms` is lost, lost_uavs.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/model/episode_stats.h"
#include "common/protocol/episode_schedule.h"
#include "common/protocol/gate.h"
#include "common/protocol/learning.h"
#include "common/protocol/validate.h"
#include "common/transport/port.h"
#include "common/util/reservoir.h"
#include "environment/environment.h"
#include "environment/lost_uavs.h"

namespace skyweave {

// Learning runs (learn.algo): every observation carries the features o_i; a training episode ends
// with a terminal observation (slot = the number of slots stepped, done = true) that completes the
// UAVs' last transitions; evaluation episodes (EpisodeSchedule) send their slot rows as EVAL_SLOT
// instead of SLOT and end with an EVAL_EPISODE row instead of an EPISODE row.
class EnvRole final : public Role {
 public:
  // `episodes` training episodes; `first_episode`: the wire episode to start at (a resumed run).
  EnvRole(const Config& config, std::string run_id, int episodes, int first_episode = 0);

  std::string name() const override { return "env"; }
  TopicSet subscriptions() const override {
    return topic_bit(Topic::kAction) | topic_bit(Topic::kFormation);
  }
  void start(Port& out) override;
  void on_message(const Message& m, Port& out) override;
  std::optional<TimeNs> next_deadline() const override;
  void on_deadline(TimeNs now, Port& out) override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;
  std::uint64_t progress() const override { return progress_; }

  const RejectCounter& rejects() const { return rejects_; }

 private:
  void on_action(const msg::UavAction& a, Port& out);
  void on_formation(const msg::FormationUpdate& f, Port& out);
  void begin_slot(Port& out);
  void try_step(Port& out);
  void step(Port& out);
  void end_run(Port& out);
  void publish_observations(bool done, Port& out);
  // Adds the slot's rows of slots.csv (and decisions.csv) or, in an evaluation episode, of
  // eval_slots.csv, with the formation scores in force, to rows_; publish_rows sends what rows_
  // holds. The rows go out in batches of rows_per_sample_ (every UAV's row of up to 64 slots) and
  // at the end of each episode: one sample per slot cost the launcher a wake-up and the env a
  // write every slot (some 12 % of the slot's floor, docs/performance.md "The swarm over Fast
  // DDS"), and the collector writes slots.csv per finished episode only, so a crash loses no more.
  void add_slot_rows(SlotId id, const std::vector<msg::ActionSource>& sources);
  void publish_rows(Port& out);
  void start_episode();
  SlotId current() const {
    return {static_cast<std::uint32_t>(episode_), static_cast<std::uint32_t>(env_.state().slot)};
  }

  const Config& config_;
  std::string run_id_;
  SampleRules rules_;
  EpisodeSchedule schedule_;
  int first_episode_;
  Environment env_;
  int episode_ = 0;  // on the wire: training and evaluation episodes alike
  EpisodePlan plan_;
  EpisodeStats stats_;
  std::vector<std::optional<msg::UavAction>> actions_;  // this slot's, index i-1
  std::vector<bool> missed_;  // whether the last step lacked UAV i's action (Observation.missed)
  LostUavs lost_;
  std::optional<msg::FormationUpdate> formation_;  // this slot's, as it arrived
  std::optional<Formation> checked_formation_;     // the same, read and checked once
  msg::FormationUpdate last_formation_;            // realtime fallback and scores
  SlotId last_formation_slot_{};
  bool have_formation_ = false;
  TimeNs slot_start_ns_ = 0;
  TimeNs run_start_ns_ = 0;
  Reservoir slot_latency_us_{kFigureSample, 1};  // of every slot stepped
  msg::Metrics rows_;                            // SLOT rows not yet published
  std::size_t rows_per_sample_;    // N rows a slot, at most 64 slots and 1024 rows (the IDL bound)
  std::uint32_t metrics_seq_ = 0;  // Metrics.seq of the last rows or episode sample
  RejectCounter rejects_;
  bool finished_ = false;
  std::uint64_t progress_ = 0;  // samples handled and not rejected
};

}  // namespace skyweave
