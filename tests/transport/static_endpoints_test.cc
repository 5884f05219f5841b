#include "common/transport/static_endpoints.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyweave {
namespace {

// Hand-numbered from docs/protocol.md's topology for 3 UAVs without training: each participant's
// writers by topic (slot, observation, proposal, action, status, formation, experience, policy,
// metrics, ready) and route, then its readers by topic, ids running on through the participants.
TEST(StaticEndpoints, NumbersEveryEndpointOfTheRunInTheOrderItsProcessCreatesThem) {
  const auto numbered = numbered_endpoints(swarm_topology(3));
  ASSERT_EQ(numbered.size(), 6u);
  const auto& env = numbered[0];
  ASSERT_EQ(env.name, "env");
  const std::vector<NumberedEndpoint> env_expected = {
      {true, Topic::kSlot, "", 1},
      {true, Topic::kObservation, "uav 1", 2},
      {true, Topic::kObservation, "uav 2", 3},
      {true, Topic::kObservation, "uav 3", 4},
      {true, Topic::kMetrics, "", 5},
      {true, Topic::kReady, "ready to launcher", 6},
      {false, Topic::kAction, "from uav *", 7},
      {false, Topic::kFormation, "", 8},
      {false, Topic::kReady, "ready from launcher", 9},
  };
  ASSERT_EQ(env.endpoints.size(), env_expected.size());
  for (std::size_t k = 0; k < env_expected.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(env.endpoints[k].writer, env_expected[k].writer);
    EXPECT_EQ(env.endpoints[k].topic, env_expected[k].topic);
    EXPECT_EQ(env.endpoints[k].partition, env_expected[k].partition);
    EXPECT_EQ(env.endpoints[k].id, env_expected[k].id);
  }
  // bs: 3 writers and 3 readers (ids 10..15); each UAV 4 and 4 (16..23, 24..31, 32..39).
  EXPECT_EQ(numbered[1].endpoints.front().id, 10);
  EXPECT_EQ(numbered[1].endpoints.back().id, 15);
  const auto& uav2 = numbered[3];
  ASSERT_EQ(uav2.name, "uav 2");
  ASSERT_EQ(uav2.endpoints.size(), 8u);
  EXPECT_EQ(uav2.endpoints[0].id, 24);
  EXPECT_EQ(uav2.endpoints[0].topic, Topic::kAction);
  EXPECT_EQ(uav2.endpoints[0].partition, "from uav 2");
  EXPECT_EQ(uav2.endpoints[5].topic, Topic::kObservation);
  EXPECT_FALSE(uav2.endpoints[5].writer);
  EXPECT_EQ(uav2.endpoints[5].partition, "uav 2");
  EXPECT_EQ(uav2.endpoints[5].id, 29);
  // launcher: the ready writer (40), the metrics and ready readers (41, 42).
  const auto& launcher = numbered[5];
  ASSERT_EQ(launcher.endpoints.size(), 3u);
  EXPECT_EQ(launcher.endpoints[0].partition, "ready from launcher");
  EXPECT_EQ(launcher.endpoints[2].partition, "ready to launcher");
  EXPECT_EQ(launcher.endpoints[2].id, 42);
}

// With every topic in use, per participant: env N + 3 writers and 3 readers; bs N + 3 and 4; a
// UAV 6 and 6; the launcher 1 and 2: 14 N + 16 endpoints, each id once.
TEST(StaticEndpoints, IdsAreOneToTheRunsEndpointCountEachOnce) {
  for (const int n : {1, 5, 64}) {
    SCOPED_TRACE(n);
    const auto numbered = numbered_endpoints(swarm_topology(n, TopicUse{true, true, true}));
    std::set<int> ids;
    std::size_t total = 0;
    for (const auto& p : numbered) {
      total += p.endpoints.size();
      for (const auto& e : p.endpoints) ids.insert(e.id);
    }
    EXPECT_EQ(total, static_cast<std::size_t>(14 * n + 16));
    EXPECT_EQ(ids.size(), total);
    EXPECT_EQ(*ids.begin(), 1);
    EXPECT_EQ(*ids.rbegin(), 14 * n + 16);
    EXPECT_EQ(numbered[0].endpoints.size(), static_cast<std::size_t>(n + 6));
    EXPECT_EQ(numbered[1].endpoints.size(), static_cast<std::size_t>(n + 7));
    EXPECT_EQ(numbered[2].endpoints.size(), 12u);
    EXPECT_EQ(numbered.back().endpoints.size(), 3u);
  }
}

TEST(StaticEndpoints, AUavIsToldOfItsPeersAloneWithTheIdsEveryoneGaveThem) {
  const auto all = swarm_topology(3);
  const StaticPeers told = static_peers(all, "uav 2");
  EXPECT_EQ(told.own.name, "uav 2");
  EXPECT_EQ(told.own.endpoints.front().id, 24);
  // Without proposals a UAV shares no topic with another UAV.
  ASSERT_EQ(told.peers.size(), 3u);
  EXPECT_EQ(told.peers[0].name, "env");
  EXPECT_EQ(told.peers[1].name, "bs");
  EXPECT_EQ(told.peers[2].name, "launcher");
  EXPECT_EQ(told.peers[2].endpoints.front().id, 40);
  // With proposals every other UAV is a peer too.
  const StaticPeers with_proposals =
      static_peers(swarm_topology(3, TopicUse{true, false, true}), "uav 2");
  std::vector<std::string> names;
  for (const auto& p : with_proposals.peers) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"env", "bs", "uav 1", "uav 3", "launcher"}));
}

TEST(StaticEndpoints, AnEndpointTheTopologyDoesNotGiveIsRefusedByName) {
  const StaticPeers told = static_peers(swarm_topology(3), "uav 2");
  EXPECT_EQ(endpoint_id(told.own, false, Topic::kObservation, "uav 2"), 29);
  EXPECT_EQ(endpoint_id(told.own, true, Topic::kAction, "from uav 2"), 24);
  try {
    endpoint_id(told.own, false, Topic::kPolicy, "uav 2");  // no training in this run
    FAIL() << "no policy reader in this run";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "static endpoint discovery: uav 2 has no reader of skyweave/policy in partition "
                 "'uav 2' in the run's topology");
  }
  // The right topic in another UAV's partition is not this UAV's endpoint either.
  EXPECT_THROW(endpoint_id(told.own, false, Topic::kObservation, "uav 3"), std::logic_error);
}

// 9 N + 15 endpoints without training: 42 for N = 3 (at N = 3640 the run would need 32775 ids,
// beyond what Fast DDS takes).
TEST(StaticEndpoints, MoreEndpointsThanIdsAreRefused) {
  EXPECT_EQ(numbered_endpoints(swarm_topology(3), 42).back().endpoints.back().id, 42);
  try {
    numbered_endpoints(swarm_topology(3), 41);
    FAIL() << "42 endpoints numbered with 41 ids";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "static endpoint discovery: the run has more than 41 endpoints");
  }
  // Fast DDS's RTPSEndpointQos takes user_defined_id and entity_id as int16_t.
  EXPECT_EQ(kMostStaticEndpoints, std::numeric_limits<std::int16_t>::max());
}

}  // namespace
}  // namespace skyweave
