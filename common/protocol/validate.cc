#include "common/protocol/validate.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "common/protocol/formation_msg.h"
#include "common/protocol/gate.h"
#include "common/protocol/learning.h"

namespace skyweave {
namespace {

bool known_uav(int uav, const SampleRules& r) { return uav >= 1 && uav <= r.scenario->uavs.count; }

bool in_unit_box(double x, double y) { return std::fabs(x) <= 1.0 && std::fabs(y) <= 1.0; }

}  // namespace

SampleRules sample_rules(const Config& c, std::string run_id) {
  SampleRules r{std::move(run_id), &c.scenario, 0, 0};
  if (c.learn.learns()) {
    const learn::MaddpgConfig shapes = maddpg_config(c);
    r.obs_dim = shapes.obs_dim;
    r.act_dim = shapes.act_dim;
  }
  return r;
}

Rejection validate(const msg::SlotStart& s, const SampleRules& r) {
  if (s.run_id() != r.run_id) return "wrong_run";
  return std::nullopt;
}

Rejection validate(const msg::Observation& o, const SampleRules& r) {
  if (o.run_id() != r.run_id) return "wrong_run";
  if (!known_uav(o.uav(), r)) return "unknown_uav";
  if (!all_finite(o.x(), o.y(), o.battery_j(), o.energy_j(), o.reward()) ||
      !all_finite_floats(o.features())) {
    return "non_finite";
  }
  if (!r.scenario->area.contains({o.x(), o.y()}) || o.buffer_bits() < 0 ||
      o.buffer_bits() > r.scenario->uavs.buffer_bits || o.covered_gu_bits() < 0) {
    return "out_of_range";
  }
  if (r.obs_dim > 0 && static_cast<int>(o.features().size()) != r.obs_dim) return "out_of_range";
  return std::nullopt;
}

Rejection validate(const msg::UavAction& a, const SampleRules& r) {
  if (a.run_id() != r.run_id) return "wrong_run";
  if (!known_uav(a.uav(), r)) return "unknown_uav";
  if (!all_finite(a.ax(), a.ay())) return "non_finite";
  if (!in_unit_box(a.ax(), a.ay()) || a.hop() < -1 || a.hop() > r.scenario->uavs.count) {
    return "out_of_range";
  }
  return std::nullopt;
}

Rejection validate(const msg::Status& s, const SampleRules& r) {
  const Scenario& sc = *r.scenario;
  if (s.run_id() != r.run_id) return "wrong_run";
  if (!known_uav(s.uav(), r)) return "unknown_uav";
  if (!all_finite(s.x(), s.y(), s.energy_j())) return "non_finite";
  if (!sc.area.contains({s.x(), s.y()}) || s.buffer_bits() < 0 ||
      s.buffer_bits() > sc.uavs.buffer_bits || s.covered_gu_bits() < 0 || s.energy_j() < 0 ||
      s.hop() < -1 || s.hop() > sc.uavs.count ||
      // The BS takes the report's age as now - sent_ns in TimeNs (int64): a time beyond it would
      // turn negative and overflow the difference.
      s.sent_ns() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    return "out_of_range";
  }
  return std::nullopt;
}

Rejection validate(const msg::Proposal& p, const SampleRules& r) {
  if (p.run_id() != r.run_id) return "wrong_run";
  if (!known_uav(p.uav(), r)) return "unknown_uav";
  if (!all_finite(p.actor_ax(), p.actor_ay(), p.bo_ax(), p.bo_ay()) ||
      !all_finite_floats(p.obs())) {
    return "non_finite";
  }
  if (!in_unit_box(p.actor_ax(), p.actor_ay()) || !in_unit_box(p.bo_ax(), p.bo_ay()) ||
      static_cast<int>(p.obs().size()) != r.obs_dim) {
    return "out_of_range";
  }
  return std::nullopt;
}

Rejection validate(const msg::Policy& p, const SampleRules& r) {
  if (p.run_id() != r.run_id) return "wrong_run";
  if (!known_uav(p.uav(), r)) return "unknown_uav";
  if (!all_finite_floats(p.actor()) || !all_finite_floats(p.critic())) return "non_finite";
  return std::nullopt;
}

Rejection validate(const msg::Experience& e, const SampleRules& r) {
  if (e.run_id() != r.run_id) return "wrong_run";
  if (!known_uav(e.uav(), r)) return "unknown_uav";
  if (static_cast<int>(e.obs().size()) != r.obs_dim ||
      static_cast<int>(e.next_obs().size()) != r.obs_dim ||
      static_cast<int>(e.action().size()) != r.act_dim) {
    return "out_of_range";
  }
  if (!all_finite_floats(e.obs()) || !all_finite_floats(e.next_obs()) ||
      !all_finite_floats(e.action()) || !std::isfinite(e.reward())) {
    return "non_finite";
  }
  for (float a : e.action()) {
    if (std::fabs(a) > 1.0F) return "out_of_range";
  }
  return std::nullopt;
}

Rejection validate(const msg::FormationUpdate& f, const SampleRules& r, Formation* checked) {
  if (f.run_id() != r.run_id) return "wrong_run";
  std::string why;
  auto formation = read_formation(f, r.scenario->uavs.count, r.scenario->radio.subchannels, &why);
  if (!formation) return "bad_formation";
  if (checked) *checked = std::move(*formation);
  return std::nullopt;
}

Rejection slot_order(SlotId id, SlotId expected) {
  if (id < expected) return "stale_slot";
  if (id > expected) return "future_slot";
  return std::nullopt;
}

namespace {

template <class Sequence>
bool all_finite_doubles(const Sequence& values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

Rejection validate_row(const msg::SlotRow& row, const SampleRules& r) {
  const Scenario& sc = *r.scenario;
  if (!known_uav(row.uav(), r)) return "unknown_uav";
  if (!all_finite(row.x(), row.y(), row.energy_j(), row.battery_j(), row.reward(), row.cost_c(),
                  row.balance_b()) ||
      !all_finite(row.actor_ax(), row.actor_ay(), row.bo_ax(), row.bo_ay(), row.q_actor(),
                  row.q_bo())) {
    return "non_finite";
  }
  if (static_cast<int>(row.slot()) >= sc.episode_slots || row.next_hop() > sc.uavs.count ||
      row.next_hop() == row.uav() || row.buffer_bits() < 0 ||
      row.buffer_bits() > sc.uavs.buffer_bits || row.sensed_bits() < 0 || row.sent_bits() < 0 ||
      row.energy_j() < 0 || row.action_src() > static_cast<int>(msg::ActionSource::HOVER)) {
    return "out_of_range";
  }
  return std::nullopt;
}

}  // namespace

Rejection validate(const msg::Metrics& m, const SampleRules& r) {
  const Scenario& sc = *r.scenario;
  if (m.run_id() != r.run_id) return "wrong_run";
  const auto kind = m.kind();
  if (static_cast<std::uint32_t>(kind) > static_cast<std::uint32_t>(msg::MetricsKind::EVAL_SLOT)) {
    return "out_of_range";
  }
  if (kind != msg::MetricsKind::FINAL && m.source() != "env") return "wrong_source";
  if (kind == msg::MetricsKind::SLOT || kind == msg::MetricsKind::EVAL_SLOT) {
    // Every UAV's row of each slot, in id order: rows of whole slots only.
    const std::size_t n = static_cast<std::size_t>(sc.uavs.count);
    if (m.rows().empty() || m.rows().size() % n != 0) return "out_of_range";
    for (std::size_t k = 0; k < m.rows().size(); ++k) {
      const msg::SlotRow& row = m.rows()[k];
      if (const Rejection why = validate_row(row, r)) return why;
      if (row.uav() != k % n + 1 || row.slot() != m.slot() + k / n) return "out_of_range";
    }
  }
  if (kind == msg::MetricsKind::EPISODE || kind == msg::MetricsKind::EVAL_EPISODE) {
    const msg::EpisodeRow& e = m.episode_row();
    if (!all_finite(e.energy_j()) || !all_finite_doubles(e.reward_uav())) return "non_finite";
    if (static_cast<int>(e.reward_uav().size()) != sc.uavs.count || e.sensed_bits() < 0 ||
        e.delivered_bits() < 0 || e.remaining_bits() < 0 || e.max_buffer_bits() < 0 ||
        e.energy_j() < 0 || e.completion_slot() < -1 ||
        e.completion_slot() > static_cast<std::int32_t>(sc.episode_slots) || e.slots() == 0 ||
        static_cast<int>(e.slots()) > sc.episode_slots ||
        static_cast<int>(e.outage_slots()) > sc.episode_slots * sc.uavs.count) {
      return "out_of_range";
    }
  }
  if (kind == msg::MetricsKind::FINAL) {
    for (const auto& s : m.samples()) {
      if (!all_finite_doubles(s.values())) return "non_finite";
    }
  }
  return std::nullopt;
}

}  // namespace skyweave
