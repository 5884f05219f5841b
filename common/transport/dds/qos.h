// The QoS of every skyweave topic (docs/protocol.md) and of the participant. Internal to the DDS
// adapter; declared with forward declarations so that this header stays free of Fast DDS.
//
// Per topic (all RELIABLE; heartbeat dds.heartbeat_ms, by default 100 ms up to 16 UAVs and
// 100 ms x N / 16 above, and NACK response delay dds.nack_delay_ms, 0, because Fast DDS's 3 s
// default heartbeat would stall a lockstep slot for 3 s after one lost packet; NACK suppression
// dds.nack_suppression_ms, a quarter of the heartbeat, so that a sent sample seldom wakes the
// writer's timer thread):
//   slot                          TRANSIENT_LOCAL KEEP_LAST 16
//   observation/proposal/action/  TRANSIENT_LOCAL KEEP_LAST 64 per instance (keyed by uav)
//   status
//   experience                    TRANSIENT_LOCAL KEEP_LAST 1024 per instance (keyed; the BS
//                                                 takes every slot's sample on arrival)
//   formation                     TRANSIENT_LOCAL KEEP_LAST 64 (a late subscriber sees Phi(t))
//   policy                        TRANSIENT_LOCAL KEEP_LAST 8 per instance (weights are large;
//                                                 8 versions in flight is far beyond lockstep's 1)
//   metrics                       VOLATILE        KEEP_ALL (reliable, not best effort: a lost
//                                                 sample would lose CSV rows)
//   ready                         TRANSIENT_LOCAL KEEP_LAST 1 per instance (keyed by source)
// Transient local wherever a role reads: a role process started again after a crash gets the
// last samples of every writer (docs/protocol.md "Crash survival").
// Up to 4096 instances (Fast DDS's default of 10 would cap the swarm at 10 UAVs); writers keep
// PREALLOCATED_WITH_REALLOC with few preallocated samples so that large bounded types (Experience:
// 2 x 8192 floats) do not cost 100 x their maximum size up front.
#pragma once

#include <cstdint>
#include <string>

#include "common/io/config.h"
#include "common/transport/dds/hub_discovery.h"
#include "common/transport/message.h"
#include "common/transport/static_endpoints.h"

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
class DataWriterQos;
class DataReaderQos;
}  // namespace eprosima::fastdds::dds

namespace skyweave::dds {

// The GUID prefix of `fast-discovery-server -i 0`, which a `dds.discovery_server` must run as.
inline constexpr const char* kDiscoveryServerPrefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";

// Who a participant is. Its user data is "run_id=RUN;self=SELF"; its name "skyweave RUN SELF", or
// "NAME SELF" when the default participant profile names the participant NAME: a name the user
// chose shows in discovery, and the processes of a run still tell apart.
struct ParticipantIdentity {
  std::string run_id;
  std::string self;
  // >= 0: the participant takes this id, and the ports that follow from it, instead of the first
  // free one (hub discovery sets its own).
  int participant_id = -1;
  // A process started again in place of one that died: its user data says so (writer_binding.h).
  bool rejoin = false;
};

// The name of `self`'s participant (ParticipantIdentity): `profile_name` is the default
// participant profile's, Fast DDS's own default name when the profile names none.
std::string participant_name(const std::string& profile_name, const std::string& run_id,
                             const std::string& self);

// The run's settings on top of `qos`, the default participant profile (profiles.h): identity
// (name, user data), `dds.transport` unless `default` (which keeps the profile's transports),
// hub discovery when `hubs` is given (nullptr: the profile's discovery, Fast DDS's simple one
// unless it says otherwise), `dds.discovery_server`, and static endpoint discovery of `told`'s
// peers when `told` is given (static_discovery.h; nullptr: Fast DDS's simple endpoint
// discovery). The domain is create_participant's. Throws std::runtime_error on a bad transport
// or server address, or when hubs or a server would need UDP and the transports have none.
void apply_participant_qos(eprosima::fastdds::dds::DomainParticipantQos& qos, const DdsConfig& dds,
                           const ParticipantIdentity& who, const HubPeers* hubs = nullptr,
                           const StaticPeers* told = nullptr);

// dds.udp_receive_buffer_kb in bytes; 0 (auto) is the kernel's net.core.rmem_max, the most it
// grants a socket that asks without privileges (it gives no more, silently, to one that asks for
// more), and 0 again when that cannot be read: the system's default.
std::uint32_t udp_receive_buffer_bytes(const DdsConfig& dds);

// The topic kind decides the QoS, not the topic name (the ping-pong bench reuses slot's QoS).
void apply_writer_qos(eprosima::fastdds::dds::DataWriterQos& qos, Topic kind, const DdsConfig& dds);
void apply_reader_qos(eprosima::fastdds::dds::DataReaderQos& qos, Topic kind, const DdsConfig& dds);

}  // namespace skyweave::dds
