#include "common/protocol/topic_use.h"

namespace skyweave {

TopicUse topic_use(const Config& c) {
  return {c.learn.algo == Algo::kBoMaddpg, c.learn.learns(), c.latency.emulated()};
}

}  // namespace skyweave
