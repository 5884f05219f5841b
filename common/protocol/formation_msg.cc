#include "common/protocol/formation_msg.h"

#include <cmath>

namespace skyweave {

msg::FormationUpdate formation_update(const FormationDecision& d, const std::string& run_id,
                                      std::uint32_t episode, std::uint32_t slot) {
  msg::FormationUpdate f;
  f.run_id() = run_id;
  f.episode(episode);
  f.slot(slot);
  f.version(d.formation.version);
  f.changed(d.changed);
  const int n = d.formation.uav_count();
  f.next_hop().resize(n);
  f.channels().resize(n);
  for (int i = 1; i <= n; ++i) {
    f.next_hop()[i - 1] = static_cast<std::uint16_t>(d.formation.next_hop(i));
    f.channels()[i - 1] = d.formation.link(i).channels;
  }
  f.cost(d.scores.cost);
  f.balance(d.scores.balance);
  return f;
}

std::optional<Formation> read_formation(const msg::FormationUpdate& f, int uavs, int subchannels,
                                        std::string* why) {
  const auto n = static_cast<std::size_t>(uavs);
  if (f.next_hop().size() != n || f.channels().size() != n) {
    *why = "formation for " + std::to_string(f.next_hop().size()) + " UAVs, the run has " +
           std::to_string(uavs);
    return std::nullopt;
  }
  if (f.cost().size() != n || f.balance().size() != n) {
    *why = "scores for the wrong number of UAVs";
    return std::nullopt;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(f.cost()[i]) || !std::isfinite(f.balance()[i])) {
      *why = "non-finite score";
      return std::nullopt;
    }
  }
  Formation formation(uavs);
  formation.version = f.version();
  for (int i = 1; i <= uavs; ++i) {
    formation.link(i) = Link{f.next_hop()[i - 1], f.channels()[i - 1]};
  }
  if (auto error = formation.check(subchannels)) {
    *why = *error;
    return std::nullopt;
  }
  return formation;
}

FormationScores read_scores(const msg::FormationUpdate& f) {
  return FormationScores{f.cost(), f.balance()};
}

}  // namespace skyweave
