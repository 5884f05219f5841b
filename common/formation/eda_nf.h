// `eda_nf`: the energy- and delay-aware network formation of paper section IV-A, Algorithm 1,
// with b_i of eq. (12) and c_i of eq. (13) (scores.h) and docs/model.md's choices.
// G1 = {i : b_i > b_o} by c descending, G2 = the rest by c ascending (ties: lower id). Each i in
// G1, in order, takes the first j still in G2 with d_ij < d_k and an interference-free
// one-sub-channel U2U rate >= r_min: i -> j, j -> BS, and both leave their groups. Everyone else
// goes to the BS; then channels by channel_allocator.h.
// The BS re-forms only when some alive UAV has |b_i| > b_o, a U2U link of the formation in force
// is broken (d_ij >= d_k), the formation has never been formed (version 0, or formed for another
// fleet size), or (choice) it no longer fits the fleet: a dead UAV would relay, or a dead UAV
// still has a U2U hop or sub-channels, or it fails Formation::check(K). Otherwise the formation in
// force is kept as it is, channels included (`formation.hold: links`); with `formation.hold: hops`
// only its hops are kept and the sub-channels are assigned afresh every slot, so that a UAV left
// without a sub-channel (N > K, or no data when the formation was made) is not starved until the
// next re-forming. Dead UAVs (choice) are in neither group and go to the BS. Config keys:
// `formation.b_o` [s], `formation.d_k` [m], `formation.r_min` [bit/s], `formation.lambda`,
// `formation.hold`.
#pragma once

#include "common/formation/strategy.h"

namespace skyweave {

class EdaNf final : public FormationStrategy {
 public:
  const char* name() const override { return "eda_nf"; }
  FormationDecision decide(const Scenario& s, const std::vector<UavStatus>& status,
                           const Formation& current) const override;
};

// Whether EDA-NF re-forms now (the trigger above), given b_i of eq. (12).
bool eda_nf_must_reform(const Scenario& s, const std::vector<UavStatus>& status,
                        const Formation& current, const std::vector<double>& balance);

}  // namespace skyweave
