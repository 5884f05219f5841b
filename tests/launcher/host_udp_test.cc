// Reading the host's UDP receive-buffer drops out of /proc/net/snmp's text.
#include "launcher/host_udp.h"

#include <gtest/gtest.h>

namespace skyweave {
namespace {

// The layout of Linux 6.x: a line of names, then a line of values, per protocol.
const char* kSnmp =
    "Ip: Forwarding DefaultTTL InReceives\n"
    "Ip: 1 64 26162822\n"
    "Udp: InDatagrams NoPorts InErrors OutDatagrams RcvbufErrors SndbufErrors InCsumErrors "
    "IgnoredMulti MemErrors\n"
    "Udp: 21830559 972264 6602677 25152272 6602611 0 0 74 0\n"
    "UdpLite: InDatagrams NoPorts InErrors OutDatagrams RcvbufErrors SndbufErrors\n"
    "UdpLite: 0 0 0 0 5 0\n";

TEST(HostUdp, RcvbufErrorsIsTheUdpColumnOfThatName) {
  EXPECT_EQ(udp_receive_buffer_errors_in(kSnmp), 6602611u);  // the fifth value, not UdpLite's 5
}

TEST(HostUdp, AMissingOrBadColumnIsUnknown) {
  EXPECT_EQ(udp_receive_buffer_errors_in(""), std::nullopt);
  EXPECT_EQ(udp_receive_buffer_errors_in("Udp: InDatagrams NoPorts\nUdp: 3 4\n"), std::nullopt);
  EXPECT_EQ(udp_receive_buffer_errors_in("Udp: InDatagrams RcvbufErrors\nUdp: 3 x7\n"),
            std::nullopt);
  EXPECT_EQ(udp_receive_buffer_errors_in("Udp: InDatagrams RcvbufErrors\n"), std::nullopt);
}

TEST(HostUdp, ThisHostHasTheCounter) {
  // A Linux with /proc: a count, which only grows.
  const auto before = host_udp_receive_buffer_errors();
  ASSERT_TRUE(before.has_value());
  const auto after = host_udp_receive_buffer_errors();
  ASSERT_TRUE(after.has_value());
  EXPECT_GE(*after, *before);
}

}  // namespace
}  // namespace skyweave
