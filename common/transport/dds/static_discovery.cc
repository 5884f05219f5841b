#include "common/transport/dds/static_discovery.h"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "common/transport/dds/qos.h"
#include "common/transport/dds/type_table.h"

namespace skyweave::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// Run ids and role names are the user's: keep the description well-formed whatever they hold.
std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* reliability_name(fdds::ReliabilityQosPolicyKind kind) {
  return kind == fdds::RELIABLE_RELIABILITY_QOS ? "RELIABLE_RELIABILITY_QOS"
                                                : "BEST_EFFORT_RELIABILITY_QOS";
}

const char* durability_name(fdds::DurabilityQosPolicyKind kind) {
  switch (kind) {
    case fdds::VOLATILE_DURABILITY_QOS:
      return "VOLATILE_DURABILITY_QOS";
    case fdds::TRANSIENT_LOCAL_DURABILITY_QOS:
      return "TRANSIENT_LOCAL_DURABILITY_QOS";
    case fdds::TRANSIENT_DURABILITY_QOS:
      return "TRANSIENT_DURABILITY_QOS";
    case fdds::PERSISTENT_DURABILITY_QOS:
      return "PERSISTENT_DURABILITY_QOS";
  }
  return "VOLATILE_DURABILITY_QOS";
}

// The endpoint as its own process creates it: the QoS from qos.h, the type from type_table.h.
void describe(std::ostringstream& xml, const NumberedEndpoint& e, const DdsConfig& dds) {
  const std::unique_ptr<fdds::TopicDataType> type(make_type(e.topic));
  fdds::ReliabilityQosPolicyKind reliability{};
  fdds::DurabilityQosPolicyKind durability{};
  if (e.writer) {
    fdds::DataWriterQos qos;
    apply_writer_qos(qos, e.topic, dds);
    reliability = qos.reliability().kind;
    durability = qos.durability().kind;
  } else {
    fdds::DataReaderQos qos;
    apply_reader_qos(qos, e.topic, dds);
    reliability = qos.reliability().kind;
    durability = qos.durability().kind;
  }
  const char* tag = e.writer ? "writer" : "reader";
  // entityID is the plain number: Fast DDS adds the kind (keyed or not, writer or reader).
  xml << '<' << tag << "><userId>" << e.id << "</userId><entityID>" << e.id << "</entityID>"
      << "<topicName>" << escaped(topic_name(e.topic)) << "</topicName><topicDataType>"
      << escaped(type->getName()) << "</topicDataType><topicKind>"
      << (type->m_isGetKeyDefined ? "WITH_KEY" : "NO_KEY") << "</topicKind>";
  if (!e.partition.empty()) xml << "<partitionQos>" << escaped(e.partition) << "</partitionQos>";
  xml << "<reliabilityQos>" << reliability_name(reliability) << "</reliabilityQos><durabilityQos>"
      << durability_name(durability) << "</durabilityQos></" << tag << '>';
}

}  // namespace

std::string static_discovery_xml(
    const StaticPeers& told, const DdsConfig& dds,
    const std::function<std::string(const std::string&)>& participant_name) {
  std::ostringstream xml;
  xml << "<staticdiscovery>";
  for (const ParticipantEndpoints& peer : told.peers) {
    xml << "<participant><name>" << escaped(participant_name(peer.name)) << "</name>";
    for (const NumberedEndpoint& e : peer.endpoints) describe(xml, e, dds);
    xml << "</participant>";
  }
  xml << "</staticdiscovery>";
  return xml.str();
}

void check_endpoint_discovery(const DdsConfig& dds) {
  if (dds.endpoint_discovery != "static") return;
  const auto fail = [](const std::string& why) {
    throw std::invalid_argument("dds.endpoint_discovery static " + why +
                                "; set dds.endpoint_discovery simple");
  };
  if (dds.discovery != "hubs") {
    fail(
        "needs hub discovery (one host, the processes skyweave swarm starts), and this "
        "process runs dds.discovery " +
        dds.discovery);
  }
  if (!dds.discovery_server.empty()) fail("does not go with dds.discovery_server");
  if (dds.extra_readers > 0) fail("leaves out dds.extra_readers: they would never match");
  if (!dds.security_dir.empty()) fail("does not go with DDS Security (dds.security.dir)");
}

}  // namespace skyweave::dds
