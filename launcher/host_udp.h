// The host's count of UDP datagrams the kernel dropped because a socket's receive buffer was
// full (/proc/net/snmp, Udp: RcvbufErrors). A dropped sample of a reliable topic is sent again
// only after the writer's next heartbeat, so a swarm reports how many its host dropped while it
// ran (summary.json udp_receive_buffer_errors: every socket of the host, the swarm's and any
// other's).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace skyweave {

// RcvbufErrors from the text of /proc/net/snmp: the "Udp:" line of names, then the "Udp:" line
// of values. nullopt when the text has no such column.
std::optional<std::uint64_t> udp_receive_buffer_errors_in(const std::string& snmp);

// From this host's /proc/net/snmp; nullopt when it cannot be read.
std::optional<std::uint64_t> host_udp_receive_buffer_errors();

}  // namespace skyweave
