#include "common/transport/dds/hub_discovery.h"

#include <arpa/inet.h>
#include <fastdds/rtps/common/PortParameters.h>
#include <fastrtps/utils/IPLocator.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fstream>
#include <stdexcept>
#include <string>

namespace skyweave::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

bool udp_port_taken(std::uint32_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;  // cannot tell: let Fast DDS try
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  const bool taken = ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 &&
                     errno == EADDRINUSE;
  ::close(fd);
  return taken;
}

rtps::Locator_t loopback(std::uint32_t port) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(l, "127.0.0.1");
  l.port = port;
  return l;
}

// The RTPS port mapping (PortParameters::getUnicastPort, which exits the process on overflow):
// `offset` offsetd1 for discovery, offsetd3 for user data.
std::uint64_t rtps_port(const rtps::PortParameters& p, int domain, int id, std::uint16_t offset) {
  return std::uint64_t{p.portBase} +
         std::uint64_t{p.domainIDGain} * static_cast<std::uint64_t>(domain) + offset +
         std::uint64_t{p.participantIDGain} * static_cast<std::uint64_t>(id);
}

// Whether participant `id` of `domain` could listen on its fixed ports: both in range and free.
bool hub_ports_usable(const rtps::PortParameters& p, int domain, int id) {
  for (const std::uint16_t offset : {p.offsetd1, p.offsetd3}) {
    const std::uint64_t port = rtps_port(p, domain, id, offset);
    if (port > 65535 || udp_port_taken(static_cast<std::uint32_t>(port))) return false;
  }
  return true;
}

}  // namespace

// An explicit metatraffic unicast locator and no multicast one keep Fast DDS from joining the
// multicast group at all.
void apply_hub_discovery(fdds::DomainParticipantQos& qos, const DdsConfig& dds,
                         const HubPeers& hubs) {
  auto& wire = qos.wire_protocol();
  // (Simple discovery moves on to the next free port instead.)
  if (!hub_ports_usable(wire.port, dds.domain, hubs.participant_id)) {
    throw std::runtime_error("dds.discovery hubs: the UDP ports of participant " +
                             std::to_string(hubs.participant_id) + " on dds.domain " +
                             std::to_string(dds.domain) +
                             " are taken (another run on that domain?) or beyond 65535: choose "
                             "another dds.domain, or dds.discovery simple");
  }
  auto port_of = [&](int id) {
    return static_cast<std::uint32_t>(rtps_port(wire.port, dds.domain, id, wire.port.offsetd1));
  };
  wire.participant_id = hubs.participant_id;
  auto& builtin = wire.builtin;
  // Hubs replace whatever discovery the XML profile set (a discovery server's client, say).
  builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::SIMPLE;
  builtin.discovery_config.m_DiscoveryServers.clear();
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(loopback(port_of(hubs.participant_id)));
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.initialPeersList.clear();
  for (int peer : hubs.peers) builtin.initialPeersList.push_back(loopback(port_of(peer)));
  // A participant announces itself 5 times 100 ms apart when it starts (Fast DDS's default), then
  // every 3 s. Processes of a swarm start over a second or more (the launcher's participant after
  // it started every child), and one whose peer had not heard it then waited for the next periodic
  // announcement: N = 32 started in 4.3 s in 5 of 6 runs (2-core VM). Announcing 20 times over
  // 2 s it started in 1.4 s in 8 of 8; each process announces only to its peers, so the extra
  // announcements are a few hundred datagrams at the hubs.
  builtin.discovery_config.initial_announcements.count = 20;
  builtin.discovery_config.initial_announcements.period =
      eprosima::fastrtps::Duration_t(0, 100'000'000);
}

int free_participant_id(int domain, int from) {
  const rtps::PortParameters ports;
  for (int id = from; id < from + 64; ++id) {
    if (hub_ports_usable(ports, domain, id)) return id;
  }
  throw std::runtime_error("dds: no participant id from " + std::to_string(from) + " to " +
                           std::to_string(from + 63) + " has its UDP ports free on dds.domain " +
                           std::to_string(domain));
}

HubPeers outside_hub_peers(int domain, int participants) {
  HubPeers hubs;
  for (int id = 0; id < participants; ++id) hubs.peers.push_back(id);
  hubs.participant_id = free_participant_id(domain, participants);
  return hubs;
}

bool hub_ports_below_ephemeral(int domain, int participants) {
  std::uint64_t first_ephemeral = 32768;
  if (std::ifstream range("/proc/sys/net/ipv4/ip_local_port_range"); range)
    range >> first_ephemeral;
  const rtps::PortParameters ports;
  const std::uint16_t highest = std::max(ports.offsetd1, ports.offsetd3);
  return participants <= 0 || rtps_port(ports, domain, participants - 1, highest) < first_ephemeral;
}

bool hub_ports_free(int domain, int participants) {
  const rtps::PortParameters ports;  // Fast DDS's defaults: what every process of a swarm uses
  for (int id = 0; id < participants; ++id) {
    if (!hub_ports_usable(ports, domain, id)) return false;
  }
  return true;
}

}  // namespace skyweave::dds
