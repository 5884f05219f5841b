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

}  // namespace skyweave
