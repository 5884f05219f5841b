#include "common/app/replica_id.h"

#include <arpa/inet.h>
#include <arpa/nameser.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <resolv.h>

#include <charconv>
#include <stdexcept>

namespace skyweave {
namespace {

bool is_separator(char c) { return c == '_' || c == '-'; }

// A positive integer written plainly (no sign, no leading zero), or 0.
int plain_positive(std::string_view digits) {
  if (digits.empty() || digits.size() > 9 || digits.front() == '0') return 0;
  // from_chars would take a minus sign.
  for (const char c : digits) {
    if (c < '0' || c > '9') return 0;
  }
  int value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  return error == std::errc{} && end == digits.data() + digits.size() ? value : 0;
}

std::string range_text(int uav_count) { return "1.." + std::to_string(uav_count); }

// "d.c.b.a.in-addr.arpa" of a.b.c.d.
std::string reverse_query_name(const in_addr& address) {
  const auto* b = reinterpret_cast<const unsigned char*>(&address.s_addr);
  return std::to_string(b[3]) + "." + std::to_string(b[2]) + "." + std::to_string(b[1]) + "." +
         std::to_string(b[0]) + ".in-addr.arpa";
}

// The first PTR name of `address` in the DNS answer, or "".
std::string ptr_name(const in_addr& address) {
  struct __res_state state {};
  if (res_ninit(&state) != 0) return "";
  unsigned char answer[NS_PACKETSZ * 4];
  const int size = res_nquery(&state, reverse_query_name(address).c_str(), ns_c_in, ns_t_ptr,
                              answer, sizeof answer);
  std::string name;
  ns_msg message;
  if (size > 0 && ns_initparse(answer, size, &message) == 0) {
    for (int i = 0; i < ns_msg_count(message, ns_s_an) && name.empty(); ++i) {
      ns_rr record;
      char text[NS_MAXDNAME];
      if (ns_parserr(&message, ns_s_an, i, &record) == 0 && ns_rr_type(record) == ns_t_ptr &&
          dn_expand(ns_msg_base(message), ns_msg_end(message), ns_rr_rdata(record), text,
                    sizeof text) > 0) {
        name = text;
      }
    }
  }
  res_nclose(&state);
  return name;
}

}  // namespace

int uav_id_from_replica_name(std::string_view name, int uav_count) {
  const std::string quoted = "replica name '" + std::string(name) + "'";
  const std::string expected = " is not PROJECT_" + std::string(kUavServiceName) +
                               "_K (a replica of the docker-compose service " +
                               std::string(kUavServiceName) + ")";
  // PROJECT_uav_K: K after the last separator, the service before it, the project before that.
  const std::string_view container = name.substr(0, name.find('.'));
  const auto last = container.find_last_of("_-");
  if (last == std::string_view::npos) throw std::invalid_argument(quoted + expected);
  const int id = plain_positive(container.substr(last + 1));
  const std::string_view rest = container.substr(0, last);
  const bool service_ok = rest.size() > kUavServiceName.size() + 1 &&
                          rest.ends_with(kUavServiceName) &&
                          is_separator(rest[rest.size() - kUavServiceName.size() - 1]);
  if (id == 0 || !service_ok) throw std::invalid_argument(quoted + expected);
  if (id > uav_count) {
    throw std::invalid_argument(quoted + " is UAV " + std::to_string(id) + ", but the run has " +
                                std::to_string(uav_count) +
                                " UAVs (uavs.count): scale the service " +
                                std::string(kUavServiceName) + " to uavs.count replicas");
  }
  return id;
}

std::vector<AddressName> own_address_names() {
  std::vector<AddressName> found;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return found;
  for (const ifaddrs* i = list; i != nullptr; i = i->ifa_next) {
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    const in_addr address = reinterpret_cast<const sockaddr_in*>(i->ifa_addr)->sin_addr;
    if ((ntohl(address.s_addr) >> 24) == 127) continue;
    char text[INET_ADDRSTRLEN];
    inet_ntop(AF_INET, &address, text, sizeof text);
    found.push_back({text, ptr_name(address)});
  }
  freeifaddrs(list);
  return found;
}

int parse_uav_id_option(std::string_view value, int uav_count,
                        const std::function<std::vector<AddressName>()>& lookup) {
  if (value != "auto") {
    const int id = plain_positive(value);
    if (id == 0 || id > uav_count) {
      throw std::invalid_argument("--id " + std::string(value) +
                                  ": not a UAV id; allowed: " + range_text(uav_count) + " or auto");
    }
    return id;
  }
  std::string tried;
  for (const AddressName& a : lookup()) {
    if (!a.name.empty()) {
      try {
        return uav_id_from_replica_name(a.name, uav_count);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("--id auto: " + a.address + ": " + e.what());
      }
    }
    tried += (tried.empty() ? "" : ", ") + a.address;
  }
  throw std::invalid_argument(
      "--id auto: reverse DNS gives no name for this host's addresses (" +
      (tried.empty() ? std::string("none but loopback") : tried) +
      "): --id auto needs a replica of the docker-compose service " + std::string(kUavServiceName) +
      " on a user-defined network; elsewhere give --id " + range_text(uav_count));
}

}  // namespace skyweave
