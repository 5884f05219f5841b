#include "common/transport/topology.h"

#include <fnmatch.h>

#include <algorithm>
#include <stdexcept>
#include <variant>

namespace skyweave {

std::vector<Participant> swarm_topology(int uavs, const TopicUse& use) {
  const TopicSet ready = topic_bit(Topic::kReady), metrics = topic_bit(Topic::kMetrics);
  // Topics a run does not use get no endpoint: they would cost discovery and matching for nothing.
  const TopicSet proposal = use.proposals ? topic_bit(Topic::kProposal) : 0;
  const TopicSet experience = use.training ? topic_bit(Topic::kExperience) : 0;
  const TopicSet policy = use.training ? topic_bit(Topic::kPolicy) : 0;
  const TopicSet formation = use.formation_to_uavs ? topic_bit(Topic::kFormation) : 0;
  std::vector<Participant> all;
  all.push_back({"env", topic_bit(Topic::kSlot) | topic_bit(Topic::kObservation) | metrics | ready,
                 topic_bit(Topic::kAction) | topic_bit(Topic::kFormation) | ready});
  all.push_back({"bs", topic_bit(Topic::kFormation) | policy | metrics | ready,
                 topic_bit(Topic::kSlot) | topic_bit(Topic::kStatus) | experience | ready});
  for (int id = 1; id <= uavs; ++id) {
    all.push_back({uav_name(id),
                   topic_bit(Topic::kAction) | topic_bit(Topic::kStatus) | proposal | experience |
                       metrics | ready,
                   topic_bit(Topic::kSlot) | topic_bit(Topic::kObservation) | formation | policy |
                       proposal | ready,
                   id});
  }
  all.push_back({"launcher", ready, metrics | ready});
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

constexpr const char* kHub = "launcher";
constexpr const char* kToHub = "ready to launcher";
constexpr const char* kFromHub = "ready from launcher";

// With a ready hub, a process other than the hub exchanges Ready with the hub alone.
bool through_hub(const std::vector<Participant>& all, const std::string& self, Topic t) {
  return t == Topic::kReady && self != kHub && !ready_hub(all).empty();
}

int expected_writers(const std::vector<Participant>& all, const std::string& self, Topic t) {
  return through_hub(all, self, t) ? 1 : count(all, self, t, true);
}
int expected_readers(const std::vector<Participant>& all, const std::string& self, Topic t) {
  return through_hub(all, self, t) ? 1 : count(all, self, t, false);
}

int addressee(const Message& m) {
  return std::visit(
      [](const auto& sample) -> int {
        using T = std::decay_t<decltype(sample)>;
        if constexpr (std::is_same_v<T, msg::Observation> || std::is_same_v<T, msg::Policy>) {
          return sample.uav();
        } else {
          return 0;
        }
      },
      m);
}

std::string write_partition_of_uav(int id) { return "from " + uav_name(id); }

std::string read_partition(const Participant& reader, Topic t) {
  if (uav_written(t)) return "from uav *";
  return addressed(t) && reader.uav > 0 ? uav_name(reader.uav) : std::string();
}

bool partitions_match(const std::string& writer, const std::string& reader) {
  return writer == reader || fnmatch(reader.c_str(), writer.c_str(), 0) == 0 ||
         fnmatch(writer.c_str(), reader.c_str(), 0) == 0;
}

std::string ready_hub(const std::vector<Participant>& all) {
  for (const auto& p : all) {
    if (p.name == kHub) return kHub;
  }
  return {};
}

std::string read_partition(const std::vector<Participant>& all, const Participant& reader,
                           Topic t) {
  if (t == Topic::kReady && !ready_hub(all).empty()) {
    return reader.name == kHub ? kToHub : kFromHub;
  }
  return read_partition(reader, t);
}

std::vector<Route> write_routes(const std::vector<Participant>& all, const std::string& self,
                                Topic t) {
  const auto me =
      std::find_if(all.begin(), all.end(), [&](const Participant& p) { return p.name == self; });
  if (me == all.end() || !(me->publishes & topic_bit(t))) return {};
  if (t == Topic::kReady && !ready_hub(all).empty()) {
    return {Route{self == kHub ? kFromHub : kToHub, expected_readers(all, self, t), 0}};
  }
  if (uav_written(t)) {
    if (me->uav <= 0) {
      throw std::invalid_argument("topology: '" + self + "' writes " + topic_name(t) +
                                  " but is no UAV (Participant::uav is 0)");
    }
    return {Route{write_partition_of_uav(me->uav), expected_readers(all, self, t), 0}};
  }
  if (!addressed(t)) return {Route{"", expected_readers(all, self, t), 0}};
  std::vector<Route> routes;
  int everything = 0;  // readers outside any UAV partition (a test's own participants)
  for (const auto& p : all) {
    if (p.name == self || !(p.subscribes & topic_bit(t))) continue;
    if (p.uav > 0) {
      routes.push_back({read_partition(p, t), 1, p.uav});
    } else {
      ++everything;
    }
  }
  if (everything > 0 || routes.empty()) routes.push_back({"", everything, 0});
  return routes;
}

int participant_index(const std::vector<Participant>& all, const std::string& self) {
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Participant& p) { return p.name == self; });
  if (it == all.end()) throw std::invalid_argument("topology: no participant '" + self + "'");
  return static_cast<int>(it - all.begin());
}

std::vector<int> discovery_peers(const std::vector<Participant>& all, const std::string& self) {
  const Participant& me = all[static_cast<std::size_t>(participant_index(all, self))];
  const std::string hub = ready_hub(all);
  const TopicSet ready = topic_bit(Topic::kReady);
  std::vector<int> peers;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Participant& q = all[k];
    if (q.name == self) continue;
    TopicSet shared = (me.publishes & q.subscribes) | (q.publishes & me.subscribes);
    // Ready through the hub: only the hub and each other process exchange it.
    if (!hub.empty() && self != hub && q.name != hub) shared &= ~ready;
    if (shared != 0) peers.push_back(static_cast<int>(k));
  }
  return peers;
}

}  // namespace skyweave
