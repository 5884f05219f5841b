#include "common/transport/dds/slot_floor.h"

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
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

struct Counters {
  std::atomic<long> observations{0}, observations_foreign{0}, statuses{0}, actions{0},
      formations{0};

  // Read once the sessions are gone (no listener thread writes any more); the env adds its slot
  // times.
  SlotFloorShare share(std::vector<double> took_us = {}, double timed_s = 0) const {
    SlotFloorShare s;
    s.took_us = std::move(took_us);
    s.timed_s = timed_s;
    s.observations = observations;
    s.observations_foreign = observations_foreign;
    s.statuses = statuses;
    s.actions = actions;
    s.formations = formations;
    return s;
  }
  long total() const {
    return observations + observations_foreign + statuses + actions + formations;
  }
};

// The env: writes each slot's samples, counts the slot's answers and starts the next slot.
class EnvRole {
 public:
  EnvRole(DdsSession& session, int uavs, long slots, Counters& count)
      : session_(session), uavs_(uavs), slots_(slots) {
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
    // The observations first, as the env writes them: they start the slot's critical path.
    for (int i = 0; i < uavs_; ++i) {
      msg::Observation o;
      o.run_id("floor");
      o.uav(static_cast<std::uint16_t>(i + 1));
      o.slot(slot);
      session_.write(observation_out_[static_cast<std::size_t>(i)], Message(o));
    }
  }

  DdsSession& session_;
  const int uavs_;
  const long slots_;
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
// of slot t reached the env), so a counter is enough.
class BsRole {
 public:
  BsRole(DdsSession& session, int uavs, Counters& count) : session_(session), uavs_(uavs) {
    formation_out_ = session.add_writer(Topic::kFormation, kPrefix + "formation");
    const Participant reader;
    status_in_ = session.add_reader(
        Topic::kStatus, kPrefix + "status",
        [this, &count](Message&& m) {
          ++count.statuses;
          std::lock_guard lock(mutex_);
          if (++statuses_of_slot_ < uavs_) return;
          statuses_of_slot_ = 0;
          msg::FormationUpdate f;
          f.run_id("floor");
          f.slot(std::get<msg::Status>(m).slot());
          session_.write(formation_out_, Message(f));
        },
        read_partition(reader, Topic::kStatus));
  }

  bool matched() const {
    return session_.matched_readers(formation_out_) == 1 &&
           session_.matched_writers(status_in_) == uavs_;
  }

 private:
  DdsSession& session_;
  const int uavs_;
  int formation_out_ = -1, status_in_ = -1;
  std::mutex mutex_;
  int statuses_of_slot_ = 0;
};

// UAV `id`: answers its observation with a status and an action.
class UavRole {
 public:
  UavRole(DdsSession& session, int id, Counters& count) : session_(session) {
    status_out_ =
        session.add_writer(Topic::kStatus, kPrefix + "status", write_partition_of_uav(id));
    action_out_ =
        session.add_writer(Topic::kAction, kPrefix + "action", write_partition_of_uav(id));
    observation_in_ = session.add_reader(
        Topic::kObservation, kPrefix + "observation",
        [this, &count, id](Message&& m) {
          const auto& o = std::get<msg::Observation>(m);
          if (o.uav() != id) {
            ++count.observations_foreign;
            return;
          }
          ++count.observations;
          msg::Status s;
          s.run_id("floor");
          s.uav(static_cast<std::uint16_t>(id));
          s.slot(o.slot());
          session_.write(status_out_, Message(s));
          msg::UavAction a;
          a.run_id("floor");
          a.uav(static_cast<std::uint16_t>(id));
          a.slot(o.slot());
          session_.write(action_out_, Message(a));
        },
        uav_name(id));
  }

  bool matched() const {
    return session_.matched_readers(status_out_) == 1 &&
           session_.matched_readers(action_out_) == 1 &&
           session_.matched_writers(observation_in_) == 1;
  }

 private:
  DdsSession& session_;
  int status_out_ = -1, action_out_ = -1, observation_in_ = -1;
};

void check_sizes(int uavs, int slots) {
  if (uavs < 1) throw std::invalid_argument("slot-floor: uavs must be >= 1");
  if (slots < 1) throw std::invalid_argument("slot-floor: slots must be >= 1");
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

SlotFloorResult measure_slot_floor(const DdsConfig& given, int uavs, int slots) {
  check_sizes(uavs, slots);
  // The floor's writers heartbeat as a swarm of `uavs` UAVs does.
  const DdsConfig dds = given.of_swarm(uavs);
  const dds::ScopedIntraprocessOff intraprocess_off;
  Counters count;  // outlives the sessions, whose listener threads write it
  std::vector<double> took_us;
  double timed_s = 0;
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
    EnvRole env_role(env, uavs, kWarmUp + slots, count);
    BsRole bs_role(*sessions[1], uavs, count);
    std::vector<std::unique_ptr<UavRole>> uav_roles;
    for (int i = 1; i <= uavs; ++i) {
      uav_roles.push_back(
          std::make_unique<UavRole>(*sessions[static_cast<std::size_t>(i + 1)], i, count));
    }
    wait_for_match(
        [&] {
          bool ok = env_role.matched() && bs_role.matched();
          for (const auto& u : uav_roles) ok = ok && u->matched();
          return ok;
        },
        uavs + 2);
    env_role.run();
    // The last slot's answers are in; what the env wrote is acknowledged before closing.
    env.wait_for_acknowledgments(std::chrono::seconds(5));
    sessions.clear();
    took_us = env_role.took_us();
    timed_s = env_role.timed_s();
  }
  return combine_slot_floor({count.share(std::move(took_us), timed_s)}, slots);
}

SlotFloorShare run_slot_floor_role(const DdsConfig& given, const std::string& role, int uavs,
                                   int slots) {
  check_sizes(uavs, slots);
  // The floor's writers heartbeat as a swarm of `uavs` UAVs does.
  const DdsConfig dds = given.of_swarm(uavs);
  const int id = uav_id_of(role, uavs);
  if (role != "env" && role != "bs" && id == 0) {
    throw std::invalid_argument("slot-floor: no role '" + role + "' (env, bs or uav 1.." +
                                std::to_string(uavs) + ")");
  }
  const dds::ScopedIntraprocessOff intraprocess_off;
  Counters count;  // outlives the session, whose listener threads write it
  const long stepped = kWarmUp + slots;
  // dds.discovery hubs as in a swarm: participant ids and peers from the swarm's topology, whose
  // env, BS and UAVs exchange the floor's topics (its launcher is absent here).
  std::optional<dds::HubPeers> hubs;
  if (dds.discovery == "hubs") {
    const std::vector<Participant> topology = swarm_topology(uavs, {false, false, false});
    hubs = dds::HubPeers{participant_index(topology, role), discovery_peers(topology, role)};
  }
  // The session goes before the role whose handlers its listener threads call: each branch ends
  // it (its last answers acknowledged) while its role is still alive.
  auto session = std::make_unique<DdsSession>(dds, "", dds::ParticipantIdentity{"floor", role},
                                              hubs ? &*hubs : nullptr);
  auto end_session = [&] {
    session->wait_for_acknowledgments(std::chrono::seconds(5));
    session.reset();
  };
  if (role == "env") {
    EnvRole env(*session, uavs, stepped, count);
    wait_for_match([&] { return env.matched(); }, uavs + 2);
    env.run();
    end_session();
    return count.share(env.took_us(), env.timed_s());
  }
  if (role == "bs") {
    BsRole bs(*session, uavs, count);
    wait_for_match([&] { return bs.matched(); }, uavs + 2);
    wait_until([&] { return count.statuses == uavs * stepped; }, count, role);
    end_session();
    return count.share();
  }
  UavRole uav(*session, id, count);
  wait_for_match([&] { return uav.matched(); }, uavs + 2);
  wait_until([&] { return count.observations == stepped; }, count, role);
  end_session();
  return count.share();
}

SlotFloorResult combine_slot_floor(const std::vector<SlotFloorShare>& shares, int slots) {
  SlotFloorResult r;
  const SlotFloorShare* timed = nullptr;
  for (const SlotFloorShare& s : shares) {
    r.observations += s.observations;
    r.observations_foreign += s.observations_foreign;
    r.statuses += s.statuses;
    r.actions += s.actions;
    r.formations += s.formations;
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
