#include "common/transport/topology.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace skyweave {
namespace {

const Participant& find(const std::vector<Participant>& all, const std::string& name) {
  for (const auto& p : all) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no participant " + name);
}

TEST(Topology, EachUavReadsItsObservationsAndPoliciesInItsOwnPartition) {
  const auto all = swarm_topology(3, TopicUse{false, true, false});
  for (int id = 1; id <= 3; ++id) {
    const Participant& uav = find(all, uav_name(id));
    EXPECT_EQ(uav.uav, id);
    EXPECT_EQ(read_partition(uav, Topic::kObservation), "uav " + std::to_string(id));
    EXPECT_EQ(read_partition(uav, Topic::kPolicy), "uav " + std::to_string(id));
    EXPECT_EQ(read_partition(uav, Topic::kSlot), "");
    EXPECT_EQ(read_partition(uav, Topic::kProposal), "from uav *");
  }
  EXPECT_EQ(find(all, "env").uav, 0);

  // The env writes observations through three writers, one reader each; the BS policies likewise.
  for (const auto& [self, topic] :
       {std::pair{"env", Topic::kObservation}, std::pair{"bs", Topic::kPolicy}}) {
    const std::vector<Route> routes = write_routes(all, self, topic);
    ASSERT_EQ(routes.size(), 3U) << self;
    for (int id = 1; id <= 3; ++id) {
      EXPECT_EQ(routes[id - 1].partition, "uav " + std::to_string(id));
      EXPECT_EQ(routes[id - 1].readers, 1);
      EXPECT_EQ(routes[id - 1].uav, id);
    }
  }
  // Every other topic: one writer in the default partition for all readers (slot: bs + 3 UAVs).
  const std::vector<Route> slot = write_routes(all, "env", Topic::kSlot);
  ASSERT_EQ(slot.size(), 1U);
  EXPECT_EQ(slot[0].partition, "");
  EXPECT_EQ(slot[0].readers, 4);
  EXPECT_EQ(slot[0].uav, 0);
  EXPECT_TRUE(write_routes(all, "uav 1", Topic::kObservation).empty());  // it publishes none
}

TEST(Topology, EachUavWritesInItsOwnNameFromAPartitionOfItsOwnThatEveryReaderReads) {
  const auto all = swarm_topology(3, TopicUse{true, true, true});
  for (const Topic t : {Topic::kAction, Topic::kStatus, Topic::kProposal, Topic::kExperience}) {
    SCOPED_TRACE(topic_name(t));
    for (int id = 1; id <= 3; ++id) {
      const std::vector<Route> routes = write_routes(all, uav_name(id), t);
      ASSERT_EQ(routes.size(), 1U);
      EXPECT_EQ(routes[0].partition, "from uav " + std::to_string(id));
      EXPECT_EQ(routes[0].uav, 0);
    }
    // Its readers: the env (action), the BS (status, experience), the other UAVs (proposal).
    EXPECT_EQ(write_routes(all, "uav 2", t)[0].readers, t == Topic::kProposal ? 2 : 1);
    for (const auto& reader : all) {
      if (!(reader.subscribes & topic_bit(t))) continue;
      EXPECT_EQ(read_partition(reader, t), "from uav *") << reader.name;
      for (int id = 1; id <= 3; ++id) {
        EXPECT_TRUE(partitions_match(write_partition_of_uav(id), read_partition(reader, t)));
      }
    }
  }
  // Nothing else a UAV writes or reads lands in those partitions, and they are not UAV i's own.
  EXPECT_FALSE(partitions_match("uav 1", "from uav *"));
  EXPECT_FALSE(partitions_match("from uav 1", "uav 1"));
  EXPECT_FALSE(partitions_match("from uav 1", ""));
  EXPECT_TRUE(partitions_match("from uav 12", "from uav *"));
  EXPECT_FALSE(partitions_match("from uav 1", "from uav 2"));
  // Only a UAV writes them: a participant that is none is a mistake of the topology.
  const std::vector<Participant> wrong = {{"env", 0, topic_bit(Topic::kAction)},
                                          {"monitor", topic_bit(Topic::kAction), 0}};
  EXPECT_THROW(write_routes(wrong, "monitor", Topic::kAction), std::invalid_argument);
}

TEST(Topology, AReaderOutsideTheUavPartitionsGetsACatchAllWriter) {
  const TopicSet obs = topic_bit(Topic::kObservation);
  const std::vector<Participant> all = {
      {"env", obs, 0}, {"uav 1", 0, obs, 1}, {"monitor", 0, obs}, {"viewer", 0, obs}};
  const std::vector<Route> routes = write_routes(all, "env", Topic::kObservation);
  ASSERT_EQ(routes.size(), 2U);
  EXPECT_EQ(routes[0].partition, "uav 1");
  EXPECT_EQ(routes[1].partition, "");
  EXPECT_EQ(routes[1].readers, 2);
  EXPECT_EQ(routes[1].uav, 0);
}

TEST(Topology, UavsReadTheFormationOnlyWhenAskedTo) {
  const TopicSet formation = topic_bit(Topic::kFormation);
  EXPECT_FALSE(find(swarm_topology(2, TopicUse{false, false, false}), "uav 2").subscribes &
               formation);
  EXPECT_TRUE(find(swarm_topology(2, TopicUse{false, false, true}), "uav 2").subscribes &
              formation);
  // The env reads it in any case: it applies Phi(t).
  EXPECT_TRUE(find(swarm_topology(2, TopicUse{false, false, false}), "env").subscribes & formation);
}

TEST(Topology, ReadyGoesThroughTheLauncherWhenThereIsOne) {
  const auto all = swarm_topology(3);  // env, bs, uav 1..3, launcher: 6 participants
  EXPECT_EQ(ready_hub(all), "launcher");
  const std::vector<Route> to_hub = write_routes(all, "uav 2", Topic::kReady);
  ASSERT_EQ(to_hub.size(), 1U);
  EXPECT_EQ(to_hub[0].partition, "ready to launcher");
  EXPECT_EQ(to_hub[0].readers, 1);
  const std::vector<Route> from_hub = write_routes(all, "launcher", Topic::kReady);
  ASSERT_EQ(from_hub.size(), 1U);
  EXPECT_EQ(from_hub[0].partition, "ready from launcher");
  EXPECT_EQ(from_hub[0].readers, 5);
  EXPECT_EQ(read_partition(all, find(all, "launcher"), Topic::kReady), "ready to launcher");
  EXPECT_EQ(read_partition(all, find(all, "env"), Topic::kReady), "ready from launcher");
  EXPECT_EQ(expected_writers(all, "env", Topic::kReady), 1);
  EXPECT_EQ(expected_writers(all, "launcher", Topic::kReady), 5);
  // Other topics keep their partitions.
  EXPECT_EQ(read_partition(all, find(all, "uav 2"), Topic::kObservation), "uav 2");
  EXPECT_EQ(read_partition(all, find(all, "uav 2"), Topic::kSlot), "");

  // Without a launcher every process hears every other, in the default partition.
  const TopicSet ready = topic_bit(Topic::kReady);
  const std::vector<Participant> two = {{"env", ready, ready}, {"uav 1", ready, ready, 1}};
  EXPECT_EQ(ready_hub(two), "");
  const std::vector<Route> plain = write_routes(two, "env", Topic::kReady);
  ASSERT_EQ(plain.size(), 1U);
  EXPECT_EQ(plain[0].partition, "");
  EXPECT_EQ(plain[0].readers, 1);
  EXPECT_EQ(read_partition(two, two[1], Topic::kReady), "");
}

TEST(Topology, HubDiscoveryPeersAreTheParticipantsThatShareATopic) {
  // swarm_topology(3): env 0, bs 1, uav 1..3 = 2..4, launcher 5.
  const auto plain = swarm_topology(3, TopicUse{false, true, false});
  EXPECT_EQ(participant_index(plain, "env"), 0);
  EXPECT_EQ(participant_index(plain, "uav 2"), 3);
  EXPECT_EQ(participant_index(plain, "launcher"), 5);
  EXPECT_THROW(participant_index(plain, "uav 4"), std::invalid_argument);
  EXPECT_EQ(discovery_peers(plain, "env"), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(discovery_peers(plain, "bs"), (std::vector<int>{0, 2, 3, 4, 5}));
  // A UAV: the env (observation, action, slot), the BS (status, experience, policy), the
  // launcher (metrics, ready): never another UAV, though every process carries ready.
  EXPECT_EQ(discovery_peers(plain, "uav 1"), (std::vector<int>{0, 1, 5}));
  EXPECT_EQ(discovery_peers(plain, "launcher"), (std::vector<int>{0, 1, 2, 3, 4}));
  // BO-MADDPG's proposals go from every UAV to every other.
  const auto proposals = swarm_topology(3, TopicUse{true, true, false});
  EXPECT_EQ(discovery_peers(proposals, "uav 1"), (std::vector<int>{0, 1, 3, 4, 5}));
}

TEST(Topology, OnlyObservationsAndPoliciesHaveAnAddressee) {
  msg::Observation o;
  o.uav(2);
  msg::Policy p;
  p.uav(3);
  msg::UavAction a;
  a.uav(2);
  EXPECT_EQ(addressee(Message(o)), 2);
  EXPECT_EQ(addressee(Message(p)), 3);
  EXPECT_EQ(addressee(Message(a)), 0);  // keyed by its sender, read by the env alone
}

}  // namespace
}  // namespace skyweave
