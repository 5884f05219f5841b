// Stage 2 of the slot (docs/model.md, paper section III-D, eq. 4, 5, 8): every live UAV that is not
// lost serves the one GU in its coverage with the strongest signal and data left; it collects
// s_{i,m} = min(t_s u, W_m, D_max - D_i) whole bits. A GU serves at most one UAV per slot: when two
// UAVs pick the same GU the higher rate wins (ties: lower UAV id) and the other senses nothing
// (a choice, docs/model.md). Keys `coverage.*`, `slot.sense_s`, `uavs.buffer_bits`.
#pragma once

#include <cstdint>

#include "common/model/scenario.h"
#include "common/model/world_state.h"

namespace skyweave {

// Coverage: horizontal distance <= coverage.radius_m and G2U SNR >= coverage.min_snr_db.
bool in_coverage(const Scenario& s, const RadioConstants& rc, Vec2 uav, Vec2 gu);

// Sum of W_m over the GUs in coverage of a UAV at `uav` (the GU term of the status report, eq. 13).
std::int64_t covered_gu_bits(const Scenario& s, const RadioConstants& rc, const WorldState& w,
                             Vec2 uav);

void sense(const Scenario& s, const RadioConstants& rc, WorldState& w);

}  // namespace skyweave
