#include "bs_agent/formation_service.h"

#include <stdexcept>

namespace skyweave {

FormationService::FormationService(const Scenario& scenario)
    : scenario_(scenario), strategy_(make_formation_strategy(scenario.formation.strategy)) {
  if (!strategy_) {
    throw std::invalid_argument("unknown formation strategy '" + scenario.formation.strategy + "'");
  }
  reset();
}

void FormationService::reset() {
  last_ = FormationDecision{};
  last_.formation = Formation(scenario_.uavs.count);
}

const FormationDecision& FormationService::decide(const std::vector<UavStatus>& status) {
  last_ = strategy_->decide(scenario_, status, last_.formation);
  return last_;
}

}  // namespace skyweave
