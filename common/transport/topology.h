// Who publishes and who subscribes what in a run (docs/protocol.md). The DDS adapter derives from
// it how many peers each endpoint must match before a process may declare itself ready, through
// which partitions it writes, and the launcher which processes to expect.
#pragma once

#include <string>
#include <vector>

#include "common/transport/message.h"

namespace skyweave {

struct Participant {
  std::string name;  // "env", "bs", "uav 3", "launcher"
  TopicSet publishes = 0;
  TopicSet subscribes = 0;
  int uav = 0;  // 1..N for "uav N": reads the addressed topics in a partition of its own
};

// Which optional topics a run uses: proposals for BO-MADDPG, experience and policy whenever the BS
// trains, the formation at the UAVs only when they route emulated report delays by it.
struct TopicUse {
  bool proposals = false;
  bool training = false;
  bool formation_to_uavs = true;
};

// env, bs, uav 1..N, launcher, in that order.
std::vector<Participant> swarm_topology(int uavs, const TopicUse& use = {});

// How many participants other than `self` publish / subscribe `t` (for skyweave/ready with a hub:
// the ones `self` exchanges Ready with).
int expected_writers(const std::vector<Participant>& all, const std::string& self, Topic t);
int expected_readers(const std::vector<Participant>& all, const std::string& self, Topic t);

// Observations and policies are keyed by the UAV they are for and read by that UAV only. Each UAV
// reads them in a partition of its own and the publisher writes each sample into its addressee's
// partition: a sample crosses to one process instead of N (N^2 deliveries per slot otherwise).
constexpr TopicSet kAddressedTopics = topic_bit(Topic::kObservation) | topic_bit(Topic::kPolicy);
inline bool addressed(Topic t) { return (kAddressedTopics & topic_bit(t)) != 0; }
// The UAV a sample of an addressed topic is for (its key); 0 for any other sample.
int addressee(const Message& m);
// What a UAV writes in its own name: its actions, status, proposals and experience. Each UAV
// writes them into a partition of its own ("from uav 3") and every reader reads them from all
// ("from uav *"), so a reader gets what it got before; under DDS Security the permissions let UAV
// i's certificate publish them in its partition alone (scripts/make-certs.sh), and its access
// control refuses another UAV's writer there.
constexpr TopicSet kUavWrittenTopics = topic_bit(Topic::kAction) | topic_bit(Topic::kStatus) |
                                       topic_bit(Topic::kProposal) | topic_bit(Topic::kExperience);
inline bool uav_written(Topic t) { return (kUavWrittenTopics & topic_bit(t)) != 0; }
// The partition UAV `id` writes them into.
std::string write_partition_of_uav(int id);
// "" (the default partition) for everything but a UAV's addressed topics and what UAVs write.
std::string read_partition(const Participant& reader, Topic t);
// Whether a writer in `writer`'s partition and a reader in `reader`'s match (DDS partition names
// may hold wildcards, either side).
bool partitions_match(const std::string& writer, const std::string& reader);

// skyweave/ready goes through the launcher when the run has one: every process announces itself
// to the launcher alone (partition "ready to launcher") and the launcher, once it heard everyone,
// answers all of them (partition "ready from launcher"): 2N matches instead of N^2, which at
// N = 128 kept discovery from ever finishing. Without a launcher (a test's own topology) every
// process hears every other.
std::string ready_hub(const std::vector<Participant>& all);  // "launcher", or "" if none
// read_partition, with skyweave/ready routed through the hub.
std::string read_partition(const std::vector<Participant>& all, const Participant& reader, Topic t);

// One writer of `self` for `t`: the partition it writes into, the readers it must match there and
// the UAV whose samples it carries (0: every sample of the topic).
struct Route {
  std::string partition;
  int readers = 0;
  int uav = 0;
};
// Empty unless `self` publishes `t`. Throws std::invalid_argument if `self` writes what UAVs
// write (kUavWrittenTopics) without being one.
std::vector<Route> write_routes(const std::vector<Participant>& all, const std::string& self,
                                Topic t);

// dds.discovery hubs: `self`'s participant id is its index in `all`, and it announces itself only
// to the participants it shares a topic with, either way (skyweave/ready through the hub), by
// index. A UAV of a run without proposals finds the env, the BS and the launcher, never another
// UAV, so discovery grows as N instead of N^2 (N = 128 on 2 cores: README). Throws
// std::invalid_argument if `self` is not in `all`.
int participant_index(const std::vector<Participant>& all, const std::string& self);
std::vector<int> discovery_peers(const std::vector<Participant>& all, const std::string& self);

inline std::string uav_name(int id) { return "uav " + std::to_string(id); }
// A role's name in file names (logs, journals, certificates): "uav 3" -> "uav-3".
inline std::string role_file_stem(std::string role) {
  for (char& ch : role) ch = ch == ' ' ? '-' : ch;
  return role;
}

}  // namespace skyweave
