#include "environment/environment.h"

#include <stdexcept>

#include "common/model/sense.h"
#include "common/model/slot.h"

namespace skyweave {

Environment::Environment(const Scenario& scenario)
    : scenario_(scenario), radio_(radio_constants(scenario)), world_(initial_state(scenario)) {}

void Environment::reset() { world_ = initial_state(scenario_); }

std::vector<UavStatus> Environment::status_reports() const {
  std::vector<UavStatus> reports(world_.uavs.size());
  for (std::size_t i = 0; i < world_.uavs.size(); ++i) {
    const UavState& u = world_.uavs[i];
    reports[i] = UavStatus{
        .id = static_cast<int>(i) + 1,
        .position = u.position,
        .buffer_bits = u.buffer_bits,
        .energy_j = world_.last[i].energy_j,
        .covered_gu_bits = covered_gu_bits(scenario_, radio_, world_, u.position),
        .alive = u.alive(),
    };
  }
  return reports;
}

void Environment::apply_formation(const Formation& formation) {
  if (formation.uav_count() != scenario_.uavs.count) {
    throw std::invalid_argument("formation has " + std::to_string(formation.uav_count()) +
                                " UAVs, the scenario " + std::to_string(scenario_.uavs.count));
  }
  if (auto error = formation.check(scenario_.radio.subchannels)) {
    throw std::invalid_argument("formation v" + std::to_string(formation.version) + ": " + *error);
  }
  world_.formation = formation;
}

void Environment::mark_lost(const std::vector<bool>& lost) {
  for (std::size_t i = 0; i < world_.uavs.size(); ++i) world_.uavs[i].lost = lost[i];
}

void Environment::step(const std::vector<Action>& actions) {
  step_slot(scenario_, radio_, actions, world_);
}

bool Environment::episode_over() const { return skyweave::episode_over(scenario_, world_); }

}  // namespace skyweave
