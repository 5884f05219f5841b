// dds.endpoint_discovery static (docs/protocol.md "Static endpoint discovery"): a participant
// learns its peers' readers and writers from the run's topology (common/transport/
// static_endpoints.h) instead of Fast DDS's endpoint discovery protocol, which announces every
// endpoint to every peer and has each acknowledged: at N = 256 that took minutes of the start-up.
// Participants still find each other by hub discovery; once one is found, Fast DDS matches its
// endpoints from this description. Internal to the DDS adapter, free of Fast DDS headers.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "common/io/config.h"
#include "common/transport/static_endpoints.h"

namespace skyweave::dds {

// Fast DDS's static discovery description (its <staticdiscovery> XML) of `told.peers`, each
// named by `participant_name` (it must give the name that peer's participant takes), with the
// topic, type, key, partition, reliability and durability each endpoint has in this run.
std::string static_discovery_xml(
    const StaticPeers& told, const DdsConfig& dds,
    const std::function<std::string(const std::string&)>& participant_name);

// Why static endpoint discovery cannot work with the rest of `dds` as the process runs it
// (dds.discovery resolved: auto has become hubs or simple); nullopt when it can.
std::optional<std::string> why_not_static(const DdsConfig& dds);

// Throws std::invalid_argument, saying why_not_static, when dds.endpoint_discovery is static and
// cannot work.
void check_endpoint_discovery(const DdsConfig& dds);

}  // namespace skyweave::dds
