#include "common/formation/decision.h"

#include <cassert>
#include <utility>

#include "common/formation/channel_allocator.h"

namespace skyweave {

FormationDecision decide_with_hops(const Scenario& s, const std::vector<UavStatus>& status,
                                   const Formation& current, const Formation& hops,
                                   FormationScores scores) {
  FormationDecision d;
  d.formation = assign_channels(s, status, scores.cost, hops);
  // A current formation of another size (never formed for this fleet) always counts as changed.
  d.changed = current.uav_count() != d.formation.uav_count() || !d.formation.same_links(current);
  d.formation.version = d.changed ? current.version + 1 : current.version;
  d.scores = std::move(scores);
  assert(!d.formation.check(s.radio.subchannels).has_value());
  return d;
}

FormationDecision keep_formation(const Scenario& s, const Formation& current,
                                 FormationScores scores) {
  assert(!current.check(s.radio.subchannels).has_value());
  (void)s;  // only read by the assertion
  return FormationDecision{current, std::move(scores), false};
}

bool nearer_the_bs(const NodePositions& nodes, int relay, int sender) {
  return nodes.distance(relay, kBaseStation) < nodes.distance(sender, kBaseStation);
}

bool relay_allowed(const Scenario& s, const NodePositions& nodes, int sender, int relay) {
  return s.formation.relay == FormationParams::Relay::kAny || nearer_the_bs(nodes, relay, sender);
}

bool can_relay(const std::vector<UavStatus>& status, const Formation& hops, int sender, int relay) {
  return relay != sender && status[relay - 1].alive && !hops.would_cycle(sender, relay);
}

}  // namespace skyweave
