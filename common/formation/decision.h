// The tail every formation strategy of docs/model.md shares: assign the sub-channels of the
// chosen hops (channel_allocator.h), compare with the formation in force and version the result.
#pragma once

#include <vector>

#include "common/formation/status.h"
#include "common/formation/strategy.h"
#include "common/model/formation.h"
#include "common/model/radio.h"
#include "common/model/scenario.h"

namespace skyweave {

// The formation of `hops` with channels assigned by the costs in `scores`; `changed` when its
// hops or channels differ from `current`, and then version = current.version + 1 (else the
// version of `current`). Asserts eq. (1) and the no-cycle rule (Formation::check).
FormationDecision decide_with_hops(const Scenario& s, const std::vector<UavStatus>& status,
                                   const Formation& current, const Formation& hops,
                                   FormationScores scores);

// `current` kept as it is (EDA-NF between re-formings): unchanged, same version.
FormationDecision keep_formation(const Scenario& s, const Formation& current,
                                 FormationScores scores);

// Whether UAV `sender` may send to UAV `relay` under `hops`: a different, alive UAV, and the link
// would not close a relay cycle.
bool can_relay(const std::vector<UavStatus>& status, const Formation& hops, int sender, int relay);

// Whether UAV `relay` is strictly nearer the BS antenna (3-D distance) than UAV `sender`.
bool nearer_the_bs(const NodePositions& nodes, int relay, int sender);

// `formation.relay`: whether the rule lets `sender` relay through `relay` at all: always under
// kAny; under kCloser only when `relay` is strictly nearer the BS, so that relayed data moves
// towards the BS and two co-located UAVs never relay through each other.
bool relay_allowed(const Scenario& s, const NodePositions& nodes, int sender, int relay);

}  // namespace skyweave
