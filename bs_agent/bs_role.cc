#include "bs_agent/bs_role.h"

#include <algorithm>

#include "common/protocol/formation_msg.h"
#include "common/protocol/metrics.h"
#include "common/protocol/validate.h"
#include "common/transport/topology.h"

namespace skyweave {

BsRole::BsRole(const Config& config, std::string run_id, int episodes, CheckpointSink sink,
               std::span<const std::uint8_t> resume)
    : config_(config),
      run_id_(std::move(run_id)),
      rules_(sample_rules(config, run_id_)),
      formation_(config.scenario),
      view_(config.scenario.uavs.count),
      episodes_(episodes),
      sink_(std::move(sink)) {
  if (config.learn.learns()) {
    trainer_.emplace(config, episodes);
    if (!resume.empty()) {
      trainer_->restore(resume, "resume checkpoint");
      first_ = {static_cast<std::uint32_t>(trainer_->start().episode), 0};
    }
    train_episodes_ = trainer_->train_episodes();
    training_.emplace(*trainer_, config, run_id_);
  }
}

void BsRole::set_wake(std::function<void()> wake) {
  if (training_) training_->run_in_background(std::move(wake));
}

void BsRole::start(Port& out) {
  if (trainer_) publish_policies(out);
}

std::vector<msg::Policy> BsRole::current_policies() const {
  std::vector<msg::Policy> out;
  for (int i = 1; i <= config_.scenario.uavs.count; ++i)
    out.push_back(trainer_->policy(i, run_id_));
  return out;
}

std::size_t BsRole::policy_broadcast_bytes() const {
  if (!trainer_) return 0;
  std::size_t bytes = 0;
  for (const msg::Policy& p : current_policies()) {
    bytes += sizeof(float) * (p.actor().size() + p.critic().size());
  }
  return bytes;
}

void BsRole::publish_policies(Port& out) {
  policies_ = current_policies();
  for (const msg::Policy& p : policies_) out.publish(p);
}

void BsRole::on_message(const Message& m, Port& out) {
  snapshot_due_ = false;
  if (finished_) return;
  const std::uint64_t rejected = rejects_.total();
  if (const auto* s = std::get_if<msg::SlotStart>(&m)) on_slot(*s, out);
  if (const auto* s = std::get_if<msg::Status>(&m)) on_status(*s, out);
  if (const auto* e = std::get_if<msg::Experience>(&m)) on_experience(*e, out);
  if (rejects_.total() == rejected) ++progress_;
}

void BsRole::on_experience(const msg::Experience& e, Port& out) {
  if (const Rejection why = validate(e, rules_)) return rejects_.reject(*why);
  training_->submit(e);
  take_outcomes(out);
  maybe_finish(out);
}

void BsRole::take_outcomes(Port& out) {
  for (TrainingWorker::Outcome& o : training_->take()) {
    train_episodes_ = o.train_episodes;
    if (o.rejected) {
      rejects_.reject(*o.rejected);
      continue;
    }
    if (!o.policies.empty()) {
      policies_ = std::move(o.policies);
      for (const msg::Policy& p : policies_) out.publish(p);
    }
    if (!o.checkpoint.empty()) {
      if (sink_) sink_(o.checkpoint, o.train_episodes);
      snapshot_due_ = true;
    }
  }
}

void BsRole::after_replay(Port& out) {
  if (!training_ || finished_) return;
  // What the training thread produced during the replay went to the replay's port, and the dead
  // process may not have sent it: the policies in force go out again.
  training_->drain();
  take_outcomes(out);
  for (const msg::Policy& p : policies_) out.publish(p);
  maybe_finish(out);
}

bool BsRole::snapshot_due() const {
  return snapshot_due_ && training_ && training_->settled() && trainer_->idle();
}

void BsRole::maybe_finish(Port& out) {
  if (!run_ended_ || (trainer_ && train_episodes_ < episodes_)) return;
  // Every training episode is trained on; what the training thread still does (a report after
  // the last training slot, to be rejected) ends before its trainer is read.
  if (training_) {
    training_->drain();
    take_outcomes(out);
  }
  // The final state, unless checkpoints are off (learn.checkpoint_every 0).
  if (trainer_ && sink_ && config_.learn.checkpoint_every > 0) {
    sink_(trainer_->checkpoint(), trainer_->train_episodes());
  }
  msg::Metrics final = final_metrics(run_id_, "bs", rejects_);
  add_counter(final, "formations_on_stale_reports", stale_formations_);
  if (trainer_) {
    add_counter(final, "maddpg_updates", trainer_->updates());
    add_counter(final, "transitions_skipped", trainer_->skipped());
    add_counter(final, "training_thread", training_->background() ? 1 : 0);
  }
  add_sample(final, "report_age_ms", report_age_ms_.values());
  add_sample(final, "report_age_slots", report_age_slots_.values());
  add_traffic(final, out.traffic());
  out.publish(final);
  finished_ = true;
}

SlotId BsRole::next_to_decide() const {
  if (current_ && config_.clock.mode == ClockMode::kRealtime) return *current_;
  return decided_ ? SlotId{decided_->episode, decided_->slot + 1} : first_;
}

void BsRole::on_slot(const msg::SlotStart& s, Port& out) {
  if (const Rejection why = validate(s, rules_)) return rejects_.reject(*why);
  if (s.run_end()) {
    run_ended_ = true;
    return maybe_finish(out);
  }
  if (config_.clock.mode != ClockMode::kRealtime) return;
  const SlotId id{s.episode(), s.slot()};
  if (current_ && id <= *current_) return rejects_.reject("stale_slot");
  current_ = id;
  slot_start_ns_ = out.now();
  if (all_reports_of(id)) decide(id, out);
}

void BsRole::on_status(const msg::Status& s, Port& out) {
  if (const Rejection why = validate(s, rules_)) return rejects_.reject(*why);
  const SlotId id{s.episode(), s.slot()};
  Report& r = view_[s.uav() - 1];
  // Lockstep takes exactly the slot to decide next (or the first slot of the next episode, when
  // the env ended the episode early); realtime any report newer than the one it holds.
  const SlotId next = next_to_decide();
  const bool realtime = config_.clock.mode == ClockMode::kRealtime;
  if (realtime ? (r.present && id <= r.slot) : (decided_ && id <= *decided_)) {
    return rejects_.reject("stale_slot");
  }
  if (id != next && !(decided_ ? is_successor(*decided_, id) : false) && !(realtime && id < next)) {
    return rejects_.reject("future_slot");
  }
  const Report report{UavStatus{s.uav(),
                                {s.x(), s.y()},
                                s.buffer_bits(),
                                s.energy_j(),
                                s.covered_gu_bits(),
                                s.alive(),
                                std::max<int>(s.hop(), kBaseStation)},
                      id, static_cast<TimeNs>(s.sent_ns()), true};
  if (realtime) {
    r = report;
    if (current_ && (!decided_ || *current_ > *decided_) && all_reports_of(*current_)) {
      decide(*current_, out);
    }
    return;
  }
  // Lockstep: one set of reports per candidate slot, so a sample for the other candidate (a
  // forged first slot of the next episode) cannot displace a real report of the slot awaited.
  auto& set = candidates_[id];
  set.resize(view_.size());
  if (set[s.uav() - 1]) return rejects_.reject("duplicate");
  set[s.uav() - 1] = report;
  for (const auto& part : set) {
    if (!part) return;
  }
  for (std::size_t i = 0; i < view_.size(); ++i) view_[i] = *set[i];
  candidates_.clear();
  decide(id, out);
}

bool BsRole::all_reports_of(SlotId id) const {
  for (const Report& r : view_) {
    if (!r.present || r.slot != id) return false;
  }
  return true;
}

std::optional<TimeNs> BsRole::formation_deadline() const {
  if (config_.clock.mode != ClockMode::kRealtime || !current_) return std::nullopt;
  if (decided_ && *decided_ >= *current_) return std::nullopt;
  return slot_start_ns_ + static_cast<TimeNs>(config_.clock.slot_ms * 0.5e6);
}

std::optional<TimeNs> BsRole::next_deadline() const {
  if (finished_) return std::nullopt;
  // What the training thread produced is due at once.
  if (training_ && training_->has_outcomes()) return TimeNs{0};
  return formation_deadline();
}

void BsRole::on_deadline(TimeNs now, Port& out) {
  snapshot_due_ = false;
  if (finished_) return;
  if (training_) {
    take_outcomes(out);
    maybe_finish(out);
    if (finished_) return;
  }
  const std::optional<TimeNs> due = formation_deadline();
  if (due && now >= *due) decide(*current_, out);
}

void BsRole::decide(SlotId id, Port& out) {
  if (id.slot == 0) formation_.reset();  // every episode starts unformed
  const Scenario& sc = config_.scenario;
  std::vector<UavStatus> status(view_.size());
  bool stale = false;
  for (std::size_t i = 0; i < view_.size(); ++i) {
    const Report& r = view_[i];
    if (r.present && r.slot.episode == id.episode) {
      status[i] = r.status;
      report_age_ms_.add(static_cast<double>(out.now() - r.sent_ns) / 1e6);
      report_age_slots_.add(static_cast<double>(id.slot - r.slot.slot));
      stale = stale || r.slot < id;
    } else {
      // No report of this episode yet: the BS knows only the scenario's start.
      status[i] = UavStatus{static_cast<int>(i) + 1, sc.uavs.start[i], 0, 0.0, 0, true};
      stale = true;
    }
  }
  if (stale) ++stale_formations_;
  msg::FormationUpdate f =
      formation_update(formation_.decide(status), run_id_, id.episode, id.slot);
  f.stale_reports(stale ? 1 : 0);
  out.publish(f);
  decided_ = id;
}

std::string BsRole::waiting_for() const {
  if (run_ended_ && trainer_) {
    const SlotId next = training_->next();
    return "the experience reports of episode " + std::to_string(next.episode) + " slot " +
           std::to_string(next.slot);
  }
  std::string missing;
  const SlotId next = next_to_decide();
  const auto set = candidates_.find(next);
  for (std::size_t i = 0; i < view_.size(); ++i) {
    const bool lockstep_in = set != candidates_.end() && set->second.size() > i && set->second[i];
    if (lockstep_in ||
        (config_.clock.mode == ClockMode::kRealtime && view_[i].present && view_[i].slot == next)) {
      continue;
    }
    missing += (missing.empty() ? "the status of " : ", ") + uav_name(static_cast<int>(i) + 1);
  }
  return missing + " (episode " + std::to_string(next.episode) + ", slot " +
         std::to_string(next.slot) + ")";
}

}  // namespace skyweave
