// The UAV role over the port (SPEC sections 5, 6): one per UAV process. On its observation of a
// slot it plans its action (a scripted policy until the learning issue) and sends the action to the
// env and its status report to the BS; the report is held back by the emulated latency of its hop
// path in the formation in force (`latency.u2b_ms` direct, plus `latency.u2u_ms` per relay hop,
// plus uniform jitter in [0, `latency.jitter_ms`] from the UAV's own generator).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/protocol/gate.h"
#include "common/transport/port.h"
#include "common/util/rng.h"
#include "uav_agent/scripted_policy.h"

namespace skyweave {

class UavRole final : public Role {
 public:
  // Throws std::invalid_argument for an unknown policy or an id outside 1..N.
  UavRole(const Config& config, std::string run_id, int id, const std::string& policy);

  std::string name() const override;
  TopicSet subscriptions() const override {
    return topic_bit(Topic::kSlot) | topic_bit(Topic::kObservation) | topic_bit(Topic::kFormation);
  }
  void start(Port&) override {}
  void on_message(const Message& m, Port& out) override;
  // Its own observation, or one naming no UAV of the run (counted as unknown_uav).
  bool wants(const Message& m) const override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;

 private:
  void on_observation(const msg::Observation& o, Port& out);
  void on_formation(const msg::FormationUpdate& f);
  double report_delay_ms();

  const Config& config_;
  std::string run_id_;
  int id_;
  std::unique_ptr<ScriptedPolicy> policy_;
  Rng jitter_;
  std::optional<SlotId> last_;  // last observation acted on
  std::vector<std::uint16_t> hops_;  // next hops of the newest formation
  SlotId hops_slot_{};
  RejectCounter rejects_;
  bool finished_ = false;
};

}  // namespace skyweave
