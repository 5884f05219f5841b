// `skyweave-uav --id auto`: a UAV's id from the name docker-compose gave its container, so that
// `docker-compose up --scale uav=N` starts UAVs 1..N with no hand editing (docs/deployment.md).
// docker-compose names the replicas of a scaled service PROJECT_SERVICE_K (1.x; PROJECT-SERVICE-K
// in 2.x), K = 1, 2, ..., and Docker's embedded DNS answers a reverse lookup of a container's
// address with NAME.NETWORK. Replica K of the service `uav` flies UAV K: no claim protocol, no
// shared file, the same K every time, and a second replica can never take the same id.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace skyweave {

// The replica's service name that --id auto accepts.
inline constexpr std::string_view kUavServiceName = "uav";

// K of a docker-compose replica name of the service `uav`: "skyweave_uav_3",
// "skyweave_uav_3.skyweave_skyweave" (the DNS name, network after the dot) or "skyweave-uav-3";
// checked against 1..uav_count. Throws std::invalid_argument naming `name`.
int uav_id_from_replica_name(std::string_view name, int uav_count);

// One of this host's IPv4 addresses and the name reverse DNS gives it (empty: none).
struct AddressName {
  std::string address;
  std::string name;
};

// This host's IPv4 addresses, loopback left out, each with its PTR name asked of the DNS server
// itself: not through /etc/hosts, where Docker writes the container id.
std::vector<AddressName> own_address_names();

// skyweave-uav's `--id`: an integer in 1..uav_count, or `auto`, the id of the replica name that
// `lookup` gives the first address with a name. Throws std::invalid_argument naming the value (or
// the addresses and the name found) and the allowed ones.
int parse_uav_id_option(std::string_view value, int uav_count,
                        const std::function<std::vector<AddressName>()>& lookup);

}  // namespace skyweave
