// Scripted trajectory policies for runs without learning (`--policy`): `hover` stays, `random`
// draws uniform actions in [-1, 1]^2 from the UAV's own seeded generator, `waypoints` flies at
// v_max towards the next point of the UAV's list (`policy.waypoints`) and hovers after the last.
// One instance per UAV, as in the swarm where each UAV process plans for itself.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/model/scenario.h"
#include "common/model/world_state.h"
#include "common/util/rng.h"

namespace skyweave {

class ScriptedPolicy {
 public:
  virtual ~ScriptedPolicy() = default;
  // Back to the start of an episode.
  virtual void reset() {}
  virtual Action act(Vec2 position) = 0;
};

const std::vector<std::string>& scripted_policy_names();

// nullptr for an unknown name. `uav` is 1..N; `waypoints` is the UAV's own list (may be empty).
std::unique_ptr<ScriptedPolicy> make_scripted_policy(const std::string& name, const Scenario& s,
                                                     int uav, std::vector<Vec2> waypoints);

}  // namespace skyweave
