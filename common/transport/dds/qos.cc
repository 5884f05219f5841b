#include "common/transport/dds/qos.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/PortParameters.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

namespace skyweave::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

struct TopicQos {
  bool keep_all = false;
  int depth = 1;  // KEEP_LAST depth (per instance for keyed topics)
  bool transient_local = false;
};

TopicQos topic_qos(Topic kind) {
  switch (kind) {
    case Topic::kSlot:
      return {false, 16, false};
    case Topic::kObservation:
    case Topic::kProposal:
    case Topic::kAction:
    case Topic::kStatus:
      return {false, 64, false};
    case Topic::kExperience:
      return {true, 0, false};
    case Topic::kFormation:
      return {false, 64, true};
    case Topic::kPolicy:
      return {false, 8, true};
    case Topic::kMetrics:
      return {true, 0, false};
    case Topic::kReady:
      return {false, 1, true};
  }
  throw std::logic_error("qos: unknown topic");
}

// Fast DDS sizes a KEEP_LAST history as depth x max_instances, so instances need a finite bound:
// 4096 covers every UAV the IDL allows (1024) plus env, bs, launcher. KEEP_ALL is bounded only by
// the run's length: readers take every sample at once, so histories empty on acknowledgement.
constexpr int kMaxInstances = 4096;

void apply_limits(fdds::ResourceLimitsQosPolicy& limits, const TopicQos& q) {
  limits.max_instances = kMaxInstances;
  if (q.keep_all) {
    limits.max_samples = fdds::LENGTH_UNLIMITED;
    limits.max_samples_per_instance = fdds::LENGTH_UNLIMITED;
  } else {
    limits.max_samples = q.depth * kMaxInstances;
    limits.max_samples_per_instance = q.depth;
  }
  limits.allocated_samples = 4;
}

void apply_history(fdds::HistoryQosPolicy& history, const TopicQos& q) {
  history.kind = q.keep_all ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  history.depth = q.keep_all ? 1 : q.depth;
}

rtps::Locator_t server_locator(const std::string& host_port) {
  const auto colon = host_port.rfind(':');
  const std::string allowed = "HOST:PORT, e.g. 127.0.0.1:11811";
  if (colon == std::string::npos || colon == 0 || colon + 1 == host_port.size()) {
    throw std::runtime_error("dds.discovery_server: '" + host_port + "' is not " + allowed);
  }
  std::string host = host_port.substr(0, colon);
  int port = 0;
  try {
    std::size_t used = 0;
    port = std::stoi(host_port.substr(colon + 1), &used);
    if (used != host_port.size() - colon - 1) port = 0;
  } catch (const std::exception&) {
    port = 0;
  }
  if (port < 1 || port > 65535) {
    throw std::runtime_error("dds.discovery_server: port of '" + host_port +
                             "' must be in [1, 65535]");
  }
  if (!rtps::IPLocator::isIPv4(host)) {
    // docker-compose names the server by service name.
    const auto resolved = rtps::IPLocator::resolveNameDNS(host).first;
    if (resolved.empty()) {
      throw std::runtime_error("dds.discovery_server: cannot resolve host '" + host + "'");
    }
    host = *resolved.begin();
  }
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(locator, host);
  locator.port = static_cast<std::uint32_t>(port);
  return locator;
}

void apply_reliability_timing(fdds::DataWriterQos& qos) {
  auto& times = qos.reliable_writer_qos().times;
  times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100'000'000);
  times.nackResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
}

bool udp_port_taken(std::uint32_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;  // cannot tell: let Fast DDS try
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  const bool taken =
      ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 && errno == EADDRINUSE;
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
  return std::uint64_t{p.portBase} + std::uint64_t{p.domainIDGain} * static_cast<std::uint64_t>(domain) +
         offset + std::uint64_t{p.participantIDGain} * static_cast<std::uint64_t>(id);
}

// Whether participant `id` of `domain` could listen on its fixed ports: both in range and free.
bool hub_ports_usable(const rtps::PortParameters& p, int domain, int id) {
  for (const std::uint16_t offset : {p.offsetd1, p.offsetd3}) {
    const std::uint64_t port = rtps_port(p, domain, id, offset);
    if (port > 65535 || udp_port_taken(static_cast<std::uint32_t>(port))) return false;
  }
  return true;
}

// A fixed participant id gives fixed discovery ports (the RTPS port mapping), so each process
// knows where its peers listen without multicast; an explicit metatraffic unicast locator and
// no multicast one keep Fast DDS from joining the multicast group at all.
void apply_hub_discovery(fdds::DomainParticipantQos& qos, const DdsConfig& dds, const HubPeers& hubs) {
  auto& wire = qos.wire_protocol();
  // Fast DDS would not say that another run holds a port; its processes would just never hear
  // from each other. (Simple discovery moves on to the next free port instead.)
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
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(loopback(port_of(hubs.participant_id)));
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.initialPeersList.clear();
  for (int peer : hubs.peers) builtin.initialPeersList.push_back(loopback(port_of(peer)));
}

bool data_sharing_allowed(const DdsConfig& dds) {
  // Data sharing is Fast DDS's own same-host path; with an explicit transport it would bypass
  // the transport that was asked for (and measured).
  return dds.transport == "default";
}

}  // namespace

void apply_participant_qos(fdds::DomainParticipantQos& qos, const DdsConfig& dds,
                           const std::string& name, const std::string& user_data,
                           const HubPeers* hubs) {
  qos.name(name);
  qos.user_data().data_vec(std::vector<rtps::octet>(user_data.begin(), user_data.end()));
  // Every process's participant starts from the same unicast ports and moves on to the next free
  // ones; Fast DDS gives up after 100 tries, so the 101st process on a host had no port of its
  // own and never finished discovery (N = 128 stalled at exactly "100 of 130" matched). Enough for
  // every UAV the IDL allows, plus env, bs and launcher.
  qos.wire_protocol().builtin.mutation_tries = 4096;

  if (hubs != nullptr) apply_hub_discovery(qos, dds, *hubs);

  auto& transport = qos.transport();
  if (dds.transport == "shm") {
    transport.use_builtin_transports = false;
    transport.user_transports.clear();
    transport.user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  } else if (dds.transport == "udp") {
    transport.use_builtin_transports = false;
    transport.user_transports.clear();
    transport.user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  } else if (dds.transport != "default") {
    throw std::runtime_error("dds.transport: '" + dds.transport +
                             "' is not one of default, shm, udp");
  }

  if (!dds.discovery_server.empty()) {
    if (dds.transport == "shm") {
      throw std::runtime_error(
          "dds.discovery_server needs UDP to reach the server: use dds.transport default or udp");
    }
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    server.ReadguidPrefix(kDiscoveryServerPrefix);
    server.metatrafficUnicastLocatorList.push_back(server_locator(dds.discovery_server));
    discovery.m_DiscoveryServers.push_back(server);
  }
}

bool hub_ports_free(int domain, int participants) {
  const rtps::PortParameters ports;  // Fast DDS's defaults: what every process of a swarm uses
  for (int id = 0; id < participants; ++id) {
    if (!hub_ports_usable(ports, domain, id)) return false;
  }
  return true;
}

void apply_writer_qos(fdds::DataWriterQos& qos, Topic kind, const DdsConfig& dds) {
  const TopicQos q = topic_qos(kind);
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  // KEEP_ALL writers block when full; give a slow reader time instead of failing the write.
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(5, 0);
  qos.durability().kind =
      q.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  apply_history(qos.history(), q);
  apply_limits(qos.resource_limits(), q);
  qos.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  apply_reliability_timing(qos);
  if (!data_sharing_allowed(dds)) qos.data_sharing().off();
}

void apply_reader_qos(fdds::DataReaderQos& qos, Topic kind, const DdsConfig& dds) {
  const TopicQos q = topic_qos(kind);
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind =
      q.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  apply_history(qos.history(), q);
  apply_limits(qos.resource_limits(), q);
  qos.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  // Answer a heartbeat at once: lockstep waits on every recovered packet.
  qos.reliable_reader_qos().times.heartbeatResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
  if (!data_sharing_allowed(dds)) qos.data_sharing().off();
}

}  // namespace skyweave::dds
