// Which participant may write what (docs/protocol.md "Writers"). Every sample of a run has one
// role that may write it: an action, status, proposal or experience of UAV i only "uav i"; an
// observation or slot start only "env"; a formation or policy only "bs"; metrics and ready only
// the role they name as their source; only the roles of the run's topology. A participant stands
// for the role its discovery data names (user data "run_id=RUN;self=ROLE", qos.cc), and the first
// participant to name a role holds it: the processes of a run are all there before the first slot.
// A sample from any other participant (a recorder, a rogue, another vendor's, another run's) is
// foreign: rejected before the role sees it, and counted by topic.
//
// A role process started again after a death (its discovery data says "rejoin=1") takes its role
// over from the participant that held it, if that one has written nothing since the newcomer was
// discovered: a dead process writes nothing, a live one writes every slot. Without DDS Security
// nothing proves who a participant is; this keeps out every participant that does not pretend to
// be one of the run's processes, and one that does while the real one is alive.
//
// Pure and thread-safe: the DDS adapter calls admit() from its listener threads.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/transport/message.h"

namespace skyweave {

// A participant, as the 12 bytes of its GUID prefix.
using ParticipantKey = std::array<std::uint8_t, 12>;

// What a participant's discovery data says of it.
struct ParticipantClaim {
  std::string run_id;
  std::string role;
  bool rejoin = false;
  // When this process heard of the participant (for a rejoin's takeover).
  std::chrono::steady_clock::time_point discovered{};
};

// "run_id=RUN;self=ROLE[;rejoin=1]" (qos.cc); nullopt for anything else.
std::optional<ParticipantClaim> parse_claim(const std::string& user_data);
std::string claim_user_data(const std::string& run_id, const std::string& role, bool rejoin);

// The role that may write `m`.
std::string writer_role(const Message& m);

class WriterBinding {
 public:
  // `roles`: the run's (its topology's names); a sample naming another role is foreign. `self`:
  // this process's role, held by `own` (its samples to itself are its own).
  WriterBinding(std::string run_id, const std::vector<std::string>& roles, const std::string& self,
                const ParticipantKey& own);

  // Whether `m`, written by `writer`, is admitted. `claim`: what the writer's participant's
  // discovery data says (nullopt: none, or not discovered). Counts what it rejects.
  bool admit(const Message& m, const ParticipantKey& writer,
             const std::optional<ParticipantClaim>& claim,
             std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now());
  // The same, the claim asked of `claim_of` (under the binding's lock) only when the writer does
  // not already hold the role, as every sample after a role's first does: a listener thread then
  // copies no claim.
  using ClaimOf = std::function<std::optional<ParticipantClaim>()>;
  bool admit(const Message& m, const ParticipantKey& writer, const ClaimOf& claim_of,
             std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now());

  // Foreign samples rejected, per topic.
  std::array<std::uint64_t, kTopicCount> foreign() const;
  // Roles taken over by a rejoining participant.
  std::uint64_t takeovers() const;

 private:
  struct Holder {
    ParticipantKey key{};
    std::chrono::steady_clock::time_point last_sample{};
  };

  std::string run_id_;
  std::set<std::string> roles_;
  mutable std::mutex mutex_;
  std::map<std::string, Holder> holders_;  // by role
  std::array<std::uint64_t, kTopicCount> foreign_{};
  std::uint64_t takeovers_ = 0;
};

}  // namespace skyweave
