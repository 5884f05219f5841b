// Who publishes and who subscribes what in a run (SPEC section 6). The DDS adapter derives from it
// how many peers each endpoint must match before a process may declare itself ready, and the
// launcher which processes to expect.
#pragma once

#include <string>
#include <vector>

#include "common/transport/message.h"

namespace skyweave {

struct Participant {
  std::string name;        // "env", "bs", "uav 3", "launcher"
  TopicSet publishes = 0;
  TopicSet subscribes = 0;
};

// Which learning topics a run uses (learn.algo): proposals for BO-MADDPG, experience and policy
// whenever the BS trains.
struct LearningTopics {
  bool proposals = false;
  bool training = false;
};

// env, bs, uav 1..N, launcher, in that order.
std::vector<Participant> swarm_topology(int uavs, const LearningTopics& learning = {});

// How many participants other than `self` publish / subscribe `t`.
int expected_writers(const std::vector<Participant>& all, const std::string& self, Topic t);
int expected_readers(const std::vector<Participant>& all, const std::string& self, Topic t);

inline std::string uav_name(int id) { return "uav " + std::to_string(id); }

}  // namespace skyweave
