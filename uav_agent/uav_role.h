// The UAV role over the port (docs/learning.md, docs/protocol.md): one per UAV process. On its
// observation of a slot it sends its status report to the BS, asks its trajectory planner
// (planners/registry.h, by `learn.algo`, or `--policy` for learn.algo none) for the action and
// sends it to the env.
//
// The role keeps the protocol around the planner: it validates every sample; it loads the policy
// version the slot needs (learning.h's sync rule: in lockstep it waits for exactly that version,
// in realtime it acts at once with the newest it holds, waiting only for the first) when the
// planner acts with the BS's networks; it publishes the planner's proposal and collects the peers'
// (BO-MADDPG); and for a planner that chooses the next hop (Joint-MADDPG) it holds the status
// report back until the action, whose hop the report carries. Learning runs also send, once the
// next observation has completed it, the slot's transition (o_i, a_i, r_i, o'_i, done) to the BS.
// In realtime a slot whose observation is overtaken by the next before the UAV could act goes to
// the BS marked missed, as does one whose action the env did not apply (Observation.missed).
//
// The status report is held back by the emulated latency of the UAV's hop path in the formation
// in force (`latency.u2b_ms` direct, plus `latency.u2u_ms` per relay hop, plus uniform jitter in
// [0, `latency.jitter_ms`] from the UAV's own generator).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/protocol/episode_schedule.h"
#include "common/protocol/gate.h"
#include "common/protocol/learning.h"
#include "common/protocol/validate.h"
#include "common/transport/port.h"
#include "common/util/reservoir.h"
#include "uav_agent/peer_proposals.h"
#include "uav_agent/planners/registry.h"
#include "uav_agent/policy_versions.h"
#include "uav_agent/report_delay.h"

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
  std::uint64_t progress() const override { return progress_; }

 private:
  void dispatch(const Message& m, Port& out);
  // The observation being acted on, while the policy or peer proposals are awaited.
  struct Pending {
    SlotId slot;
    Vec2 position;
    std::vector<float> features;
    bool planned = false;
    std::optional<msg::Status> status;  // held back until the action (a planner that picks the hop)
    TimeNs plan_ns = 0;                 // what plan() took, by the port's clock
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
  msg::Status status_of(const msg::Observation& o) const;
  void send_status(msg::Status status, int hop, Port& out);
  void try_act(Port& out);
  // Realtime: the pending slot's observation was overtaken by the next one.
  void abandon_pending();
  void plan(Pending& p, Port& out);
  void send_action(Pending& p, const PlannedAction& a, Port& out);
  SlotView view(const Pending& p) const;
  std::uint64_t needed_policy() const;
  bool training() const { return config_.learn.learns() && !plan_.eval; }
  PolicyCopy* policy() { return versions_ ? &versions_->copy() : nullptr; }

  const Config& config_;
  std::string run_id_;
  SampleRules rules_;
  int id_;
  int n_;
  std::unique_ptr<TrajectoryPlanner> planner_;
  TrajectoryPlanner::Needs needs_;
  ReportDelay delay_;
  std::optional<SlotId> last_;  // last observation taken
  SlotId first_;                // the slot the run starts at
  RejectCounter rejects_;
  bool run_ended_ = false;
  bool finished_ = false;
  std::uint64_t progress_ = 0;  // samples handled and not rejected

  // Learning state.
  EpisodeSchedule schedule_;
  EpisodePlan plan_;
  learn::MaddpgConfig shapes_;
  std::optional<PolicyVersions> versions_;  // planners that act with the BS's networks
  std::uint64_t train_slot_ = 0;            // g of the current training slot
  std::uint64_t episode_start_ = 0;         // g at the start of the current training episode
  // Per training action: g minus the policy's sync point.
  Reservoir policy_lag_slots_{kFigureSample, 3};
  // Per action, what the planner's plan() and act() took (the UAV's local decision cost: for
  // BO-MADDPG the BO estimate, the actor and two critic scores), by the port's clock: wall time
  // over DDS, nothing in sim's virtual clock.
  Reservoir planner_us_{kFigureSample, 4};
  std::optional<Pending> pending_;
  std::optional<Transition> transition_;
  PeerProposals proposals_;
};

}  // namespace skyweave
