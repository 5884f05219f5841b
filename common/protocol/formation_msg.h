// Phi(t) on the wire: the BS's FormationDecision as msg::FormationUpdate and back. Reading checks
// everything a sample from another process could get wrong (sizes, hop range, eq. (1), cycles).
#pragma once

#include <optional>
#include <string>

#include "common/formation/strategy.h"
#include "common/transport/message.h"

namespace skyweave {

msg::FormationUpdate formation_update(const FormationDecision& d, const std::string& run_id,
                                      std::uint32_t episode, std::uint32_t slot);

// nullopt, with the reason in *why, when the sample is not a valid formation for N UAVs and K
// sub-channels.
std::optional<Formation> read_formation(const msg::FormationUpdate& f, int uavs, int subchannels,
                                        std::string* why);

FormationScores read_scores(const msg::FormationUpdate& f);

}  // namespace skyweave
