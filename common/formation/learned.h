// `formation.strategy: learned` (SPEC section 4): Joint-MADDPG's actors pick the next hops, the
// formation keeps every rule of the other strategies. Each UAV's chosen hop is taken, in id order,
// when it may relay (decision.h can_relay: another, alive UAV, no relay cycle) and replaced by the
// BS otherwise; the sub-channels are then assigned as for every strategy (channel_allocator.h).
// Pure. Not in the strategy registry: its input is the actions, not only the status reports.
#pragma once

#include <vector>

#include "common/formation/strategy.h"

namespace skyweave {

// `chosen[i-1]`: UAV i's hop (0 = the BS).
FormationDecision decide_learned(const Scenario& s, const std::vector<UavStatus>& status,
                                 const Formation& current, const std::vector<int>& chosen);

}  // namespace skyweave
