// apply_participant_qos: what of the run goes on top of a default participant profile and what
// of the profile stays (docs/protocol.md "XML profiles"). The profile is built here by hand, so no
// XML file enters the test process's Fast DDS.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include "common/transport/dds/qos.h"

namespace skyweave {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;

const dds::ParticipantIdentity kUav2{"run-7", "uav 2"};

// The kernel's net.core.rmem_max, read here on its own; 0 where it is unreadable or below 64 KiB.
std::uint32_t rmem_max() {
  std::ifstream in("/proc/sys/net/core/rmem_max");
  std::uint64_t v = 0;
  return (in >> v) && v >= 65536 ? static_cast<std::uint32_t>(v) : 0;
}

std::string user_data(const fdds::DomainParticipantQos& qos) {
  const auto& v = qos.user_data().data_vec();
  return std::string(v.begin(), v.end());
}

// A profile's server: GUID prefix of server id 1 at 127.0.0.1:port.
eprosima::fastdds::rtps::RemoteServerAttributes server_at(std::uint32_t port) {
  eprosima::fastdds::rtps::RemoteServerAttributes server;
  server.ReadguidPrefix("44.53.01.5f.45.50.52.4f.53.49.4d.41");
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(l, "127.0.0.1");
  l.port = port;
  server.metatrafficUnicastLocatorList.push_back(l);
  return server;
}

TEST(ParticipantQos, WithoutAProfileNameTheRunNamesTheParticipant) {
  fdds::DomainParticipantQos qos;  // Fast DDS's default name, "RTPSParticipant"
  dds::apply_participant_qos(qos, DdsConfig{}, kUav2);
  EXPECT_EQ(qos.name().to_string(), "skyweave run-7 uav 2");
  EXPECT_EQ(user_data(qos), "run_id=run-7;self=uav 2");
}

TEST(ParticipantQos, AProfileNameComesFirstThenTheProcess) {
  fdds::DomainParticipantQos qos;
  qos.name("fleet-a");
  qos.user_data().data_vec({'x'});
  dds::apply_participant_qos(qos, DdsConfig{}, kUav2);
  EXPECT_EQ(qos.name().to_string(), "fleet-a uav 2");
  EXPECT_EQ(user_data(qos), "run_id=run-7;self=uav 2");  // the run's, always
}

TEST(ParticipantQos, TransportDefaultKeepsTheProfilesAndUdpReplacesThem) {
  fdds::DomainParticipantQos profile;
  profile.transport().use_builtin_transports = false;
  auto tuned = std::make_shared<UDPv4TransportDescriptor>();
  tuned->receiveBufferSize = 4194304;
  profile.transport().user_transports.push_back(tuned);

  fdds::DomainParticipantQos kept = profile;
  dds::apply_participant_qos(kept, DdsConfig{}, kUav2);
  EXPECT_FALSE(kept.transport().use_builtin_transports);
  ASSERT_EQ(kept.transport().user_transports.size(), 1u);
  EXPECT_EQ(kept.transport().user_transports[0], tuned);

  fdds::DomainParticipantQos replaced = profile;
  DdsConfig udp;
  udp.transport = "udp";
  dds::apply_participant_qos(replaced, udp, kUav2);
  ASSERT_EQ(replaced.transport().user_transports.size(), 1u);
  const auto fresh =
      std::dynamic_pointer_cast<UDPv4TransportDescriptor>(replaced.transport().user_transports[0]);
  ASSERT_NE(fresh, nullptr);
  EXPECT_NE(fresh, tuned);
  EXPECT_EQ(fresh->receiveBufferSize, rmem_max());  // dds.udp_receive_buffer_kb 0: auto
}

TEST(ParticipantQos, UdpSocketsAskForTheConfiguredReceiveBuffer) {
  DdsConfig asked;
  asked.udp_receive_buffer_kb = 256;
  EXPECT_EQ(dds::udp_receive_buffer_bytes(asked), 262144u);           // 256 x 1024
  EXPECT_EQ(dds::udp_receive_buffer_bytes(DdsConfig{}), rmem_max());  // 0 = auto
  // dds.transport udp: the one UDPv4 descriptor asks for it.
  DdsConfig udp = asked;
  udp.transport = "udp";
  fdds::DomainParticipantQos alone;
  dds::apply_participant_qos(alone, udp, kUav2);
  ASSERT_EQ(alone.transport().user_transports.size(), 1u);
  EXPECT_EQ(
      std::dynamic_pointer_cast<UDPv4TransportDescriptor>(alone.transport().user_transports[0])
          ->receiveBufferSize,
      262144u);
  // The builtin pair replaced for a segment: its UDPv4 asks too.
  DdsConfig segment = asked;
  segment.shm_segment_kb = 2048;
  fdds::DomainParticipantQos pair;
  dds::apply_participant_qos(pair, segment, kUav2);
  ASSERT_EQ(pair.transport().user_transports.size(), 2u);
  EXPECT_EQ(std::dynamic_pointer_cast<UDPv4TransportDescriptor>(pair.transport().user_transports[1])
                ->receiveBufferSize,
            262144u);
  // Fast DDS's builtins take it from the transport QoS; a profile's own size stays.
  fdds::DomainParticipantQos builtin;
  dds::apply_participant_qos(builtin, asked, kUav2);
  EXPECT_TRUE(builtin.transport().use_builtin_transports);
  EXPECT_EQ(builtin.transport().listen_socket_buffer_size, 262144u);
  fdds::DomainParticipantQos profile;
  profile.transport().listen_socket_buffer_size = 100000;
  dds::apply_participant_qos(profile, asked, kUav2);
  EXPECT_EQ(profile.transport().listen_socket_buffer_size, 100000u);
}

TEST(ParticipantQos, AShmSegmentSizeReplacesTheBuiltinsButNotAProfilesTransports) {
  DdsConfig segment;
  segment.shm_segment_kb = 2048;
  // No profile: Fast DDS's builtin pair, shared memory with 2 MiB (2048 x 1024 bytes) and UDPv4.
  fdds::DomainParticipantQos builtin;
  ASSERT_TRUE(builtin.transport().use_builtin_transports);
  dds::apply_participant_qos(builtin, segment, kUav2);
  EXPECT_FALSE(builtin.transport().use_builtin_transports);
  ASSERT_EQ(builtin.transport().user_transports.size(), 2u);
  const auto shm = std::dynamic_pointer_cast<SharedMemTransportDescriptor>(
      builtin.transport().user_transports[0]);
  ASSERT_NE(shm, nullptr);
  EXPECT_EQ(shm->segment_size(), 2097152u);
  EXPECT_NE(
      std::dynamic_pointer_cast<UDPv4TransportDescriptor>(builtin.transport().user_transports[1]),
      nullptr);
  // dds.transport shm: that one transport, with the segment.
  DdsConfig only_shm = segment;
  only_shm.transport = "shm";
  fdds::DomainParticipantQos alone;
  dds::apply_participant_qos(alone, only_shm, kUav2);
  ASSERT_EQ(alone.transport().user_transports.size(), 1u);
  EXPECT_EQ(
      std::dynamic_pointer_cast<SharedMemTransportDescriptor>(alone.transport().user_transports[0])
          ->segment_size(),
      2097152u);
  // A profile's own transports stay as they are.
  fdds::DomainParticipantQos profile;
  profile.transport().use_builtin_transports = false;
  auto tuned = std::make_shared<SharedMemTransportDescriptor>();
  profile.transport().user_transports.push_back(tuned);
  dds::apply_participant_qos(profile, segment, kUav2);
  ASSERT_EQ(profile.transport().user_transports.size(), 1u);
  EXPECT_EQ(profile.transport().user_transports[0], tuned);
  EXPECT_EQ(tuned->segment_size(), SharedMemTransportDescriptor().segment_size());
  // 0: Fast DDS's builtins untouched.
  fdds::DomainParticipantQos untouched;
  dds::apply_participant_qos(untouched, DdsConfig{}, kUav2);
  EXPECT_TRUE(untouched.transport().use_builtin_transports);
  EXPECT_TRUE(untouched.transport().user_transports.empty());
}

TEST(ParticipantQos, HubsReplaceTheProfilesDiscoveryServer) {
  fdds::DomainParticipantQos qos;
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.push_back(server_at(11811));
  DdsConfig hubs;
  hubs.domain = 150 + ::getpid() % 50;
  hubs.discovery = "hubs";
  const dds::HubPeers peers{2, {0, 1}};
  dds::apply_participant_qos(qos, hubs, kUav2, &peers);
  EXPECT_EQ(discovery.discoveryProtocol, rtps::DiscoveryProtocol_t::SIMPLE);
  EXPECT_TRUE(discovery.m_DiscoveryServers.empty());
  // Participant 2 of domain d listens on 7400 + 250 d + 10 + 2 * 2.
  const auto& own = qos.wire_protocol().builtin.metatrafficUnicastLocatorList;
  ASSERT_EQ(own.size(), 1u);
  EXPECT_EQ(own.begin()->port, static_cast<std::uint32_t>(7400 + 250 * hubs.domain + 14));
  EXPECT_EQ(qos.wire_protocol().builtin.initialPeersList.size(), 2u);
}

TEST(ParticipantQos, HubsOverAProfileWithoutUdpSayWhy) {
  fdds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(std::make_shared<SharedMemTransportDescriptor>());
  DdsConfig hubs;
  hubs.domain = 150 + ::getpid() % 50;
  hubs.discovery = "hubs";
  const dds::HubPeers peers{0, {1}};
  try {
    dds::apply_participant_qos(qos, hubs, kUav2, &peers);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "dds.discovery hubs announces over UDP loopback, but the default participant "
              "profile's transports (which dds.transport default keeps) have no UDPv4: set "
              "dds.transport udp or dds.discovery simple");
  }
}

TEST(ParticipantQos, TheRunsDiscoveryServerReplacesTheProfiles) {
  fdds::DomainParticipantQos qos;
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.push_back(server_at(11811));
  DdsConfig server;
  server.discovery_server = "127.0.0.1:11900";
  dds::apply_participant_qos(qos, server, kUav2);
  EXPECT_EQ(discovery.discoveryProtocol, rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(discovery.m_DiscoveryServers.size(), 1u);
  const auto& only = discovery.m_DiscoveryServers.front();
  EXPECT_EQ(only.metatrafficUnicastLocatorList.begin()->port, 11900u);
  std::ostringstream prefix;
  prefix << only.guidPrefix;
  EXPECT_EQ(prefix.str(), "44.53.00.5f.45.50.52.4f.53.49.4d.41");  // server id 0's
}

// Data sharing is left to the profile (Fast DDS's default: automatic) only with transport
// `default`; `shm` and `udp` turn it off on both ends, so samples cross the transport asked for.
TEST(EndpointQos, DataSharingIsOffUnlessTransportDefault) {
  struct Case {
    std::string transport;
    bool left_to_profile;
  };
  for (const Case& c : {Case{"default", true}, Case{"udp", false}, Case{"shm", false}}) {
    DdsConfig dds;
    dds.transport = c.transport;
    fdds::DataWriterQos writer;
    fdds::DataReaderQos reader;
    const fdds::DataSharingKind before = writer.data_sharing().kind();
    ASSERT_NE(before, fdds::OFF);  // Fast DDS's default, so that "left alone" can be seen
    dds::apply_writer_qos(writer, Topic::kPolicy, dds);
    dds::apply_reader_qos(reader, Topic::kPolicy, dds);
    const fdds::DataSharingKind expected = c.left_to_profile ? before : fdds::OFF;
    EXPECT_EQ(writer.data_sharing().kind(), expected) << c.transport;
    EXPECT_EQ(reader.data_sharing().kind(), expected) << c.transport;
  }
}

// dds.heartbeat_ms and dds.nack_delay_ms become the writers' reliability timing, whole seconds
// and nanoseconds apart.
TEST(EndpointQos, HeartbeatAndNackDelayComeFromTheConfig) {
  DdsConfig dds;
  dds.heartbeat_ms = 1500.25;
  dds.nack_delay_ms = 2;
  fdds::DataWriterQos writer;
  dds::apply_writer_qos(writer, Topic::kAction, dds);
  const auto& times = writer.reliable_writer_qos().times;
  EXPECT_EQ(times.heartbeatPeriod.seconds, 1);
  EXPECT_EQ(times.heartbeatPeriod.nanosec, 500'250'000u);
  EXPECT_EQ(times.nackResponseDelay.seconds, 0);
  EXPECT_EQ(times.nackResponseDelay.nanosec, 2'000'000u);
}

// dds.nack_suppression_ms becomes every writer's NACK suppression; auto (0) is a quarter of the
// heartbeat: 25 ms of a participant told of no swarm, 100 ms of one resolved for 64 UAVs (whose
// heartbeat is 400 ms), 250 ms beside a set heartbeat of 1 s.
TEST(EndpointQos, NackSuppressionIsTheConfigsOrAQuarterOfTheHeartbeat) {
  DdsConfig set;
  set.nack_suppression_ms = 2500.5;
  DdsConfig slow;
  slow.heartbeat_ms = 1000;
  for (const auto& [config, seconds, nanosec] : {std::tuple{DdsConfig{}, 0, 25'000'000u},
                                                 {DdsConfig{}.of_swarm(64), 0, 100'000'000u},
                                                 {slow, 0, 250'000'000u},
                                                 {set, 2, 500'500'000u},
                                                 {set.of_swarm(64), 2, 500'500'000u}}) {
    const double ms = config.nack_suppression_ms;
    for (const Topic topic : {Topic::kObservation, Topic::kPolicy, Topic::kMetrics}) {
      fdds::DataWriterQos writer;
      dds::apply_writer_qos(writer, topic, config);
      const auto& d = writer.reliable_writer_qos().times.nackSupressionDuration;
      EXPECT_EQ(d.seconds, seconds) << ms;
      EXPECT_EQ(d.nanosec, nanosec) << ms;
    }
  }
}

// A period left at 0 (auto) by a participant told of no swarm is the smallest swarm's: 100 ms.
TEST(EndpointQos, AnAutoHeartbeatOfNoSwarmIsAHundredMilliseconds) {
  fdds::DataWriterQos writer;
  dds::apply_writer_qos(writer, Topic::kStatus, DdsConfig{});
  const auto& times = writer.reliable_writer_qos().times;
  EXPECT_EQ(times.heartbeatPeriod.seconds, 0);
  EXPECT_EQ(times.heartbeatPeriod.nanosec, 100'000'000u);
}

}  // namespace
}  // namespace skyweave
