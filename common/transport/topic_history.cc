#include "common/transport/topic_history.h"

#include <stdexcept>

namespace skyweave {

TopicHistory topic_history(Topic kind) {
  switch (kind) {
    case Topic::kSlot:
      return {false, 16, true};
    case Topic::kObservation:
    case Topic::kProposal:
    case Topic::kAction:
    case Topic::kStatus:
      return {false, 64, true};
    case Topic::kExperience:
      // Not KEEP_ALL: a dead BS's reader stays matched until its lease runs out, acknowledging
      // nothing, and a bounded KEEP_ALL history would block the UAVs' writes meanwhile (an
      // unbounded transient local one would grow forever). The BS takes every sample on arrival,
      // so none of 1024 per UAV is ever overwritten before its reader has it.
      return {false, 1024, true};
    case Topic::kFormation:
      return {false, 64, true};
    case Topic::kPolicy:
      return {false, 8, true};
    case Topic::kMetrics:
      return {true, 0, false};
    case Topic::kReady:
      return {false, 1, true};
  }
  throw std::logic_error("topic_history: unknown topic");
}

}  // namespace skyweave
