#include "common/transport/dds/profiles.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace skyweave::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

constexpr const char* kProfilesVariable = "FASTRTPS_DEFAULT_PROFILES_FILE";

// Fast DDS's own messages about a bad file come from a thread of its own: flushed, they are out
// before ours instead of in the middle of it.
[[noreturn]] void fail(const std::string& message) {
  fdds::Log::Flush();
  throw std::runtime_error(message);
}

void load(fdds::DomainParticipantFactory& factory, const std::string& file, const char* origin) {
  const std::string named = file + " (" + origin + ")";
  if (std::ifstream in(file); !in)
    fail("dds: cannot read the XML profiles file " + named + ": " + std::strerror(errno));
  std::error_code error;
  if (std::filesystem::is_directory(file, error))
    fail("dds: the XML profiles file " + named + " is a directory");
  // Loading a file Fast DDS already parsed (the variable's, named again) is a no-op.
  if (factory.load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    fail("dds: " + named +
         " is not a Fast DDS XML profiles file (not XML, or no valid <profiles>; Fast DDS's "
         "XMLPARSER messages say where)");
  }
}

}  // namespace

fdds::DomainParticipantQos default_participant_qos(const std::string& profile_file) {
  // Fast DDS keeps the loaded profiles and the default QoS in the factory, for the whole process
  // and unguarded; sessions made on several threads at once (the DDS tests) take turns here.
  static std::mutex factory_state;
  const std::lock_guard lock(factory_state);
  auto& factory = *fdds::DomainParticipantFactory::get_instance();
  // Reads the variable's file once per process, logging (not failing) when it cannot.
  factory.load_profiles();
  if (const char* variable = std::getenv(kProfilesVariable); variable && *variable)
    load(factory, variable, kProfilesVariable);
  if (!profile_file.empty()) load(factory, profile_file, "--dds-profile");
  // Fast DDS takes the default participant profile into its default QoS only when a participant
  // is created, and only the first time: before that get_default_participant_qos() is Fast DDS's
  // built-in default, and a file loaded later is never taken in. Resetting re-reads the profile.
  factory.set_default_participant_qos(fdds::PARTICIPANT_QOS_DEFAULT);
  return factory.get_default_participant_qos();
}

bool has_udpv4(const fdds::DomainParticipantQos& qos) {
  if (qos.transport().use_builtin_transports) return true;
  for (const auto& t : qos.transport().user_transports) {
    if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t))
      return true;
  }
  return false;
}

ProfileDiscovery default_profile_discovery(const std::string& profile_file) {
  const fdds::DomainParticipantQos qos = default_participant_qos(profile_file);
  return {qos.wire_protocol().builtin.discovery_config.discoveryProtocol ==
              eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE,
          has_udpv4(qos)};
}

}  // namespace skyweave::dds
