#include "launcher/host_udp.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace skyweave {

namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

std::optional<std::uint64_t> udp_receive_buffer_errors_in(const std::string& snmp) {
  std::istringstream in(snmp);
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("Udp: ")) continue;
    if (names.empty()) {
      names = words(line);
      continue;
    }
    const std::vector<std::string> values = words(line);
    for (std::size_t k = 1; k < names.size() && k < values.size(); ++k) {
      if (names[k] != "RcvbufErrors") continue;
      try {
        std::size_t used = 0;
        const std::uint64_t v = std::stoull(values[k], &used);
        if (used == values[k].size()) return v;
      } catch (const std::exception&) {
      }
      return std::nullopt;
    }
    return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> host_udp_receive_buffer_errors() {
  std::ifstream in("/proc/net/snmp");
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return udp_receive_buffer_errors_in(text.str());
}

}  // namespace skyweave
