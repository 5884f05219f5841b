// The environment role (README.md): the ground truth. Owns the world state, applies the
// formation the BS decided and the UAVs' actions, steps the slot and says what each UAV would
// report. Consumes and produces plain values; EnvRole (env_role.h) puts them on the topics.
#pragma once

#include <vector>

#include "common/formation/status.h"
#include "common/model/formation.h"
#include "common/model/scenario.h"
#include "common/model/world_state.h"

namespace skyweave {

class Environment {
 public:
  explicit Environment(const Scenario& scenario);

  // A new episode from the scenario's initial state.
  void reset();

  // Each UAV's status report at the start of the coming slot (paper section IV-A).
  std::vector<UavStatus> status_reports() const;

  // The formation in force for the coming slot; throws std::invalid_argument when it breaks
  // eq. (1) or has a relay cycle (it comes from another process, so it is checked here).
  void apply_formation(const Formation& formation);

  // Who is lost for the coming slot (index i-1; realtime only, environment/lost_uavs.h).
  void mark_lost(const std::vector<bool>& lost);

  void step(const std::vector<Action>& actions);
  bool episode_over() const;

  const WorldState& state() const { return world_; }
  const Scenario& scenario() const { return scenario_; }

 private:
  const Scenario& scenario_;
  RadioConstants radio_;
  WorldState world_;
};

}  // namespace skyweave
