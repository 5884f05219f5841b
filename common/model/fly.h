// Stage 1 of the slot (docs/model.md, paper section III-C): velocity form of
// l(t+1) = l(t) + v_i d_i. Action (a_x, a_y) in [-1, 1]^2 -> v = v_max a, scaled down to norm
// v_max if longer, flown for t_f and clamped to the area. A UAV with an empty battery stays; a
// lost one hovers.
// Keys `uavs.v_max_mps`, `slot.fly_s`, `area.*`.
#pragma once

#include <vector>

#include "common/model/scenario.h"
#include "common/model/world_state.h"

namespace skyweave {

// Where a UAV at `from` ends after flying action `a` (pure; also used by planners).
Vec2 fly_to(const Scenario& s, Vec2 from, const Action& a, double* speed_mps = nullptr);

// The action that flies from `from` straight towards `target` at v_max, arriving exactly when it
// is within one slot's reach (the inverse of fly_to, for scripted and BO planners).
Action action_towards(const Scenario& s, Vec2 from, Vec2 target);

void fly(const Scenario& s, const std::vector<Action>& actions, WorldState& w);

}  // namespace skyweave
