#include "uav_agent/uav_role.h"

#include <stdexcept>

#include "common/protocol/metrics.h"
#include "common/transport/topology.h"

namespace skyweave {

UavRole::UavRole(const Config& config, std::string run_id, int id, const std::string& policy)
    : config_(config),
      run_id_(std::move(run_id)),
      id_(id),
      jitter_(Rng::stream(config.scenario.seed, 200 + static_cast<std::uint64_t>(id))) {
  if (id < 1 || id > config.scenario.uavs.count) {
    throw std::invalid_argument("uav id " + std::to_string(id) + " outside 1.." +
                                std::to_string(config.scenario.uavs.count));
  }
  const auto& lists = config.waypoints;
  std::vector<Vec2> points = id <= static_cast<int>(lists.size()) ? lists[id - 1] : std::vector<Vec2>{};
  policy_ = make_scripted_policy(policy, config.scenario, id, std::move(points));
  if (!policy_) throw std::invalid_argument("unknown policy '" + policy + "'");
}

std::string UavRole::name() const { return uav_name(id_); }

bool UavRole::wants(const Message& m) const {
  const auto* o = std::get_if<msg::Observation>(&m);
  return !o || o->uav() == id_ || o->uav() < 1 || o->uav() > config_.scenario.uavs.count;
}

void UavRole::on_message(const Message& m, Port& out) {
  if (finished_) return;
  if (const auto* o = std::get_if<msg::Observation>(&m)) return on_observation(*o, out);
  if (const auto* f = std::get_if<msg::FormationUpdate>(&m)) return on_formation(*f);
  if (const auto* s = std::get_if<msg::SlotStart>(&m)) {
    if (s->run_id() != run_id_) return rejects_.reject("wrong_run");
    if (!s->run_end()) return;
    out.publish(final_metrics(run_id_, name(), rejects_));
    finished_ = true;
  }
}

void UavRole::on_observation(const msg::Observation& o, Port& out) {
  const int n = config_.scenario.uavs.count;
  if (o.run_id() != run_id_) return rejects_.reject("wrong_run");
  if (o.uav() < 1 || o.uav() > n) return rejects_.reject("unknown_uav");
  if (o.uav() != id_) return;  // another UAV's observation on the keyed topic
  const SlotId id{o.episode(), o.slot()};
  if (last_ ? id <= *last_ : false) return rejects_.reject("stale_slot");
  if (last_ ? !is_successor(*last_, id) : id != SlotId{}) return rejects_.reject("future_slot");
  if (!all_finite(o.x(), o.y(), o.battery_j(), o.energy_j(), o.reward())) {
    return rejects_.reject("non_finite");
  }
  const Vec2 position{o.x(), o.y()};
  if (!config_.scenario.area.contains(position) || o.buffer_bits() < 0 ||
      o.buffer_bits() > config_.scenario.uavs.buffer_bits || o.covered_gu_bits() < 0) {
    return rejects_.reject("out_of_range");
  }
  last_ = id;
  if (id.slot == 0) policy_->reset();

  // The status first: the BS's formation, not the env's step, is the longer path of a slot.
  msg::Status status;
  status.run_id() = run_id_;
  status.episode(id.episode);
  status.slot(id.slot);
  status.uav(static_cast<std::uint16_t>(id_));
  status.x(o.x());
  status.y(o.y());
  status.buffer_bits(o.buffer_bits());
  status.energy_j(o.energy_j());
  status.covered_gu_bits(o.covered_gu_bits());
  status.alive(o.alive());
  status.sent_ns(static_cast<std::uint64_t>(out.now()));
  const double delay = report_delay_ms();
  status.delay_ms(delay);
  out.publish(status, PublishOptions{delay});

  const Action a = policy_->act(position);
  msg::UavAction action;
  action.run_id() = run_id_;
  action.episode(id.episode);
  action.slot(id.slot);
  action.uav(static_cast<std::uint16_t>(id_));
  action.ax(a.ax);
  action.ay(a.ay);
  action.hop(-1);
  action.source(msg::ActionSource::SCRIPT);
  out.publish(action);
}

void UavRole::on_formation(const msg::FormationUpdate& f) {
  const SlotId id{f.episode(), f.slot()};
  if (f.run_id() != run_id_) return rejects_.reject("wrong_run");
  if (f.next_hop().size() != static_cast<std::size_t>(config_.scenario.uavs.count)) {
    return rejects_.reject("bad_formation");
  }
  if (!hops_.empty() && id < hops_slot_) return;  // an older formation: keep the newer one
  hops_ = f.next_hop();
  hops_slot_ = id;
}

double UavRole::report_delay_ms() {
  const LatencyConfig& l = config_.latency;
  if (l.u2b_ms == 0.0 && l.u2u_ms == 0.0 && l.jitter_ms == 0.0) return 0.0;
  // Relay hops of this UAV's path to the BS in the newest formation (bounded by N: a path from a
  // malformed sample cannot loop forever).
  int relays = 0;
  if (!hops_.empty()) {
    for (int node = hops_[id_ - 1]; node != 0 && relays < static_cast<int>(hops_.size());) {
      ++relays;
      node = node <= static_cast<int>(hops_.size()) ? hops_[node - 1] : 0;
    }
  }
  return l.u2b_ms + relays * l.u2u_ms + (l.jitter_ms > 0 ? jitter_.uniform(0.0, l.jitter_ms) : 0.0);
}

std::string UavRole::waiting_for() const {
  return last_ ? "the observation after episode " + std::to_string(last_->episode) + " slot " +
                     std::to_string(last_->slot)
               : std::string("the first observation");
}

}  // namespace skyweave
