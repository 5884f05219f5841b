#include "common/model/fly.h"

#include <algorithm>
#include <cmath>

namespace skyweave {

Vec2 fly_to(const Scenario& s, Vec2 from, const Action& a, double* speed_mps) {
  Vec2 v = s.uavs.v_max_mps * Vec2{a.ax, a.ay};
  const double speed = v.norm();
  if (speed > s.uavs.v_max_mps) v = (s.uavs.v_max_mps / speed) * v;
  Vec2 to = from + s.slot.fly_s * v;
  to.x = std::clamp(to.x, s.area.x_min_m, s.area.x_max_m);
  to.y = std::clamp(to.y, s.area.y_min_m, s.area.y_max_m);
  // The energy model sees the speed actually flown, so a UAV pressed against the border does not
  // pay for the distance it could not cover.
  if (speed_mps) *speed_mps = s.slot.fly_s > 0.0 ? (to - from).norm() / s.slot.fly_s : 0.0;
  return to;
}

Action action_towards(const Scenario& s, Vec2 from, Vec2 target) {
  const double reach = s.uavs.v_max_mps * s.slot.fly_s;
  const Vec2 delta = target - from;
  const double dist = delta.norm();
  if (reach <= 0.0 || dist == 0.0) return {};
  // Within reach: |a| <= 1 and v_max a t_f = delta exactly; beyond: the unit direction.
  const double scale = 1.0 / std::max(reach, dist);
  return {delta.x * scale, delta.y * scale};
}

void fly(const Scenario& s, const std::vector<Action>& actions, WorldState& w) {
  for (std::size_t i = 0; i < w.uavs.size(); ++i) {
    UavState& u = w.uavs[i];
    double speed = 0.0;
    // A lost UAV hovers whatever action stands in for its own (the env's is a hover already).
    if (u.serving()) u.position = fly_to(s, u.position, actions[i], &speed);
    w.last[i].speed_mps = speed;
  }
}

}  // namespace skyweave
