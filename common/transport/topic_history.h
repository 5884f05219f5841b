// How much of each topic its writers keep, and for whom (docs/protocol.md "Topics", its QoS
// column): the part of a topic's QoS that the protocol rests on, apart from the Fast DDS adapter
// that applies it (dds/qos.cc); crash survival counts on it (common/app/journaled_role.h).
#pragma once

#include "common/transport/message.h"

namespace skyweave {

struct TopicHistory {
  bool keep_all = false;
  int depth = 1;  // KEEP_LAST depth (per instance for keyed topics)
  bool transient_local = false;
};

// Every topic a restartable role reads is transient local: the restarted process's new readers
// get the last `depth` samples of every writer (per instance), among them the ones its
// predecessor died before it journaled. Metrics go to the launcher alone, which is not
// restarted.
TopicHistory topic_history(Topic kind);

}  // namespace skyweave
