// dds.endpoint_discovery static (docs/protocol.md "Static endpoint discovery"): every process
// numbers every endpoint of the run the same way from the run's topology, so each knows its
// peers' readers and writers, and the ids they carry, without a message about them. Transport-
// neutral: the DDS adapter turns it into Fast DDS's static discovery description.
#pragma once

#include <string>
#include <vector>

#include "common/transport/topology.h"

namespace skyweave {

// One reader or writer: its topic (by kind; the DDS topic is topic_name(topic)), the partition
// it reads or writes in, and its id, unique over the whole run (1, 2, ...).
struct NumberedEndpoint {
  bool writer = false;
  Topic topic = Topic::kSlot;
  std::string partition;
  int id = 0;
};

struct ParticipantEndpoints {
  std::string name;
  std::vector<NumberedEndpoint> endpoints;
};

// Every participant of `all`, in order, with its endpoints in the order its process creates
// them: its writers by topic and, within a topic, by write_routes; then one reader per topic it
// subscribes, in read_partition(all, ...). Ids count up from 1 through the participants in order.
// Throws std::invalid_argument beyond `most` endpoints (Fast DDS takes the ids as 16-bit signed
// integers).
inline constexpr int kMostStaticEndpoints = 32767;
std::vector<ParticipantEndpoints> numbered_endpoints(const std::vector<Participant>& all,
                                                     int most = kMostStaticEndpoints);

// What `self` is told: its own endpoints, and those of the participants it discovers
// (discovery_peers) and of no other (they would cost memory alone).
struct StaticPeers {
  ParticipantEndpoints own;
  std::vector<ParticipantEndpoints> peers;
};
StaticPeers static_peers(const std::vector<Participant>& all, const std::string& self);

// The id of `own`'s writer (or reader) of `topic` in `partition`. Throws std::logic_error when it
// has none: the process would create an endpoint no peer was told of, and it would never match.
int endpoint_id(const ParticipantEndpoints& own, bool writer, Topic topic,
                const std::string& partition);

}  // namespace skyweave
