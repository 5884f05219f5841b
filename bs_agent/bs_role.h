// The BS role over the port (docs/model.md, docs/protocol.md): gathers the UAVs' status reports,
// runs the network formation and publishes Phi(t) for the slot. lockstep: forms when every UAV's
// report of the slot is in. realtime: forms as soon as every report of the slot is in, or at half
// the slot (`clock.slot_ms` / 2 after the slot start) on its latest view (a missing report = the
// BS's last view of that UAV); formations on reports older than the slot are counted, and the age
// of every report it formed on is measured (ms, slots).
//
// Learning runs: the BS also trains (trainer.h) on the UAVs' experience reports, publishes every
// UAV's policy at start (the initial weights, or the resumed ones) and at each sync point, and
// hands a checkpoint payload to its sink every `learn.checkpoint_every` training episodes and at
// the end. It finishes once the run has ended AND every training transition is trained on (the
// last reports may arrive after the env's end of run). Given a way to be woken (set_wake: over
// DDS), it trains on a thread of its own (training_worker.h) and publishes what the training
// produced as a deadline due at once; otherwise in the event of the report.
//
// Snapshots (port.h): at each of those checkpoints the BS's whole state (the trainer's, the
// formation in force, the reports it holds, its counters) can be saved, so that a restarted BS
// restores it and replays only the journal's tail (bs_role_state.cc).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bs_agent/formation_service.h"
#include "bs_agent/trainer.h"
#include "bs_agent/training_worker.h"
#include "common/io/config.h"
#include "common/protocol/gate.h"
#include "common/protocol/validate.h"
#include "common/transport/port.h"
#include "common/util/reservoir.h"

namespace skyweave {

class BsRole final : public Role {
 public:
  // Where checkpoints go (the process writes the file); `train_episodes` done at that point.
  using CheckpointSink =
      std::function<void(std::span<const std::uint8_t> payload, int train_episodes)>;

  // `episodes`: the run's training episodes. `resume`: a checkpoint payload to continue from.
  BsRole(const Config& config, std::string run_id, int episodes = 1, CheckpointSink sink = {},
         std::span<const std::uint8_t> resume = {});

  std::string name() const override { return "bs"; }
  TopicSet subscriptions() const override {
    return topic_bit(Topic::kSlot) | topic_bit(Topic::kStatus) |
           (trainer_ ? topic_bit(Topic::kExperience) : 0);
  }
  void start(Port& out) override;
  void on_message(const Message& m, Port& out) override;
  std::optional<TimeNs> next_deadline() const override;
  void on_deadline(TimeNs now, Port& out) override;
  bool finished() const override { return finished_; }
  void set_wake(std::function<void()> wake) override;
  void after_replay(Port& out) override;
  std::string waiting_for() const override;
  std::uint64_t progress() const override { return progress_; }

  // The bytes of the weights of one policy broadcast (every UAV's networks as floats, headers
  // included; 0 without learning).
  std::size_t policy_broadcast_bytes() const;

  bool saves_state() const override { return trainer_.has_value(); }
  bool snapshot_due() const override;
  std::vector<std::uint8_t> save_state() const override;
  void restore_state(std::span<const std::uint8_t> state) override;

 private:
  struct Report {
    UavStatus status;
    SlotId slot;
    TimeNs sent_ns = 0;
    bool present = false;
  };
  void on_slot(const msg::SlotStart& s, Port& out);
  void on_status(const msg::Status& s, Port& out);
  void on_experience(const msg::Experience& e, Port& out);
  std::vector<msg::Policy> current_policies() const;  // every UAV's, of the trainer as it is
  void publish_policies(Port& out);
  // Publishes and records what the training produced so far.
  void take_outcomes(Port& out);
  void maybe_finish(Port& out);
  bool all_reports_of(SlotId id) const;
  void decide(SlotId id, Port& out);
  SlotId next_to_decide() const;
  // Realtime: when the BS forms on the view it has (half the slot), while that is still to do.
  std::optional<TimeNs> formation_deadline() const;

  const Config& config_;
  std::string run_id_;
  SampleRules rules_;
  FormationService formation_;
  std::vector<Report> view_;  // newest report per UAV, index i-1 (what it forms on)
  // Lockstep: the reports of each slot that may come next, index i-1, until one set is complete.
  std::map<SlotId, std::vector<std::optional<Report>>> candidates_;
  std::optional<SlotId> decided_;  // last slot a formation was published for
  SlotId first_{};                 // the run's first slot (a resumed run starts later)
  std::optional<SlotId> current_;  // realtime: the slot the env announced last
  TimeNs slot_start_ns_ = 0;
  // Of every report formed on; the same seed keeps the same reports' two ages.
  Reservoir report_age_ms_{kFigureSample, 2};
  Reservoir report_age_slots_{kFigureSample, 2};
  std::uint64_t stale_formations_ = 0;
  RejectCounter rejects_;
  std::optional<Trainer> trainer_;
  std::optional<TrainingWorker> training_;  // runs trainer_, when there is one
  // The policies of the last sync point (or the start): sent again after a replay.
  std::vector<msg::Policy> policies_;
  int train_episodes_ = 0;  // as of the last outcome taken
  int episodes_;
  CheckpointSink sink_;
  bool run_ended_ = false;
  bool finished_ = false;
  bool snapshot_due_ = false;   // the last event ended a checkpoint's episode
  std::uint64_t progress_ = 0;  // samples handled and not rejected (not in the snapshot)
};

}  // namespace skyweave
