#include "common/transport/dds/slot_floor.h"

#include <time.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/io/summary.h"
#include "common/transport/dds/dds_session.h"
#include "common/transport/dds/hub_discovery.h"
#include "common/transport/dds/intraprocess.h"
#include "common/transport/topology.h"

namespace skyweave {

namespace {

using dds::DdsSession;
using Clock = std::chrono::steady_clock;
constexpr int kWarmUp = 10;
constexpr auto kMatchTimeout = std::chrono::seconds(60);
constexpr auto kSlotTimeout = std::chrono::seconds(5);
// A BS or UAV process hears nothing while the others match: as long as the match may take.
constexpr auto kQuietTimeout = kMatchTimeout;
const std::string kPrefix = "skyweave/bench/floor/";

// CPU time of every thread of this process (a system call: taken twice per participant, never per
// sample).
double process_cpu_s() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

struct Counters {
  std::atomic<long> observations{0}, observations_foreign{0}, statuses{0}, actions{0},
      formations{0}, experiences{0}, proposals{0}, policies{0};
  // The process's CPU time when its participant took the first sample of the first timed slot
  // (negative: not yet).
  std::atomic<double> cpu_from{-1};

  void timed_slot_began() {
    double unset = -1;
    if (cpu_from.load() < 0) cpu_from.compare_exchange_strong(unset, process_cpu_s());
  }

  // Read once the sessions are gone (no listener thread writes any more); the env adds its slot
  // times.
  SlotFloorShare share(double cpu_s, std::vector<double> took_us = {}, double timed_s = 0) const {
    SlotFloorShare s;
    s.cpu_s = cpu_s;
    s.took_us = std::move(took_us);
    s.timed_s = timed_s;
    s.observations = observations;
    s.observations_foreign = observations_foreign;
    s.statuses = statuses;
    s.actions = actions;
    s.formations = formations;
    s.experiences = experiences;
    s.proposals = proposals;
    s.policies = policies;
    return s;
  }
  long total() const {
    return observations + observations_foreign + statuses + actions + formations + experiences +
           proposals + policies;
  }
};

bool sync_point(std::uint32_t slot, const SlotFloorFlow& flow) {
  return slot % static_cast<std::uint32_t>(flow.sync_every) == 0;
}
std::vector<float> floats(int n) { return std::vector<float>(static_cast<std::size_t>(n), 0.0F); }

// A sample of the floor's run for UAV `uav` (its sender or addressee) and `slot`.
template <class Sample>
Sample sample_of(int uav, std::uint32_t slot) {
  Sample s;
  s.run_id("floor");
  s.uav(static_cast<std::uint16_t>(uav));
  s.slot(slot);
  return s;
}

// The env: writes each slot's samples, counts the slot's answers and starts the next slot.
class EnvRole {
 public:
  EnvRole(DdsSession& session, int uavs, long slots, const SlotFloorFlow& flow, Counters& count)
      : session_(session), uavs_(uavs), slots_(slots), flow_(flow), count_(count) {
    for (int i = 1; i <= uavs; ++i) {
      observation_out_.push_back(
          session.add_writer(Topic::kObservation, kPrefix + "observation", uav_name(i)));
    }
    // What UAVs write comes from a partition per UAV, read with one pattern (topology.h).
    const Participant reader;
    action_in_ = session.add_reader(
        Topic::kAction, kPrefix + "action",
        [this, &count](Message&& m) {
          ++count.actions;
          answer(std::get<msg::UavAction>(m).slot(), false);
        },
        read_partition(reader, Topic::kAction));
    formation_in_ =
        session.add_reader(Topic::kFormation, kPrefix + "formation", [this, &count](Message&& m) {
          ++count.formations;
          answer(std::get<msg::FormationUpdate>(m).slot(), true);
        });
  }

  bool matched() const {
    bool ok = session_.matched_writers(action_in_) == uavs_ &&
              session_.matched_writers(formation_in_) == 1;
    for (int w : observation_out_) ok = ok && session_.matched_readers(w) == 1;
    return ok;
  }

  // Steps every slot; throws if a slot takes longer than kSlotTimeout.
  void run() {
    begin_slot(0);
    std::unique_lock lock(mutex_);
    std::uint32_t seen = current_;
    while (current_ < slots_) {
      if (!done_.wait_for(lock, kSlotTimeout, [&] { return current_ != seen; })) {
        throw std::runtime_error("slot-floor: slot " + std::to_string(current_) +
                                 " got no answer for 5 s");
      }
      seen = current_;
    }
  }

  std::vector<double> took_us() const {
    std::lock_guard lock(mutex_);
    return took_us_;
  }
  double timed_s() const {
    std::lock_guard lock(mutex_);
    return std::chrono::duration<double>(finished_at_ - timed_from_).count();
  }

 private:
  // One answer (an action or the formation) of slot `slot`.
  void answer(std::uint32_t slot, bool formation) {
    std::optional<std::uint32_t> next;
    {
      std::lock_guard lock(mutex_);
      if (slot != current_) return;
      (formation ? formation_ : actions_) += 1;
      if (actions_ < uavs_ || formation_ < 1) return;
      took_us_.push_back(
          std::chrono::duration<double, std::micro>(Clock::now() - started_).count());
      actions_ = formation_ = 0;
      if (++current_ == slots_) {
        finished_at_ = Clock::now();
        done_.notify_all();
        return;
      }
      next = current_;
    }
    begin_slot(*next);  // outside the lock: the first answers may come back while it writes
  }

  void begin_slot(std::uint32_t slot) {
    {
      std::lock_guard lock(mutex_);
      started_ = Clock::now();
      if (slot == kWarmUp) timed_from_ = started_;
    }
    if (slot == kWarmUp) count_.timed_slot_began();
    // The observations first, as the env writes them: they start the slot's critical path.
    for (int i = 0; i < uavs_; ++i) {
      auto o = sample_of<msg::Observation>(i + 1, slot);
      if (flow_.training) o.features() = floats(flow_.obs_dim);
      session_.write(observation_out_[static_cast<std::size_t>(i)], Message(o));
    }
  }

  DdsSession& session_;
  const int uavs_;
  const long slots_;
  const SlotFloorFlow flow_;
  Counters& count_;
  int action_in_ = -1, formation_in_ = -1;
  std::vector<int> observation_out_;
  mutable std::mutex mutex_;
  std::condition_variable done_;
  std::uint32_t current_ = 0;
  int actions_ = 0, formation_ = 0;
  Clock::time_point started_, timed_from_, finished_at_;
  std::vector<double> took_us_;
};

// The BS: the N-th status of a slot is the last (a UAV sends slot t+1's only after the formation
// of slot t reached the env), so a counter is enough; a UAV's experience of slot t - 1 may come
// after its status of slot t (another writer), so those are counted per slot.
class BsRole {
 public:
  BsRole(DdsSession& session, int uavs, const SlotFloorFlow& flow, Counters& count)
      : session_(session), uavs_(uavs), flow_(flow) {
    formation_out_ = session.add_writer(Topic::kFormation, kPrefix + "formation");
    const Participant reader;
    status_in_ = session.add_reader(
        Topic::kStatus, kPrefix + "status",
        [this, &count](Message&& m) {
          ++count.statuses;
          const std::uint32_t slot = std::get<msg::Status>(m).slot();
          if (slot == kWarmUp) count.timed_slot_began();
          std::lock_guard lock(mutex_);
          if (++statuses_of_slot_ < uavs_) return;
          statuses_of_slot_ = 0;
          msg::FormationUpdate f;
          f.run_id("floor");
          f.slot(slot);
          session_.write(formation_out_, Message(f));
        },
        read_partition(reader, Topic::kStatus));
    if (!flow.training) return;
    experience_in_ = session.add_reader(
        Topic::kExperience, kPrefix + "experience",
        [this, &count](Message&& m) {
          ++count.experiences;
          const std::uint32_t slot = std::get<msg::Experience>(m).slot();
          std::lock_guard lock(mutex_);
          if (++experiences_of_slot_[slot] < uavs_) return;
          experiences_of_slot_.erase(slot);
          if (sync_point(slot + 1, flow_)) send_policies(slot + 1);
        },
        read_partition(reader, Topic::kExperience));
    for (int i = 1; i <= uavs; ++i) {
      policy_out_.push_back(session.add_writer(Topic::kPolicy, kPrefix + "policy", uav_name(i)));
    }
  }

  bool matched() const {
    bool ok = session_.matched_readers(formation_out_) == 1 &&
              session_.matched_writers(status_in_) == uavs_;
    if (!flow_.training) return ok;
    for (int w : policy_out_) ok = ok && session_.matched_readers(w) == 1;
    return ok && session_.matched_writers(experience_in_) == uavs_;
  }

  // Slot 0 is a sync point whose policies need no experience: sent once every endpoint matched.
  void start() {
    if (!flow_.training) return;
    std::lock_guard lock(mutex_);
    send_policies(0);
  }

 private:
  void send_policies(std::uint32_t tag) {
    for (int i = 0; i < uavs_; ++i) {
      auto p = sample_of<msg::Policy>(i + 1, tag);
      p.actor() = floats(flow_.actor_floats);
      p.critic() = floats(flow_.critic_floats);
      session_.write(policy_out_[static_cast<std::size_t>(i)], Message(p));
    }
  }

  DdsSession& session_;
  const int uavs_;
  const SlotFloorFlow flow_;
  int formation_out_ = -1, status_in_ = -1, experience_in_ = -1;
  std::vector<int> policy_out_;
  std::mutex mutex_;
  int statuses_of_slot_ = 0;
  std::map<std::uint32_t, int> experiences_of_slot_;
};

// UAV `id`: answers its observation with a status and an action; in the training flow with its
// experience of the slot before, the status, then (at a sync point once it holds the slot's
// policy) a proposal, and the action once every peer's proposal of the slot is in.
class UavRole {
 public:
  UavRole(DdsSession& session, int id, int uavs, const SlotFloorFlow& flow, Counters& count)
      : session_(session), id_(id), uavs_(uavs), flow_(flow), count_(count) {
    status_out_ =
        session.add_writer(Topic::kStatus, kPrefix + "status", write_partition_of_uav(id));
    action_out_ =
        session.add_writer(Topic::kAction, kPrefix + "action", write_partition_of_uav(id));
    observation_in_ = session.add_reader(
        Topic::kObservation, kPrefix + "observation",
        [this](Message&& m) { on_observation(std::get<msg::Observation>(m)); }, uav_name(id));
    if (!flow.training) return;
    experience_out_ =
        session.add_writer(Topic::kExperience, kPrefix + "experience", write_partition_of_uav(id));
    policy_in_ = session.add_reader(
        Topic::kPolicy, kPrefix + "policy",
        [this](Message&& m) {
          ++count_.policies;
          std::lock_guard lock(mutex_);
          policy_tag_ = std::get<msg::Policy>(m).slot();
          step();
        },
        uav_name(id));
    // Every UAV's proposals, its own among them (a swarm's UAV drops it the same way).
    const Participant reader;
    proposal_out_ =
        session.add_writer(Topic::kProposal, kPrefix + "proposal", write_partition_of_uav(id));
    proposal_in_ = session.add_reader(
        Topic::kProposal, kPrefix + "proposal",
        [this](Message&& m) {
          const auto& p = std::get<msg::Proposal>(m);
          if (p.uav() == id_) return;
          ++count_.proposals;
          std::lock_guard lock(mutex_);
          ++proposals_of_slot_[p.slot()];
          step();
        },
        read_partition(reader, Topic::kProposal));
  }

  bool matched() const {
    const bool ok = session_.matched_readers(status_out_) == 1 &&
                    session_.matched_readers(action_out_) == 1 &&
                    session_.matched_writers(observation_in_) == 1;
    if (!flow_.training) return ok;
    // The proposal writer's readers: every UAV's, its own included.
    return ok && session_.matched_readers(experience_out_) == 1 &&
           session_.matched_writers(policy_in_) == 1 &&
           session_.matched_readers(proposal_out_) == uavs_ &&
           session_.matched_writers(proposal_in_) == uavs_;
  }

  // The slots it has acted in.
  long acted() const {
    std::lock_guard lock(mutex_);
    return acted_;
  }

 private:
  void on_observation(const msg::Observation& o) {
    if (o.uav() != id_) {
      ++count_.observations_foreign;
      return;
    }
    ++count_.observations;
    if (o.slot() == kWarmUp) count_.timed_slot_began();
    std::lock_guard lock(mutex_);
    slot_ = o.slot();
    if (flow_.training && slot_ > 0) {
      auto e = sample_of<msg::Experience>(id_, slot_ - 1);
      e.obs() = floats(flow_.obs_dim);
      e.action() = floats(flow_.act_dim);
      e.next_obs() = floats(flow_.obs_dim);
      session_.write(experience_out_, Message(e));
    }
    session_.write(status_out_, Message(sample_of<msg::Status>(id_, slot_)));
    observed_ = true;
    proposed_ = !flow_.training;
    step();
  }

  // Proposes once the slot's policy is in, acts once the peers' proposals are: whichever sample
  // comes last.
  void step() {
    if (!observed_) return;
    if (!proposed_) {
      if (sync_point(slot_, flow_) && (!policy_tag_ || *policy_tag_ < slot_)) return;
      auto p = sample_of<msg::Proposal>(id_, slot_);
      p.obs() = floats(flow_.obs_dim);
      session_.write(proposal_out_, Message(p));
      proposed_ = true;
    }
    if (flow_.training) {
      const auto peers = proposals_of_slot_.find(slot_);
      if (uavs_ > 1 && (peers == proposals_of_slot_.end() || peers->second < uavs_ - 1)) return;
      if (peers != proposals_of_slot_.end()) proposals_of_slot_.erase(peers);
    }
    session_.write(action_out_, Message(sample_of<msg::UavAction>(id_, slot_)));
    observed_ = false;
    ++acted_;
  }

  DdsSession& session_;
  const int id_, uavs_;
  const SlotFloorFlow flow_;
  Counters& count_;
  int status_out_ = -1, action_out_ = -1, observation_in_ = -1;
  int experience_out_ = -1, proposal_out_ = -1, proposal_in_ = -1, policy_in_ = -1;
  mutable std::mutex mutex_;
  std::uint32_t slot_ = 0;
  bool observed_ = false, proposed_ = false;
  std::optional<std::uint64_t> policy_tag_;
  std::map<std::uint32_t, int> proposals_of_slot_;
  long acted_ = 0;
};

void check_sizes(int uavs, int slots, const SlotFloorFlow& flow) {
  if (uavs < 1) throw std::invalid_argument("slot-floor: uavs must be >= 1");
  if (slots < 1) throw std::invalid_argument("slot-floor: slots must be >= 1");
  if (!flow.training) return;
  if (flow.sync_every < 1) throw std::invalid_argument("slot-floor: sync_every must be >= 1");
  if (flow.obs_dim < 0 || flow.act_dim < 0 || flow.actor_floats < 0 || flow.critic_floats < 0) {
    throw std::invalid_argument("slot-floor: a sample size is negative");
  }
}

// Fast DDS drops what a writer sends before a volatile reader matched: start once all did.
template <class Matched>
void wait_for_match(Matched matched, int participants) {
  const auto give_up = Clock::now() + kMatchTimeout;
  while (!matched()) {
    if (Clock::now() > give_up) {
      throw std::runtime_error("slot-floor: the " + std::to_string(participants) +
                               " participants did not match within 60 s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// Waits until `done` holds; throws if no sample arrived for kQuietTimeout meanwhile. Looks every
// 50 ms: a tighter poll would wake N + 1 processes a thousand times a second beside the flow it
// measures, and when a role ends does not count.
template <class Done>
void wait_until(Done done, const Counters& count, const std::string& role) {
  long seen = count.total();
  auto heard = Clock::now();
  while (!done()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (const long now = count.total(); now != seen) {
      seen = now;
      heard = Clock::now();
    } else if (Clock::now() - heard > kQuietTimeout) {
      throw std::runtime_error("slot-floor: " + role + " took nothing for 60 s");
    }
  }
}

// "uav 3" -> 3 if 1 <= 3 <= uavs; 0 otherwise.
int uav_id_of(const std::string& role, int uavs) {
  const std::string prefix = "uav ";
  if (role.compare(0, prefix.size(), prefix) != 0) return 0;
  int id = 0;
  const char* first = role.data() + prefix.size();
  const char* last = role.data() + role.size();
  const auto [at, error] = std::from_chars(first, last, id);
  return error == std::errc() && at == last && id >= 1 && id <= uavs ? id : 0;
}

}  // namespace

SlotFloorResult measure_slot_floor(const DdsConfig& given, int uavs, int slots,
                                   const SlotFloorFlow& flow) {
  check_sizes(uavs, slots, flow);
  // The floor's writers heartbeat as a swarm of `uavs` UAVs does.
  const DdsConfig dds = given.of_swarm(uavs);
  const dds::ScopedIntraprocessOff intraprocess_off;
  // Both outlive the sessions, whose listener threads write them: the env's and the others'.
  Counters count, others;
  std::vector<double> took_us;
  double timed_s = 0, cpu_s = 0;
  {
    // Sessions[0] the env's, [1] the BS's, then the UAVs'; they go before the roles whose
    // handlers their listener threads call.
    std::vector<std::unique_ptr<DdsSession>> sessions;
    sessions.push_back(
        std::make_unique<DdsSession>(dds, "", dds::ParticipantIdentity{"floor", "env"}));
    sessions.push_back(
        std::make_unique<DdsSession>(dds, "", dds::ParticipantIdentity{"floor", "bs"}));
    for (int i = 1; i <= uavs; ++i) {
      sessions.push_back(
          std::make_unique<DdsSession>(dds, "", dds::ParticipantIdentity{"floor", uav_name(i)}));
    }
    DdsSession& env = *sessions[0];
    // One process: the env's start of the timed slots is every participant's.
    EnvRole env_role(env, uavs, kWarmUp + slots, flow, count);
    BsRole bs_role(*sessions[1], uavs, flow, others);
    std::vector<std::unique_ptr<UavRole>> uav_roles;
    for (int i = 1; i <= uavs; ++i) {
      uav_roles.push_back(std::make_unique<UavRole>(*sessions[static_cast<std::size_t>(i + 1)], i,
                                                    uavs, flow, others));
    }
    wait_for_match(
        [&] {
          bool ok = env_role.matched() && bs_role.matched();
          for (const auto& u : uav_roles) ok = ok && u->matched();
          return ok;
        },
        uavs + 2);
    bs_role.start();
    env_role.run();
    cpu_s = process_cpu_s() - count.cpu_from;
    // The last slot's answers are in; what the env wrote is acknowledged before closing.
    env.wait_for_acknowledgments(std::chrono::seconds(5));
    sessions.clear();
    took_us = env_role.took_us();
    timed_s = env_role.timed_s();
  }
  return combine_slot_floor({count.share(cpu_s, std::move(took_us), timed_s), others.share(0)},
                            slots);
}

SlotFloorShare run_slot_floor_role(const DdsConfig& given, const std::string& role, int uavs,
                                   int slots, const SlotFloorFlow& flow) {
  check_sizes(uavs, slots, flow);
  // The floor's writers heartbeat as a swarm of `uavs` UAVs does.
  const DdsConfig dds = given.of_swarm(uavs);
  const int id = uav_id_of(role, uavs);
  if (role != "env" && role != "bs" && id == 0) {
    throw std::invalid_argument("slot-floor: no role '" + role +
                                "' (env, bs or uav I, 1 <= I <= " + std::to_string(uavs) + ")");
  }
  // Fast DDS's same-process delivery stays on, as in a swarm: only a UAV's own proposals take it.
  Counters count;  // outlives the session, whose listener threads write it
  const long stepped = kWarmUp + slots;
  // dds.discovery hubs as in a swarm: participant ids and peers from the swarm's topology, whose
  // env, BS and UAVs exchange the floor's topics (its launcher is absent here).
  std::optional<dds::HubPeers> hubs;
  if (dds.discovery == "hubs") {
    const std::vector<Participant> topology =
        swarm_topology(uavs, {flow.training, flow.training, false});
    hubs = dds::HubPeers{participant_index(topology, role), discovery_peers(topology, role)};
  }
  // The session goes before the role whose handlers its listener threads call: each branch ends
  // it (its last answers acknowledged) while its role is still alive.
  auto session = std::make_unique<DdsSession>(dds, "", dds::ParticipantIdentity{"floor", role},
                                              hubs ? &*hubs : nullptr);
  double cpu_s = 0;
  auto end_session = [&] {
    cpu_s = process_cpu_s() - count.cpu_from;
    session->wait_for_acknowledgments(std::chrono::seconds(5));
    session.reset();
  };
  if (role == "env") {
    EnvRole env(*session, uavs, stepped, flow, count);
    wait_for_match([&] { return env.matched(); }, uavs + 2);
    env.run();
    end_session();
    return count.share(cpu_s, env.took_us(), env.timed_s());
  }
  if (role == "bs") {
    BsRole bs(*session, uavs, flow, count);
    wait_for_match([&] { return bs.matched(); }, uavs + 2);
    bs.start();
    const long experiences = flow.training ? uavs * (stepped - 1) : 0;
    wait_until([&] { return count.statuses == uavs * stepped && count.experiences == experiences; },
               count, role);
    end_session();
    return count.share(cpu_s);
  }
  UavRole uav(*session, id, uavs, flow, count);
  wait_for_match([&] { return uav.matched(); }, uavs + 2);
  wait_until([&] { return uav.acted() == stepped; }, count, role);
  end_session();
  return count.share(cpu_s);
}

SlotFloorResult combine_slot_floor(const std::vector<SlotFloorShare>& shares, int slots) {
  SlotFloorResult r;
  const SlotFloorShare* timed = nullptr;
  for (const SlotFloorShare& s : shares) {
    r += s;
    r.cpu_us_per_slot += s.cpu_s * 1e6 / slots;
    if (!s.took_us.empty()) timed = &s;
  }
  if (timed == nullptr || timed->took_us.size() != static_cast<std::size_t>(kWarmUp + slots)) {
    throw std::invalid_argument("slot-floor: no share holds the times of " +
                                std::to_string(kWarmUp + slots) + " slots");
  }
  std::vector<double> took_us(timed->took_us.begin() + kWarmUp, timed->took_us.end());
  const auto p = percentiles(took_us).value();
  r.slot_us_p50 = p.p50;
  r.slot_us_p99 = p.p99;
  r.slots = slots;
  r.slots_per_s = timed->timed_s > 0 ? slots / timed->timed_s : 0;
  return r;
}

}  // namespace skyweave
