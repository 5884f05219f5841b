// What `skyweave swarm` makes of dds.discovery and dds.endpoint_discovery auto (swarm_run.h):
// hub discovery for a UDP swarm of one host, and static endpoint discovery where every participant
// is one of the run's own and none authenticates its endpoints.
#include <gtest/gtest.h>

#include "launcher/swarm_run.h"

namespace skyweave {
namespace {

DdsConfig hubs() {
  DdsConfig dds;
  dds.discovery = "hubs";
  return dds;
}

TEST(SwarmDiscovery, AutoEndpointsAreStaticUnderHubsWithNoOutsider) {
  EXPECT_EQ(DdsConfig{}.endpoint_discovery, "auto");
  EXPECT_EQ(pick_endpoint_discovery(hubs()), "static");
  DdsConfig simple = hubs();
  simple.discovery = "simple";
  EXPECT_EQ(pick_endpoint_discovery(simple), "simple");
  DdsConfig readers = hubs();
  readers.extra_readers = 1;  // a recorder is awaited: it must hear of the run's endpoints
  EXPECT_EQ(pick_endpoint_discovery(readers), "simple");
  DdsConfig secure = hubs();
  secure.security_dir = "/certs";
  EXPECT_EQ(pick_endpoint_discovery(secure), "simple");
  DdsConfig server = hubs();
  server.discovery_server = "127.0.0.1:11811";
  EXPECT_EQ(pick_endpoint_discovery(server), "simple");
}

TEST(SwarmDiscovery, AnEndpointDiscoveryAskedForIsKept) {
  DdsConfig asked = hubs();
  asked.endpoint_discovery = "simple";
  EXPECT_EQ(pick_endpoint_discovery(asked), "simple");
  asked.endpoint_discovery = "static";
  asked.extra_readers = 1;  // refused later, by the checks, not turned into something else
  EXPECT_EQ(pick_endpoint_discovery(asked), "static");
}

TEST(SwarmDiscovery, AutoDiscoveryIsHubsForAUdpSwarm) {
  dds::ProfileDiscovery profile;
  profile.simple = true;
  profile.udpv4 = true;
  DdsConfig dds;
  dds.transport = "udp";
  EXPECT_EQ(pick_discovery(dds, profile), "hubs");
  dds.transport = "shm";
  EXPECT_EQ(pick_discovery(dds, profile), "simple");
  dds.transport = "udp";
  dds.discovery_server = "127.0.0.1:11811";
  EXPECT_EQ(pick_discovery(dds, profile), "simple");
}

}  // namespace
}  // namespace skyweave
