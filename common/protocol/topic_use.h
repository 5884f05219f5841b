// Which optional topics a run uses, from its config alone: every process computes the same
// topology (topology.h) and so knows which peers to wait for.
#pragma once

#include "common/io/config.h"
#include "common/transport/topology.h"

namespace skyweave {

// Proposals for BO-MADDPG; experience and policy whenever the BS trains; the formation at the
// UAVs only when they delay their reports by its hop path (latency.*).
TopicUse topic_use(const Config& c);

}  // namespace skyweave
