#include "common/transport/static_endpoints.h"

#include <stdexcept>

namespace skyweave {

std::vector<ParticipantEndpoints> numbered_endpoints(const std::vector<Participant>& all,
                                                     int most) {
  std::vector<ParticipantEndpoints> numbered;
  int id = 1;
  const auto add = [&](ParticipantEndpoints& p, bool writer, Topic t, std::string partition) {
    if (id > most) {
      throw std::invalid_argument("static endpoint discovery: the run has more than " +
                                  std::to_string(most) + " endpoints");
    }
    p.endpoints.push_back({writer, t, std::move(partition), id++});
  };
  for (const Participant& p : all) {
    ParticipantEndpoints& out = numbered.emplace_back(ParticipantEndpoints{p.name, {}});
    for (int k = 0; k < kTopicCount; ++k) {
      const auto t = static_cast<Topic>(k);
      for (const Route& r : write_routes(all, p.name, t)) add(out, true, t, r.partition);
    }
    for (int k = 0; k < kTopicCount; ++k) {
      const auto t = static_cast<Topic>(k);
      if (p.subscribes & topic_bit(t)) add(out, false, t, read_partition(all, p, t));
    }
  }
  return numbered;
}

StaticPeers static_peers(const std::vector<Participant>& all, const std::string& self) {
  std::vector<ParticipantEndpoints> numbered = numbered_endpoints(all);
  StaticPeers told;
  told.own = numbered[static_cast<std::size_t>(participant_index(all, self))];
  for (const int k : discovery_peers(all, self)) {
    told.peers.push_back(std::move(numbered[static_cast<std::size_t>(k)]));
  }
  return told;
}

int endpoint_id(const ParticipantEndpoints& own, bool writer, Topic topic,
                const std::string& partition) {
  for (const NumberedEndpoint& e : own.endpoints) {
    if (e.writer == writer && e.topic == topic && e.partition == partition) return e.id;
  }
  throw std::logic_error("static endpoint discovery: " + own.name + " has no " +
                         (writer ? "writer" : "reader") + " of " + topic_name(topic) +
                         " in partition '" + partition + "' in the run's topology");
}

}  // namespace skyweave
