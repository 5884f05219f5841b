// Centralized MADDPG training at the BS (docs/learning.md): the BS trains all critics and
// actors from the UAVs' experience reports. Pure: no port, no file.
//
// Each UAV reports its part of a slot's transition (o_i, a_i, r_i, o'_i, done); the trainer joins
// the N parts of a slot, strictly in slot order, into one joint transition of the replay buffer and
// then takes one MADDPG update (every agent: a critic TD step and an actor step) once the replay
// holds `learn.warmup` transitions (0: one batch). Training slots are counted over the run (g);
// after transition g - 1 a policy broadcast is due when g is a multiple of `learn.sync_every` or
// the transition ended an episode (learning.h's sync rule, which the UAVs apply too). A slot with a
// part marked missed (realtime: the env hovered the UAV instead) is joined and counted but
// left out of the replay: it is no transition of the policy that was acted on.
//
// Lockstep: the UAVs run ahead of the trainer by less than one sync period, within the episode.
// Realtime: they do not wait for policies, so reports of any later slot of a training episode of
// the run are kept until their turn.
//
// Its whole state (networks, Adam, replay, sampling generator, counters) goes into one checkpoint
// payload, so a run resumed at an episode boundary continues bit for bit.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/learn/maddpg.h"
#include "common/learn/replay.h"
#include "common/protocol/episode_schedule.h"
#include "common/protocol/gate.h"
#include "common/protocol/learning.h"
#include "common/transport/message.h"
#include "common/util/rng.h"

namespace skyweave {

class Trainer {
 public:
  // `episodes`: the run's training episodes (for the evaluation schedule).
  Trainer(const Config& config, int episodes);

  // Keeps a UAV's report, valid as a sample (validate.h), until its slot is joined: nullopt, or
  // why it was rejected (stale_slot, future_slot, duplicate; unknown_uav guards the index).
  std::optional<std::string> accept(const msg::Experience& e);

  // Whether every UAV's part of the next slot in order is in.
  bool ready() const;
  struct Step {
    bool sync = false;         // publish the policies now (tagged train_slot())
    bool episode_end = false;  // the transition ended a training episode
  };
  // Joins the next slot, trains, and says what is due. Requires ready().
  Step step();

  // The weights of UAV i's actor and (for BO-MADDPG) critic, tagged with train_slot().
  msg::Policy policy(int uav, const std::string& run_id) const;

  std::uint64_t train_slot() const { return train_slot_; }
  std::uint64_t version() const { return version_; }
  int train_episodes() const { return train_episodes_; }
  std::uint64_t updates() const { return updates_; }
  // Slots joined but left out of training (a part missed).
  std::uint64_t skipped() const { return skipped_; }
  // The slot whose reports are awaited (waiting_for).
  SlotId next() const { return next_; }

  std::vector<std::uint8_t> checkpoint() const;
  // Where a run resumed from this trainer's state starts.
  StartPoint start() const;
  // The same from a payload's counters alone (throws like restore).
  static StartPoint start_of(std::span<const std::uint8_t> payload, const EpisodeSchedule& schedule,
                             const std::string& what);
  // Throws std::runtime_error naming `what` when the payload does not fit this configuration.
  void restore(std::span<const std::uint8_t> payload, const std::string& what);

  // Whether no report waits for its slot: the trainer's whole state is then its checkpoint
  // payload, the slot awaited and the skipped count (a snapshot of the BS, bs_role.h).
  bool idle() const { return window_.empty(); }
  // That state; requires idle(). restore_state() throws like restore().
  std::vector<std::uint8_t> save_state() const;
  void restore_state(std::span<const std::uint8_t> state, const std::string& what);

 private:
  const Config& config_;
  EpisodeSchedule schedule_;
  learn::MaddpgConfig shapes_;
  learn::Maddpg maddpg_;
  learn::ReplayBuffer replay_;
  learn::ReplayBatch batch_;
  Rng replay_rng_;
  std::uint64_t train_slot_ = 0;
  std::uint64_t version_ = 0;
  std::uint64_t updates_ = 0;
  std::uint64_t skipped_ = 0;  // not in the checkpoint: lockstep never skips
  int train_episodes_ = 0;
  SlotId next_{};
  // Reports of the slots from next_ on, by slot, index i-1.
  std::map<SlotId, std::vector<std::optional<msg::Experience>>> window_;
  // The joint transition step() builds, sized once.
  Eigen::VectorXf obs_, act_, reward_, next_obs_;

  SlotId next_training_slot() const;  // slot 0 of the next training episode
};

}  // namespace skyweave
