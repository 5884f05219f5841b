// The UAV role over the port (SPEC sections 5, 6): one per UAV process. On its observation of a
// slot it sends its status report to the BS, plans its action and sends it to the env.
//
// Planning by `learn.algo`:
//   none       the scripted policy (`--policy`);
//   bo         the BO estimate a_hat_i (BoPlanner on the UAV's own (position, sensed bits));
//   layered    the actor pi_i(o_i), plus exploration in training episodes;
//   joint      the same with N + 1 next-hop scores, the argmax sent as the hop;
//   bo_maddpg  Algorithm 2: the UAV publishes its proposal (o_i, actor action, BO action), waits for
//              every peer's, and its critic copy picks the candidate with the higher
//              Q_i(o, a_i, a_-i), a_-i the peers' proposed actor actions.
// Learning runs also send, once the next observation has completed it, the slot's transition
// (o_i, a_i, r_i, o'_i, done) to the BS, and in lockstep wait for the policy version
// learning.h's sync rule names before acting. In realtime they act at once with the newest policy
// they hold (waiting only for the first), and a slot whose observation is overtaken by the next
// before the UAV could act (the first policy or a peer's proposal still out) goes to the BS
// marked missed, as does one whose action the env did not apply (Observation.missed).
//
// The status report is held back by the emulated latency of the UAV's hop path in the formation
// in force (`latency.u2b_ms` direct, plus `latency.u2u_ms` per relay hop, plus uniform jitter in
// [0, `latency.jitter_ms`] from the UAV's own generator).
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/bo/bo_planner.h"
#include "common/io/config.h"
#include "common/protocol/gate.h"
#include "common/protocol/learning.h"
#include "common/transport/port.h"
#include "common/util/rng.h"
#include "uav_agent/policy_copy.h"
#include "uav_agent/scripted_policy.h"

namespace skyweave {

class UavRole final : public Role {
 public:
  // Throws std::invalid_argument for an unknown policy or an id outside 1..N. `episodes`:
  // training episodes of the run (for the evaluation schedule).
  UavRole(const Config& config, std::string run_id, int id, const std::string& policy,
          int episodes = 1, StartPoint start = {});

  std::string name() const override;
  TopicSet subscriptions() const override;
  void start(Port&) override {}
  void on_message(const Message& m, Port& out) override;
  // Its own observation and policy, or ones naming no UAV of the run (counted as unknown_uav).
  bool wants(const Message& m) const override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;

 private:
  // The observation being acted on, while the policy or peer proposals are awaited.
  struct Pending {
    SlotId slot;
    Vec2 position;
    std::vector<float> features;
    bool planned = false;
    Eigen::VectorXf actor;  // behaviour actor action (exploration included)
    Action bo;              // a_hat_i
  };
  // The last action of a training episode, waiting for the next observation to complete it.
  struct Transition {
    SlotId slot;
    std::vector<float> obs;
    std::vector<float> action;
    bool sent = true;  // false: overtaken before the UAV acted (realtime)
  };

  void on_observation(const msg::Observation& o, Port& out);
  void on_formation(const msg::FormationUpdate& f);
  void on_policy(const msg::Policy& p, Port& out);
  void on_proposal(const msg::Proposal& p, Port& out);
  void begin_episode(std::uint32_t episode);
  void maybe_finish(Port& out);
  void send_experience(const msg::Observation& next, Port& out);
  void send_status(const msg::Observation& o, Port& out);
  void try_act(Port& out);
  // Realtime: the pending slot's observation was overtaken by the next one.
  void abandon_pending();
  // Loads the policy the action of this slot needs; false while it has not arrived.
  bool load_policy();
  void plan(Pending& p, Port& out);
  // Sends the better candidate; false while a peer's proposal is missing.
  bool arbitrate(const Pending& p, Port& out);
  void send_action(const Pending& p, const std::vector<float>& executed, msg::ActionSource source,
                   int hop, float q_actor, float q_bo, Port& out);
  std::uint64_t needed_policy() const;
  bool training() const { return config_.learn.learns() && !plan_.eval; }
  double report_delay_ms();

  const Config& config_;
  std::string run_id_;
  int id_;
  int n_;
  std::unique_ptr<ScriptedPolicy> policy_;
  Rng jitter_;
  std::optional<SlotId> last_;  // last observation taken
  SlotId first_;                // the slot the run starts at
  std::vector<std::uint16_t> hops_;  // next hops of the newest formation
  SlotId hops_slot_{};
  RejectCounter rejects_;
  bool run_ended_ = false;
  bool finished_ = false;

  // Learning state.
  EpisodeSchedule schedule_;
  EpisodePlan plan_;
  learn::MaddpgConfig shapes_;
  std::optional<PolicyCopy> copy_;
  std::map<std::uint64_t, msg::Policy> policies_;  // received, not yet in use, by tag
  std::optional<bo::BoPlanner> planner_;
  Rng explore_;
  std::uint64_t train_slot_ = 0;     // g of the current training slot
  std::uint64_t episode_start_ = 0;  // g at the start of the current training episode
  std::vector<double> policy_lag_slots_;  // per training action: g minus the policy's sync point
  std::optional<Pending> pending_;
  std::optional<Transition> transition_;
  std::map<SlotId, std::vector<std::optional<msg::Proposal>>> proposals_;  // by slot, index j-1
};

}  // namespace skyweave
