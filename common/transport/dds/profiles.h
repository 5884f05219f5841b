// Fast DDS XML profiles (`--dds-profile FILE`, FASTRTPS_DEFAULT_PROFILES_FILE): the default
// participant profile they declare is the base every participant of this process starts from;
// the run's own settings go on top of it (qos.h apply_participant_qos, docs/protocol.md "XML
// profiles"). Fast DDS keeps loaded profiles for the whole process. No Fast DDS types here.
#pragma once

#include <string>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

namespace skyweave::dds {

// Loads FASTRTPS_DEFAULT_PROFILES_FILE (when set) and then `profile_file` (when not empty), and
// returns the participant QoS of their default participant profile (Fast DDS's defaults when
// none is declared). Fast DDS only logs a file it cannot read or parse and goes on with its
// defaults; this throws std::runtime_error naming the file and where it came from instead:
//   "dds: cannot read the XML profiles file x.xml (--dds-profile): No such file or directory"
//   "dds: x.xml (FASTRTPS_DEFAULT_PROFILES_FILE) is not a Fast DDS XML profiles file: ..."
eprosima::fastdds::dds::DomainParticipantQos default_participant_qos(
    const std::string& profile_file);

// Whether `qos` can send over UDPv4: its builtin transports or a UDPv4 user transport (hub
// discovery and a discovery server are reached over UDP).
bool has_udpv4(const eprosima::fastdds::dds::DomainParticipantQos& qos);

// What the default participant profile decides about discovery; `skyweave swarm`'s
// dds.discovery auto chooses by it (hubs would replace the profile's discovery, and need UDP).
struct ProfileDiscovery {
  bool simple = true;  // Fast DDS's SIMPLE discovery: no discovery-server role of its own
  bool udpv4 = true;   // has_udpv4
};
// Throws as default_participant_qos does.
ProfileDiscovery default_profile_discovery(const std::string& profile_file);

}  // namespace skyweave::dds
