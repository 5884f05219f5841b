#include "common/transport/dds/static_discovery.h"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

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

// What every endpoint of one topic and direction shares, as its own process creates it: the
// type from type_table.h, the QoS from qos.h.
struct EndpointKind {
  std::string type;
  bool keyed = false;
  const char* reliability = nullptr;
  const char* durability = nullptr;
};

template <class Qos>
void take_qos(const Qos& qos, EndpointKind& kind) {
  kind.reliability = reliability_name(qos.reliability().kind);
  kind.durability = durability_name(qos.durability().kind);
}

EndpointKind kind_of(Topic topic, bool writer, const DdsConfig& dds) {
  const std::unique_ptr<fdds::TopicDataType> type(make_type(topic));
  EndpointKind kind{type->getName(), type->m_isGetKeyDefined};
  if (writer) {
    fdds::DataWriterQos qos;
    apply_writer_qos(qos, topic, dds);
    take_qos(qos, kind);
  } else {
    fdds::DataReaderQos qos;
    apply_reader_qos(qos, topic, dds);
    take_qos(qos, kind);
  }
  return kind;
}

void describe(std::ostringstream& xml, const NumberedEndpoint& e, const EndpointKind& kind) {
  const char* tag = e.writer ? "writer" : "reader";
  // entityID is the plain number: Fast DDS adds the kind (keyed or not, writer or reader).
  xml << '<' << tag << "><userId>" << e.id << "</userId><entityID>" << e.id << "</entityID>"
      << "<topicName>" << escaped(topic_name(e.topic)) << "</topicName><topicDataType>"
      << escaped(kind.type) << "</topicDataType><topicKind>" << (kind.keyed ? "WITH_KEY" : "NO_KEY")
      << "</topicKind>";
  if (!e.partition.empty()) xml << "<partitionQos>" << escaped(e.partition) << "</partitionQos>";
  xml << "<reliabilityQos>" << kind.reliability << "</reliabilityQos><durabilityQos>"
      << kind.durability << "</durabilityQos></" << tag << '>';
}

}  // namespace

std::string static_discovery_xml(
    const StaticPeers& told, const DdsConfig& dds,
    const std::function<std::string(const std::string&)>& participant_name) {
  // One type support and QoS per topic and direction, not per endpoint: at N = 256 the env
  // describes some 2,000 endpoints of 9 kinds.
  std::map<std::pair<Topic, bool>, EndpointKind> kinds;
  std::ostringstream xml;
  xml << "<staticdiscovery>";
  for (const ParticipantEndpoints& peer : told.peers) {
    xml << "<participant><name>" << escaped(participant_name(peer.name)) << "</name>";
    for (const NumberedEndpoint& e : peer.endpoints) {
      auto it = kinds.find({e.topic, e.writer});
      if (it == kinds.end())
        it = kinds.emplace(std::pair{e.topic, e.writer}, kind_of(e.topic, e.writer, dds)).first;
      describe(xml, e, it->second);
    }
    xml << "</participant>";
  }
  xml << "</staticdiscovery>";
  return xml.str();
}

std::optional<std::string> why_not_static(const DdsConfig& dds) {
  if (dds.discovery != "hubs") {
    return "needs hub discovery (one host, the processes skyweave swarm starts), and this "
           "process runs dds.discovery " +
           dds.discovery;
  }
  if (!dds.discovery_server.empty()) return "does not go with dds.discovery_server";
  if (dds.extra_readers > 0) return "leaves out dds.extra_readers: they would never match";
  if (!dds.security_dir.empty()) return "does not go with DDS Security (dds.security.dir)";
  return std::nullopt;
}

void check_endpoint_discovery(const DdsConfig& dds) {
  if (dds.endpoint_discovery != "static") return;
  if (const auto why = why_not_static(dds)) {
    throw std::invalid_argument("dds.endpoint_discovery static " + *why +
                                "; set dds.endpoint_discovery simple");
  }
}

}  // namespace skyweave::dds
