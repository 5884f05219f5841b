// What a sample from another process may carry (docs/protocol.md: every sample is validated before
// use). One validate() per message type checks the sample itself, as far as the run and its
// scenario tell: the run id, the UAV id, finite values, ranges and sizes, a formation's eq. (1)
// and no-cycle rule. It returns the reason it is rejected (counted by name, RejectCounter in
// gate.h) or nullopt. Whether the sample comes at the right time (stale_slot, future_slot,
// duplicate) depends on what the receiving role has seen and is checked there, after this: what
// is wrong with a sample is counted as such whenever it arrives.
//
// Reasons: wrong_run, unknown_uav, non_finite, out_of_range, bad_formation, wrong_source.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "common/io/config.h"
#include "common/model/formation.h"
#include "common/protocol/gate.h"
#include "common/transport/message.h"

namespace skyweave {

// The reason's name (a literal), compared by its text.
using Rejection = std::optional<std::string_view>;

// What validation knows of the run.
struct SampleRules {
  std::string run_id;
  const Scenario* scenario = nullptr;
  int obs_dim = 0;  // the length of o_i in a learning run; 0: observations carry no features
  int act_dim = 0;  // the length of a_i in a learning run
};

SampleRules sample_rules(const Config& c, std::string run_id);

Rejection validate(const msg::SlotStart& s, const SampleRules& r);
Rejection validate(const msg::Observation& o, const SampleRules& r);
// Actions in [-1, 1]^2, the hop -1 (none), 0 (the BS) or a UAV.
Rejection validate(const msg::UavAction& a, const SampleRules& r);
Rejection validate(const msg::Status& s, const SampleRules& r);
// Both candidates in [-1, 1]^2 and o_i of the run's length.
Rejection validate(const msg::Proposal& p, const SampleRules& r);
// The weights finite (their shapes are checked when loaded: PolicyCopy::load).
Rejection validate(const msg::Policy& p, const SampleRules& r);
// o_i, o'_i and a_i of the run's lengths, finite, a_i in [-1, 1].
Rejection validate(const msg::Experience& e, const SampleRules& r);
// A formation for the run's N and K (formation_msg.h read_formation); `checked` receives it.
Rejection validate(const msg::FormationUpdate& f, const SampleRules& r,
                   Formation* checked = nullptr);

// Rows and figures for the run's files (the launcher's collector): a known kind; row kinds (SLOT,
// EPISODE, EVAL_*) only from the env; every UAV's row of whole slots within an episode, ids,
// hops and values in range and finite; an episode row with one reward per UAV; FINAL samples
// finite.
Rejection validate(const msg::Metrics& m, const SampleRules& r);

// Where `id` stands against the slot `expected` next: stale_slot before it, future_slot after.
Rejection slot_order(SlotId id, SlotId expected);

}  // namespace skyweave
