#include "common/transport/topology.h"

namespace skyweave {

std::vector<Participant> swarm_topology(int uavs, const LearningTopics& learning) {
  const TopicSet ready = topic_bit(Topic::kReady), metrics = topic_bit(Topic::kMetrics);
  // Topics a run does not use get no endpoint: they would cost discovery and matching for nothing.
  const TopicSet proposal = learning.proposals ? topic_bit(Topic::kProposal) : 0;
  const TopicSet experience = learning.training ? topic_bit(Topic::kExperience) : 0;
  const TopicSet policy = learning.training ? topic_bit(Topic::kPolicy) : 0;
  std::vector<Participant> all;
  all.push_back({"env",
                 topic_bit(Topic::kSlot) | topic_bit(Topic::kObservation) | metrics | ready,
                 topic_bit(Topic::kAction) | topic_bit(Topic::kFormation) | ready});
  all.push_back({"bs", topic_bit(Topic::kFormation) | policy | metrics | ready,
                 topic_bit(Topic::kSlot) | topic_bit(Topic::kStatus) | experience | ready});
  for (int id = 1; id <= uavs; ++id) {
    all.push_back({uav_name(id),
                   topic_bit(Topic::kAction) | topic_bit(Topic::kStatus) | proposal |
                       experience | metrics | ready,
                   topic_bit(Topic::kSlot) | topic_bit(Topic::kObservation) |
                       topic_bit(Topic::kFormation) | policy | proposal | ready});
  }
  all.push_back({"launcher", ready, topic_bit(Topic::kSlot) | metrics | ready});
  return all;
}

namespace {
int count(const std::vector<Participant>& all, const std::string& self, Topic t, bool writers) {
  int n = 0;
  for (const auto& p : all) {
    if (p.name == self) continue;
    if ((writers ? p.publishes : p.subscribes) & topic_bit(t)) ++n;
  }
  return n;
}
}  // namespace

int expected_writers(const std::vector<Participant>& all, const std::string& self, Topic t) {
  return count(all, self, t, true);
}
int expected_readers(const std::vector<Participant>& all, const std::string& self, Topic t) {
  return count(all, self, t, false);
}

}  // namespace skyweave
