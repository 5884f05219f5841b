// `non_coop`: the non-cooperative baseline of paper section V-C ("all UAVs have direct U2B
// connections"): every UAV sends straight to the BS; channels by channel_allocator.h (with K < N
// some UAVs get none, as eq. (1) allows the BS one link per sub-channel). No config keys.
#pragma once

#include "common/formation/strategy.h"

namespace skyweave {

class NonCoop final : public FormationStrategy {
 public:
  const char* name() const override { return "non_coop"; }
  FormationDecision decide(const Scenario& s, const std::vector<UavStatus>& status,
                           const Formation& current) const override;
};

}  // namespace skyweave
