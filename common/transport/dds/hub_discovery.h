// dds.discovery hubs (docs/performance.md): one host, no multicast, and each
// process announcing itself only to the participants it shares a topic with. A fixed participant
// id gives fixed discovery and data ports (the RTPS port mapping: participant p of domain d
// listens for discovery on 7400 + 250 d + 10 + 2 p, for data on 7400 + 250 d + 11 + 2 p), so each
// process knows where its peers listen. Internal to the DDS adapter, free of Fast DDS headers.
#pragma once

#include <vector>

#include "common/io/config.h"

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

namespace skyweave::dds {

// This participant's id and the ids of the participants it announces itself to (the run's
// topology: participant_index and discovery_peers in common/transport/topology.h).
struct HubPeers {
  int participant_id = 0;
  std::vector<int> peers;
};

// Takes the id, listens for discovery on 127.0.0.1 at its port, announces itself to the ports of
// `hubs.peers` only and joins no multicast group. Throws std::runtime_error when the id's ports
// are taken (another run on the domain: Fast DDS would not say so, its processes would just
// never hear from each other) or beyond 65535.
void apply_hub_discovery(eprosima::fastdds::dds::DomainParticipantQos& qos, const DdsConfig& dds,
                         const HubPeers& hubs);

// The first participant id from `from` on whose discovery and data ports on `domain` are free.
// Throws std::runtime_error when none of the next 64 is.
int free_participant_id(int domain, int from);

// A participant that joins a hub run from outside (a recorder): the first id from `participants`
// on (the run's own take 0 .. participants-1) whose ports are free, announcing itself to every
// participant of the run, which answer it (Fast DDS replies to any participant it hears of).
// Throws std::runtime_error when none of the next 64 ids is free.
HubPeers outside_hub_peers(int domain, int participants);

// Whether participants 0 .. participants-1 of `domain` could take their fixed ports (free and
// below 65536): the launcher picks a domain for a swarm by it.
bool hub_ports_free(int domain, int participants);
// Whether those ports all lie below the kernel's ephemeral range
// (/proc/sys/net/ipv4/ip_local_port_range, 32768 when unreadable): no socket that any process binds
// to port 0 can then take one of them between the launcher's check and the participant's bind.
bool hub_ports_below_ephemeral(int domain, int participants);

}  // namespace skyweave::dds
