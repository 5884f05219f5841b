#include "common/transport/dds/qos.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "common/transport/dds/hub_discovery.h"
#include "common/transport/dds/profiles.h"
#include "common/transport/dds/static_discovery.h"
#include "common/transport/dds/syscall_shortcuts.h"
#include "common/transport/topic_history.h"
#include "common/transport/topology.h"
#include "common/transport/writer_binding.h"

namespace skyweave::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// Fast DDS sizes a KEEP_LAST history as depth x max_instances, so instances need a finite bound:
// 4096 covers every UAV the IDL allows (1024) plus env, bs, launcher. KEEP_ALL is bounded only by
// the run's length: readers take every sample at once, so histories empty on acknowledgement.
constexpr int kMaxInstances = 4096;

void apply_limits(fdds::ResourceLimitsQosPolicy& limits, const TopicHistory& q) {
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

void apply_history(fdds::HistoryQosPolicy& history, const TopicHistory& q) {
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

eprosima::fastrtps::Duration_t duration_of_ms(double ms) {
  const auto ns = static_cast<std::int64_t>(std::llround(ms * 1e6));
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1'000'000'000),
                                        static_cast<std::uint32_t>(ns % 1'000'000'000));
}

// Fast DDS's defaults (heartbeat 3 s, NACK response 5 ms) would stall a lockstep slot for 3 s
// after one lost packet; on lossy links a shorter heartbeat finds a loss sooner. A heartbeat_ms
// (or a NACK suppression) still 0 (auto) here comes from a participant told of no swarm (the
// ping-pong): the period of the smallest one.
void apply_reliability_timing(fdds::DataWriterQos& qos, const DdsConfig& dds) {
  auto& times = qos.reliable_writer_qos().times;
  times.heartbeatPeriod = duration_of_ms(dds.heartbeat_period_ms(1));
  times.nackResponseDelay = duration_of_ms(dds.nack_delay_ms);
  times.nackSupressionDuration = duration_of_ms(dds.nack_suppression_period_ms(1));
}

bool data_sharing_allowed(const DdsConfig& dds) {
  // Data sharing is Fast DDS's own same-host path; with an explicit transport it would bypass
  // the transport that was asked for (and measured). With `default` the XML profile's
  // data_writer/data_reader profiles decide (Fast DDS's own default: automatic).
  return dds.transport == "default";
}

}  // namespace

namespace {

void apply_security(fdds::DomainParticipantQos& qos, const std::string& dir,
                    const std::string& role) {
  const std::filesystem::path folder(dir);
  // "uav 3" -> uav-3.pem, uav-3.key, uav-3.permissions.p7s.
  const std::string stem = role_file_stem(role);
  auto file = [&](const std::string& name) {
    const std::filesystem::path path = folder / name;
    if (!std::filesystem::is_regular_file(path)) {
      throw std::runtime_error("dds.security.dir: " + path.string() + " is missing (" + role +
                               "'s; scripts/make-certs.sh DIR N makes every role's)");
    }
    return "file://" + std::filesystem::absolute(path).string();
  };
  auto& p = qos.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file("ca.pem"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(stem + ".pem"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(stem + ".key"));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", file("ca.pem"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file("governance.p7s"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                 file(stem + ".permissions.p7s"));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

std::uint32_t udp_receive_buffer_bytes(const DdsConfig& dds) {
  if (dds.udp_receive_buffer_kb > 0)
    return static_cast<std::uint32_t>(dds.udp_receive_buffer_kb) * 1024U;
  std::uint64_t most = 0;
  // Below Fast DDS's largest UDP message the transport would refuse to start: keep the default.
  if (std::ifstream in("/proc/sys/net/core/rmem_max"); !(in >> most) || most < 65536) return 0;
  return static_cast<std::uint32_t>(
      std::min<std::uint64_t>(most, std::numeric_limits<std::int32_t>::max()));
}

std::string participant_name(const std::string& profile_name, const std::string& run_id,
                             const std::string& self) {
  // A profile that names nothing leaves Fast DDS's own default name.
  return profile_name == fdds::PARTICIPANT_QOS_DEFAULT.name().to_string()
             ? "skyweave " + run_id + " " + self
             : profile_name + " " + self;
}

void apply_participant_qos(fdds::DomainParticipantQos& qos, const DdsConfig& dds,
                           const ParticipantIdentity& who, const HubPeers* hubs,
                           const StaticPeers* told) {
  // Links syscall_shortcuts.cc into every program that makes a participant.
  static_cast<void>(syscall_shortcuts_in_use());
  const std::string profile_name = qos.name().to_string();
  qos.name(participant_name(profile_name, who.run_id, who.self));
  if (told != nullptr) {
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.use_SIMPLE_EndpointDiscoveryProtocol = false;
    discovery.use_STATIC_EndpointDiscoveryProtocol = true;
    // Every peer takes its name from the same profile (the run's processes share one).
    const std::string xml = static_discovery_xml(*told, dds, [&](const std::string& peer) {
      return participant_name(profile_name, who.run_id, peer);
    });
    discovery.static_edp_xml_config(("data://" + xml).c_str());
  }
  const std::string user_data = claim_user_data(who.run_id, who.self, who.rejoin);
  qos.user_data().data_vec(std::vector<rtps::octet>(user_data.begin(), user_data.end()));
  // Every process's participant starts from the same unicast ports and moves on to the next free
  // ones; Fast DDS gives up after 100 tries, so the 101st process on a host had no port of its
  // own and never finished discovery (N = 128 stalled at exactly "100 of 130" matched). Enough for
  // every UAV the IDL allows, plus env, bs and launcher.
  qos.wire_protocol().builtin.mutation_tries = 4096;
  if (who.participant_id >= 0) qos.wire_protocol().participant_id = who.participant_id;

  if (!dds.security_dir.empty()) apply_security(qos, dds.security_dir, who.self);

  auto& transport = qos.transport();
  const std::uint32_t receive_buffer = udp_receive_buffer_bytes(dds);
  // Fast DDS's builtin UDPv4 takes its buffer from here; a profile that set one keeps it.
  if (transport.listen_socket_buffer_size == 0)
    transport.listen_socket_buffer_size = receive_buffer;
  const auto udp = [receive_buffer] {
    auto d = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    d->receiveBufferSize = receive_buffer;
    return d;
  };
  const auto shm = [&dds] {
    auto d = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    if (dds.shm_segment_kb > 0)
      d->segment_size(static_cast<std::uint32_t>(dds.shm_segment_kb) * 1024U);
    return d;
  };
  if (dds.transport == "shm") {
    transport.use_builtin_transports = false;
    transport.user_transports.clear();
    transport.user_transports.push_back(shm());
  } else if (dds.transport == "default" && dds.shm_segment_kb > 0 &&
             transport.use_builtin_transports && transport.user_transports.empty()) {
    // Fast DDS's builtin pair, shared memory with the segment asked for; a profile's own
    // transports are left as the profile made them.
    transport.use_builtin_transports = false;
    transport.user_transports.push_back(shm());
    transport.user_transports.push_back(udp());
  } else if (dds.transport == "udp") {
    transport.use_builtin_transports = false;
    transport.user_transports.clear();
    transport.user_transports.push_back(udp());
  } else if (dds.transport != "default") {
    throw std::runtime_error("dds.transport: '" + dds.transport +
                             "' is not one of default, shm, udp");
  }
  const std::string no_udp = dds.transport == "shm"
                                 ? "dds.transport shm has no UDP"
                                 : "the default participant profile's transports (which "
                                   "dds.transport default keeps) have no UDPv4";
  if (hubs != nullptr) {
    if (!has_udpv4(qos)) {
      throw std::runtime_error("dds.discovery hubs announces over UDP loopback, but " + no_udp +
                               ": set dds.transport udp or dds.discovery simple");
    }
    apply_hub_discovery(qos, dds, *hubs);
  }

  if (!dds.discovery_server.empty()) {
    if (!has_udpv4(qos)) {
      throw std::runtime_error("dds.discovery_server needs UDP to reach the server, but " + no_udp +
                               ": set dds.transport udp");
    }
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    server.ReadguidPrefix(kDiscoveryServerPrefix);
    server.metatrafficUnicastLocatorList.push_back(server_locator(dds.discovery_server));
    // The run's server replaces any the profile lists.
    discovery.m_DiscoveryServers.clear();
    discovery.m_DiscoveryServers.push_back(server);
  }
}

void apply_writer_qos(fdds::DataWriterQos& qos, Topic kind, const DdsConfig& dds) {
  const TopicHistory q = topic_history(kind);
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  // KEEP_ALL writers block when full; give a slow reader time instead of failing the write.
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(5, 0);
  qos.durability().kind =
      q.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  apply_history(qos.history(), q);
  apply_limits(qos.resource_limits(), q);
  qos.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  apply_reliability_timing(qos, dds);
  if (!data_sharing_allowed(dds)) qos.data_sharing().off();
}

void apply_reader_qos(fdds::DataReaderQos& qos, Topic kind, const DdsConfig& dds) {
  const TopicHistory q = topic_history(kind);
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
