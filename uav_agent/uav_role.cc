#include "uav_agent/uav_role.h"

#include <stdexcept>

#include "common/model/observation.h"
#include "common/protocol/metrics.h"
#include "common/protocol/validate.h"
#include "common/transport/topology.h"

namespace skyweave {

UavRole::UavRole(const Config& config, std::string run_id, int id, const std::string& policy,
                 int episodes, StartPoint start)
    : config_(config),
      run_id_(std::move(run_id)),
      rules_(sample_rules(config, run_id_)),
      id_(id),
      n_(config.scenario.uavs.count),
      delay_(config, id),
      first_{static_cast<std::uint32_t>(start.episode), 0},
      schedule_(episodes, config.learn),
      shapes_(maddpg_config(config)),
      train_slot_(start.train_slot),
      episode_start_(start.train_slot),
      proposals_(config.scenario.uavs.count) {
  if (id < 1 || id > n_) {
    throw std::invalid_argument("uav id " + std::to_string(id) + " outside 1.." +
                                std::to_string(n_));
  }
  planner_ = make_trajectory_planner(PlannerContext{config, id}, policy);
  needs_ = planner_->needs();
  // What the BS sends and the peers expect follows from the config (learning.h): the planner
  // must need exactly that.
  if (needs_.critic != uavs_arbitrate(config) || needs_.peers != uavs_arbitrate(config) ||
      needs_.actor != config.learn.learns()) {
    throw std::logic_error("planner of learn.algo " + std::string(algo_name(config.learn.algo)) +
                           " disagrees with what the run's other roles expect of it");
  }
  if (needs_.actor) versions_.emplace(shapes_, needs_.critic);
}

std::string UavRole::name() const { return uav_name(id_); }

TopicSet UavRole::subscriptions() const {
  TopicSet s = topic_bit(Topic::kSlot) | topic_bit(Topic::kObservation);
  // The formation only routes the emulated report delays (report_delay.h).
  if (config_.latency.emulated()) s |= topic_bit(Topic::kFormation);
  if (needs_.actor) s |= topic_bit(Topic::kPolicy);
  if (needs_.peers) s |= topic_bit(Topic::kProposal);
  return s;
}

bool UavRole::wants(const Message& m) const {
  auto mine = [&](int uav) { return uav == id_ || uav < 1 || uav > n_; };
  if (const auto* o = std::get_if<msg::Observation>(&m)) return mine(o->uav());
  if (const auto* p = std::get_if<msg::Policy>(&m)) return mine(p->uav());
  // Its own proposal comes back from its own reader (same process, written while the role runs):
  // queued, it would wake the role's thread once a slot for nothing.
  if (const auto* p = std::get_if<msg::Proposal>(&m)) return p->uav() != id_;
  return true;
}

void UavRole::on_message(const Message& m, Port& out) {
  if (finished_) return;
  const std::uint64_t rejected = rejects_.total();
  dispatch(m, out);
  if (rejects_.total() == rejected) ++progress_;
}

void UavRole::dispatch(const Message& m, Port& out) {
  if (const auto* o = std::get_if<msg::Observation>(&m)) return on_observation(*o, out);
  if (const auto* f = std::get_if<msg::FormationUpdate>(&m)) return on_formation(*f);
  if (const auto* p = std::get_if<msg::Policy>(&m)) return on_policy(*p, out);
  if (const auto* p = std::get_if<msg::Proposal>(&m)) return on_proposal(*p, out);
  if (const auto* s = std::get_if<msg::SlotStart>(&m)) {
    if (const Rejection why = validate(*s, rules_)) return rejects_.reject(*why);
    if (!s->run_end()) return;
    run_ended_ = true;
    maybe_finish(out);
  }
}

void UavRole::maybe_finish(Port& out) {
  // Over DDS the end of run may overtake the terminal observation (another topic): the last
  // transition still goes to the BS first.
  if (!run_ended_ || transition_) return;
  msg::Metrics final = final_metrics(run_id_, name(), rejects_);
  if (versions_) add_sample(final, "policy_lag_slots", policy_lag_slots_.values());
  add_sample(final, "planner_us", planner_us_.values());
  add_traffic(final, out.traffic());
  out.publish(final);
  finished_ = true;
}

void UavRole::on_observation(const msg::Observation& o, Port& out) {
  if (const Rejection why = validate(o, rules_)) return rejects_.reject(*why);
  if (o.uav() != id_) return;  // another UAV's observation on the keyed topic
  const SlotId id{o.episode(), o.slot()};
  if (last_ ? id <= *last_ : false) return rejects_.reject("stale_slot");
  if (last_ ? !is_successor(*last_, id) : id != first_) return rejects_.reject("future_slot");
  // A terminal observation ends a training episode of a learning run, never starts one.
  if (o.done() && (!config_.learn.learns() || id.slot == 0 || !training())) {
    return rejects_.reject("out_of_range");
  }
  const Vec2 position{o.x(), o.y()};
  last_ = id;
  if (pending_) abandon_pending();
  if (id.slot == 0) begin_episode(id.episode);
  if (training() && transition_) send_experience(o, out);
  if (o.done()) return;

  // The status first: the BS's formation, not the env's step, is the longer path of a slot. A
  // planner that chooses the hop has it only with the action: then the report goes with it.
  pending_ = Pending{id, position, {o.features().begin(), o.features().end()}, false, std::nullopt};
  if (needs_.hop) {
    pending_->status = status_of(o);
  } else {
    send_status(status_of(o), -1, out);
  }
  if (id.slot > 0) planner_->observe(position, static_cast<double>(o.sensed_bits()));
  try_act(out);
}

void UavRole::begin_episode(std::uint32_t episode) {
  plan_ = schedule_.at(static_cast<int>(episode));
  planner_->begin_episode(static_cast<int>(episode));
  if (training()) episode_start_ = train_slot_;
  transition_.reset();
}

void UavRole::send_experience(const msg::Observation& next, Port& out) {
  msg::Experience e;
  e.run_id() = run_id_;
  e.episode(transition_->slot.episode);
  e.slot(transition_->slot.slot);
  e.uav(static_cast<std::uint16_t>(id_));
  e.obs() = std::move(transition_->obs);
  e.action() = std::move(transition_->action);
  e.reward(static_cast<float>(next.reward()));
  e.next_obs() = next.features();
  e.done(next.done());
  e.missed(!transition_->sent || next.missed());
  e.sent_ns(static_cast<std::uint64_t>(out.now()));
  out.publish(e, PublishOptions{delay_.next_ms()});
  transition_.reset();
  ++train_slot_;
  maybe_finish(out);
}

msg::Status UavRole::status_of(const msg::Observation& o) const {
  msg::Status status;
  status.run_id() = run_id_;
  status.episode(o.episode());
  status.slot(o.slot());
  status.uav(static_cast<std::uint16_t>(id_));
  status.x(o.x());
  status.y(o.y());
  status.buffer_bits(o.buffer_bits());
  status.energy_j(o.energy_j());
  status.covered_gu_bits(o.covered_gu_bits());
  status.alive(o.alive());
  return status;
}

void UavRole::send_status(msg::Status status, int hop, Port& out) {
  status.hop(static_cast<std::int16_t>(hop));
  status.sent_ns(static_cast<std::uint64_t>(out.now()));
  const double delay = delay_.next_ms();
  status.delay_ms(delay);
  out.publish(status, PublishOptions{delay});
}

std::uint64_t UavRole::needed_policy() const {
  return training() ? sync_point(train_slot_, episode_start_, config_.learn.sync_every)
                    : train_slot_;
}

void UavRole::abandon_pending() {
  // Its slot still belongs to the BS's training, as a transition the env did not apply.
  if (training()) {
    transition_ =
        Transition{pending_->slot, std::move(pending_->features),
                   std::vector<float>(static_cast<std::size_t>(shapes_.act_dim), 0.0F), false};
  }
  proposals_.forget_through(pending_->slot);
  pending_.reset();
}

void UavRole::try_act(Port& out) {
  if (!pending_) return;
  const bool realtime = config_.clock.mode == ClockMode::kRealtime;
  if (versions_ &&
      !versions_->load(realtime ? std::nullopt : std::optional(needed_policy()), rejects_)) {
    return;  // the BS has not trained that far yet (or sent nothing)
  }
  Pending& p = *pending_;
  if (!p.planned) plan(p, out);
  const std::span<const msg::Proposal> peers =
      needs_.peers ? proposals_.complete(p.slot) : std::span<const msg::Proposal>{};
  if (needs_.peers && peers.empty()) return;  // a peer's proposal is still out
  const TimeNs start = out.now();
  const PlannedAction action = planner_->act(view(p), peers, policy());
  planner_us_.add(static_cast<double>(p.plan_ns + out.now() - start) / 1e3);
  send_action(p, action, out);
  proposals_.forget_through(p.slot);
  pending_.reset();
}

SlotView UavRole::view(const Pending& p) const {
  return SlotView{p.slot, p.position, p.features, training()};
}

void UavRole::plan(Pending& p, Port& out) {
  p.planned = true;
  const TimeNs start = out.now();
  std::optional<msg::Proposal> mine = planner_->plan(view(p), policy());
  p.plan_ns = out.now() - start;
  if (!mine) return;
  mine->run_id() = run_id_;
  mine->episode(p.slot.episode);
  mine->slot(p.slot.slot);
  mine->uav(static_cast<std::uint16_t>(id_));
  proposals_.offer(p.slot, *mine);
  out.publish(*mine);
}

void UavRole::send_action(Pending& p, const PlannedAction& a, Port& out) {
  if (p.status) send_status(std::move(*p.status), a.hop, out);
  msg::UavAction action;
  action.run_id() = run_id_;
  action.episode(p.slot.episode);
  action.slot(p.slot.slot);
  action.uav(static_cast<std::uint16_t>(id_));
  action.ax(a.action.ax);
  action.ay(a.action.ay);
  action.hop(static_cast<std::int16_t>(a.hop));
  action.source(a.source);
  if (a.candidates) {
    action.actor_ax(a.candidates->actor_ax);
    action.actor_ay(a.candidates->actor_ay);
    action.bo_ax(a.candidates->bo_ax);
    action.bo_ay(a.candidates->bo_ay);
    action.q_actor(a.candidates->q_actor);
    action.q_bo(a.candidates->q_bo);
  }
  out.publish(action);
  if (!training()) return;
  transition_ = Transition{p.slot, p.features, a.executed};
  if (versions_) policy_lag_slots_.add(static_cast<double>(train_slot_ - *versions_->tag()));
}

void UavRole::on_formation(const msg::FormationUpdate& f) {
  if (const Rejection why = validate(f, rules_)) return rejects_.reject(*why);
  delay_.on_formation(f);
}

void UavRole::on_policy(const msg::Policy& p, Port& out) {
  if (const Rejection why = validate(p, rules_)) return rejects_.reject(*why);
  if (p.uav() != id_) return;
  if (!versions_)
    return rejects_.reject("unexpected");  // this planner acts without the BS's networks
  if (const Rejection why = versions_->offer(p, train_slot_)) return rejects_.reject(*why);
  try_act(out);
}

void UavRole::on_proposal(const msg::Proposal& p, Port& out) {
  if (const Rejection why = validate(p, rules_)) return rejects_.reject(*why);
  if (p.uav() == id_) return;  // its own (wants() keeps it out of a transport that asks)
  // The slot being acted on, or the next one (a peer may see its observation first).
  const SlotId id{p.episode(), p.slot()};
  const SlotId acted = pending_ ? pending_->slot : last_.value_or(first_);
  const bool current = pending_ ? id == acted : false;
  const bool ahead = last_ ? is_successor(*last_, id) : id == first_;
  if (!current && !ahead) return rejects_.reject(id < acted ? "stale_slot" : "future_slot");
  if (const Rejection why = proposals_.offer(id, p)) return rejects_.reject(*why);
  try_act(out);
}

std::string UavRole::waiting_for() const {
  const bool realtime = config_.clock.mode == ClockMode::kRealtime;
  if (pending_ && versions_ && realtime && !versions_->tag()) return "the first policy from bs";
  if (pending_ && versions_ && !realtime && versions_->tag() != needed_policy()) {
    return "the policy for training slot " + std::to_string(needed_policy()) + " from bs";
  }
  if (pending_) {
    std::string missing;
    for (int j : proposals_.missing(pending_->slot)) {
      missing += (missing.empty() ? "the proposal of " : ", ") + uav_name(j);
    }
    return missing;
  }
  return last_ ? "the observation after episode " + std::to_string(last_->episode) + " slot " +
                     std::to_string(last_->slot)
               : std::string("the first observation");
}

}  // namespace skyweave
