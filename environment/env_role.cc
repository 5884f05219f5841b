#include "environment/env_role.h"

#include <algorithm>
#include <cmath>

#include "common/model/observation.h"
#include "common/protocol/formation_msg.h"
#include "common/protocol/metrics.h"
#include "common/protocol/records.h"
#include "common/protocol/validate.h"
#include "common/transport/topology.h"

namespace skyweave {

EnvRole::EnvRole(const Config& config, std::string run_id, int episodes, int first_episode)
    : config_(config),
      run_id_(std::move(run_id)),
      rules_(sample_rules(config, run_id_)),
      schedule_(episodes, config.learn),
      first_episode_(first_episode),
      env_(config.scenario),
      actions_(config.scenario.uavs.count),
      missed_(config.scenario.uavs.count, false),
      lost_(config.clock, config.scenario.uavs.count),
      rows_per_sample_(static_cast<std::size_t>(
          config.scenario.uavs.count * std::clamp(1024 / config.scenario.uavs.count, 1, 64))) {}

void EnvRole::start(Port& out) {
  run_start_ns_ = out.now();
  episode_ = first_episode_;
  if (episode_ >= schedule_.total()) return end_run(out);
  start_episode();
  begin_slot(out);
}

void EnvRole::start_episode() {
  env_.reset();
  have_formation_ = false;
  missed_.assign(missed_.size(), false);
  plan_ = schedule_.at(episode_);
  stats_ = begin_episode(plan_.train_episode, config_.scenario.uavs.count);
}

void EnvRole::begin_slot(Port& out) {
  // The slot starts before its first sample leaves: its latency and realtime length include the
  // publishing.
  slot_start_ns_ = out.now();
  // The observations first: they start the slot's critical path (uav -> bs -> env).
  publish_observations(false, out);
  // Under lockstep a slot start would tell no role anything it does not learn otherwise (a UAV
  // from its observation, the BS from the slot's reports) and cost every process a wake-up a
  // slot: only the run's end goes out (end_run). Under realtime the BS's deadline runs from it.
  if (config_.clock.mode == ClockMode::kRealtime) {
    const SlotId id = current();
    msg::SlotStart start;
    start.run_id() = run_id_;
    start.episode(id.episode);
    start.slot(id.slot);
    start.clock(msg::ClockMode::REALTIME);
    start.run_end(false);
    start.sent_ns(static_cast<std::uint64_t>(out.now()));
    out.publish(start);
  }
  for (auto& a : actions_) a.reset();
  formation_.reset();
  checked_formation_.reset();
}

void EnvRole::publish_observations(bool done, Port& out) {
  const SlotId id = current();
  const WorldState& w = env_.state();
  const std::vector<UavStatus> status = env_.status_reports();
  const bool features = config_.learn.learns();
  for (std::size_t i = 0; i < status.size(); ++i) {
    const int uav = static_cast<int>(i) + 1;
    msg::Observation o;
    o.run_id() = run_id_;
    o.episode(id.episode);
    o.slot(id.slot);
    o.uav(static_cast<std::uint16_t>(uav));
    o.x(status[i].position.x);
    o.y(status[i].position.y);
    o.buffer_bits(status[i].buffer_bits);
    o.battery_j(w.uavs[i].battery_j);
    o.energy_j(status[i].energy_j);
    o.covered_gu_bits(status[i].covered_gu_bits);
    o.sensed_bits(w.last[i].sensed_bits);
    o.alive(status[i].alive);
    o.reward(w.last[i].reward);
    o.done(done);
    o.next_hop(static_cast<std::uint16_t>(w.formation.next_hop(uav)));
    o.missed(missed_[i]);
    if (features) o.features() = observation_features(config_.scenario, w, uav);
    out.publish(o);
  }
}

void EnvRole::on_message(const Message& m, Port& out) {
  if (finished_) return;
  const std::uint64_t rejected = rejects_.total();
  if (const auto* a = std::get_if<msg::UavAction>(&m)) on_action(*a, out);
  if (const auto* f = std::get_if<msg::FormationUpdate>(&m)) on_formation(*f, out);
  if (rejects_.total() == rejected) ++progress_;
}

void EnvRole::on_action(const msg::UavAction& a, Port& out) {
  if (const Rejection why = validate(a, rules_)) return rejects_.reject(*why);
  if (const Rejection why = slot_order({a.episode(), a.slot()}, current()))
    return rejects_.reject(*why);
  auto& slot = actions_[a.uav() - 1];
  if (slot) return rejects_.reject("duplicate");
  slot = a;
  try_step(out);
}

void EnvRole::on_formation(const msg::FormationUpdate& f, Port& out) {
  const SlotId id{f.episode(), f.slot()};
  const bool lockstep = config_.clock.mode == ClockMode::kLockstep;
  Formation checked;
  if (const Rejection why = validate(f, rules_, &checked)) return rejects_.reject(*why);
  // Realtime takes the newest formation that is not ahead of the slot; lockstep exactly this one.
  if (id > current()) return rejects_.reject("future_slot");
  if (lockstep
          ? id < current()
          : (id.episode != current().episode || (have_formation_ && id <= last_formation_slot_))) {
    return rejects_.reject("stale_slot");
  }
  if (lockstep && formation_) return rejects_.reject("duplicate");
  formation_ = f;
  checked_formation_ = std::move(checked);
  try_step(out);
}

void EnvRole::try_step(Port& out) {
  if (config_.clock.mode != ClockMode::kLockstep || !formation_) return;
  for (const auto& a : actions_) {
    if (!a) return;
  }
  step(out);
}

std::optional<TimeNs> EnvRole::next_deadline() const {
  if (finished_ || config_.clock.mode != ClockMode::kRealtime) return std::nullopt;
  return slot_start_ns_ + static_cast<TimeNs>(config_.clock.slot_ms * 1e6);
}

void EnvRole::on_deadline(TimeNs, Port& out) {
  if (!finished_) step(out);
}

void EnvRole::step(Port& out) {
  const int n = config_.scenario.uavs.count;
  const SlotId id = current();
  if (formation_) {
    env_.apply_formation(*checked_formation_);
    last_formation_ = *formation_;
    last_formation_slot_ = {formation_->episode(), formation_->slot()};
    have_formation_ = true;
  }
  // Only a formation decided for this very slot counts as a change of Phi at this slot.
  const bool changed = formation_ && formation_->changed() && id.slot > 0;
  std::vector<Action> actions(n);
  std::vector<msg::ActionSource> sources(n, msg::ActionSource::HOVER);
  for (int i = 0; i < n; ++i) {
    missed_[i] = !actions_[i].has_value();
    if (actions_[i]) {
      actions[i] = {actions_[i]->ax(), actions_[i]->ay()};
      sources[i] = actions_[i]->source();
    }
  }
  // Before the step, which the model takes as it is: a lost UAV hovers, senses and sends
  // nothing, and what it holds stays aboard.
  env_.mark_lost(lost_.on_slot(missed_));
  env_.step(actions);
  lost_.count_stranded(env_.state());
  record_slot(env_.state(), changed, stats_);

  add_slot_rows(id, sources);
  slot_latency_us_.add(static_cast<double>(out.now() - slot_start_ns_) / 1e3);
  if (!env_.episode_over()) {
    // The next slot first: the rows go to the launcher only, off the slot's critical path (they
    // still leave in slot order on the one metrics writer).
    begin_slot(out);
    if (rows_.rows().size() >= rows_per_sample_) publish_rows(out);
    return;
  }
  publish_rows(out);  // before the episode's row: the collector writes the episode then
  // The terminal observation completes the UAVs' last transitions of a training episode.
  if (config_.learn.learns() && !plan_.eval) publish_observations(true, out);
  finish_episode(env_.state(), stats_);
  msg::Metrics episode;
  episode.run_id() = run_id_;
  episode.source() = "env";
  episode.kind(plan_.eval ? msg::MetricsKind::EVAL_EPISODE : msg::MetricsKind::EPISODE);
  episode.episode(static_cast<std::uint32_t>(plan_.train_episode));
  episode.episode_row(episode_row(stats_));
  episode.seq(++metrics_seq_);
  out.publish(episode);
  if (++episode_ == schedule_.total()) return end_run(out);
  start_episode();
  begin_slot(out);
}

void EnvRole::add_slot_rows(SlotId id, const std::vector<msg::ActionSource>& sources) {
  const FormationScores scores = have_formation_ ? read_scores(last_formation_) : FormationScores{};
  if (rows_.rows().empty()) {
    rows_.run_id() = run_id_;
    rows_.source() = "env";
    // An evaluation's rows are told apart so that they stay out of slots.csv (whose episodes are
    // episodes.csv's) and go to eval_slots.csv. A sample never mixes the two: the rows go out at
    // every episode's end.
    rows_.kind(plan_.eval ? msg::MetricsKind::EVAL_SLOT : msg::MetricsKind::SLOT);
    // episodes.csv's numbering; an evaluation's: eval.csv's (the training episodes before it).
    rows_.episode(static_cast<std::uint32_t>(plan_.train_episode));
    rows_.slot(id.slot);
  }
  for (int i = 1; i <= config_.scenario.uavs.count; ++i) {
    msg::SlotRow row = slot_row(env_.state(), i, scores, sources[i - 1]);
    row.slot(id.slot);
    if (const auto& a = actions_[i - 1]) {  // BO-MADDPG's candidates, for decisions.csv
      row.actor_ax(a->actor_ax());
      row.actor_ay(a->actor_ay());
      row.bo_ax(a->bo_ax());
      row.bo_ay(a->bo_ay());
      row.q_actor(a->q_actor());
      row.q_bo(a->q_bo());
    }
    rows_.rows().push_back(row);
  }
}

void EnvRole::publish_rows(Port& out) {
  if (rows_.rows().empty()) return;
  rows_.seq(++metrics_seq_);
  out.publish(rows_);
  rows_.rows().clear();
}

void EnvRole::end_run(Port& out) {
  msg::Metrics final = final_metrics(run_id_, "env", rejects_);
  add_sample(final, "slot_latency_us", slot_latency_us_.values());
  add_counter(final, "slots_stepped", slot_latency_us_.seen());  // evaluation slots included
  // Time from the first slot to the last, without discovery: what slots/s benchmarks divide by.
  add_counter(final, "stepping_us", static_cast<std::uint64_t>((out.now() - run_start_ns_) / 1000));
  add_counter(final, "lost_uav_slots", lost_.lost_uav_slots());
  add_counter(final, "stranded_bits_max", static_cast<std::uint64_t>(lost_.stranded_bits_max()));
  add_traffic(final, out.traffic());
  out.publish(final);
  msg::SlotStart end;
  end.run_id() = run_id_;
  end.episode(static_cast<std::uint32_t>(episode_));
  end.slot(0);
  end.run_end(true);
  end.sent_ns(static_cast<std::uint64_t>(out.now()));
  out.publish(end);
  finished_ = true;
}

std::string EnvRole::waiting_for() const {
  std::string missing;
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    if (actions_[i]) continue;
    missing += (missing.empty() ? "the action of " : ", ") + uav_name(static_cast<int>(i) + 1);
  }
  if (!formation_) {
    missing += std::string(missing.empty() ? "" : "; ") + "the formation from bs";
  }
  const SlotId id = current();
  return missing + " (episode " + std::to_string(id.episode) + ", slot " + std::to_string(id.slot) +
         ")";
}

}  // namespace skyweave
