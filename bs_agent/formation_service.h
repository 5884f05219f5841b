// The BS's network formation (docs/model.md): runs the configured strategy on the UAVs' status
// reports and keeps the formation in force between slots.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "common/formation/strategy.h"
#include "common/model/scenario.h"

namespace skyweave {

class FormationService {
 public:
  // Throws std::invalid_argument for an unknown `formation.strategy`.
  explicit FormationService(const Scenario& scenario);

  // Back to the initial formation (every UAV to the BS, not formed yet).
  void reset();
  // Decides the formation for the coming slot from the status reports.
  const FormationDecision& decide(const std::vector<UavStatus>& status);

  const FormationDecision& last() const { return last_; }
  // The decision in force, as a snapshot of the BS saved it.
  void restore(FormationDecision last) { last_ = std::move(last); }

 private:
  const Scenario& scenario_;
  std::unique_ptr<FormationStrategy> strategy_;
  FormationDecision last_;
};

}  // namespace skyweave
