#include "common/transport/dds/slot_floor.h"

#include <atomic>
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
#include "common/transport/dds/intraprocess.h"
#include "common/transport/topology.h"

namespace skyweave {

namespace {

using dds::DdsSession;
using Clock = std::chrono::steady_clock;
constexpr int kWarmUp = 10;
constexpr auto kMatchTimeout = std::chrono::seconds(60);
constexpr auto kSlotTimeout = std::chrono::seconds(5);
const std::string kPrefix = "skyweave/bench/floor/";

struct Counters {
  std::atomic<long> observations{0}, observations_foreign{0}, slot_starts{0}, statuses{0},
      actions{0}, formations{0};
};

// The env's side: counts the answers of the slot in progress and starts the next one.
class EnvSide {
 public:
  EnvSide(DdsSession& session, int uavs, long slots)
      : session_(session), uavs_(uavs), slots_(slots) {
    slot_out_ = session.add_writer(Topic::kSlot, kPrefix + "slot");
    for (int i = 1; i <= uavs; ++i) {
      observation_out_.push_back(
          session.add_writer(Topic::kObservation, kPrefix + "observation", uav_name(i)));
    }
  }

  int slot_writer() const { return slot_out_; }
  const std::vector<int>& observation_writers() const { return observation_out_; }

  void begin() { begin_slot(0); }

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

  // Waits for the last slot; throws if a slot takes longer than kSlotTimeout.
  void wait() {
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
  Clock::time_point started_of_timed() const { return timed_from_; }
  Clock::time_point finished_at() const { return finished_at_; }

 private:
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
    msg::SlotStart s;
    s.run_id("floor");
    s.slot(slot);
    session_.write(slot_out_, Message(s));
  }

  DdsSession& session_;
  const int uavs_;
  const std::uint32_t slots_;
  int slot_out_ = -1;
  std::vector<int> observation_out_;
  mutable std::mutex mutex_;
  std::condition_variable done_;
  std::uint32_t current_ = 0;
  int actions_ = 0, formation_ = 0;
  Clock::time_point started_, timed_from_, finished_at_;
  std::vector<double> took_us_;
};

}  // namespace

SlotFloorResult measure_slot_floor(const DdsConfig& dds, int uavs, int slots) {
  if (uavs < 1) throw std::invalid_argument("slot-floor: uavs must be >= 1");
  if (slots < 1) throw std::invalid_argument("slot-floor: slots must be >= 1");
  const dds::ScopedIntraprocessOff intraprocess_off;
  Counters count;  // outlives the sessions, whose listener threads write it
  std::vector<double> took_us;
  double timed_s = 0;
  {
    DdsSession env(dds, "", {"floor", "env"});
    DdsSession bs(dds, "", {"floor", "bs"});
    std::vector<std::unique_ptr<DdsSession>> uav;
    for (int i = 1; i <= uavs; ++i) {
      uav.push_back(
          std::make_unique<DdsSession>(dds, "", dds::ParticipantIdentity{"floor", uav_name(i)}));
    }
    EnvSide env_side(env, uavs, kWarmUp + slots);
    // What UAVs write comes from a partition per UAV, read with one pattern (topology.h).
    const Participant reader;
    const int action_in = env.add_reader(
        Topic::kAction, kPrefix + "action",
        [&](Message&& m) {
          ++count.actions;
          env_side.answer(std::get<msg::UavAction>(m).slot(), false);
        },
        read_partition(reader, Topic::kAction));
    const int formation_in =
        env.add_reader(Topic::kFormation, kPrefix + "formation", [&](Message&& m) {
          ++count.formations;
          env_side.answer(std::get<msg::FormationUpdate>(m).slot(), true);
        });

    // The BS: the N-th status of a slot is the last (a UAV sends slot t+1's only after the
    // formation of slot t reached the env), so a counter is enough.
    const int formation_out = bs.add_writer(Topic::kFormation, kPrefix + "formation");
    std::mutex bs_mutex;
    int statuses_of_slot = 0;
    const int status_in = bs.add_reader(
        Topic::kStatus, kPrefix + "status",
        [&](Message&& m) {
          ++count.statuses;
          std::lock_guard lock(bs_mutex);
          if (++statuses_of_slot < uavs) return;
          statuses_of_slot = 0;
          msg::FormationUpdate f;
          f.run_id("floor");
          f.slot(std::get<msg::Status>(m).slot());
          bs.write(formation_out, Message(f));
        },
        read_partition(reader, Topic::kStatus));
    const int bs_slot_in =
        bs.add_reader(Topic::kSlot, kPrefix + "slot", [&](Message&&) { ++count.slot_starts; });

    struct UavEnds {
      int status_out, action_out, observation_in, slot_in;
    };
    std::vector<UavEnds> ends;
    for (int i = 1; i <= uavs; ++i) {
      DdsSession& u = *uav[static_cast<std::size_t>(i - 1)];
      UavEnds e{u.add_writer(Topic::kStatus, kPrefix + "status", write_partition_of_uav(i)),
                u.add_writer(Topic::kAction, kPrefix + "action", write_partition_of_uav(i)), -1,
                -1};
      e.observation_in = u.add_reader(
          Topic::kObservation, kPrefix + "observation",
          [&u, &count, e, i](Message&& m) {
            const auto& o = std::get<msg::Observation>(m);
            if (o.uav() != i) {
              ++count.observations_foreign;
              return;
            }
            ++count.observations;
            msg::Status s;
            s.run_id("floor");
            s.uav(static_cast<std::uint16_t>(i));
            s.slot(o.slot());
            u.write(e.status_out, Message(s));
            msg::UavAction a;
            a.run_id("floor");
            a.uav(static_cast<std::uint16_t>(i));
            a.slot(o.slot());
            u.write(e.action_out, Message(a));
          },
          uav_name(i));
      e.slot_in =
          u.add_reader(Topic::kSlot, kPrefix + "slot", [&](Message&&) { ++count.slot_starts; });
      ends.push_back(e);
    }

    // Fast DDS drops what a writer sends before a volatile reader matched: start once all did.
    auto all_matched = [&] {
      bool ok = env.matched_readers(env_side.slot_writer()) == uavs + 1 &&
                env.matched_writers(action_in) == uavs && env.matched_writers(formation_in) == 1 &&
                bs.matched_readers(formation_out) == 1 && bs.matched_writers(status_in) == uavs &&
                bs.matched_writers(bs_slot_in) == 1;
      for (int i = 0; i < uavs && ok; ++i) {
        const auto k = static_cast<std::size_t>(i);
        DdsSession& u = *uav[k];
        ok = env.matched_readers(env_side.observation_writers()[k]) == 1 &&
             u.matched_readers(ends[k].status_out) == 1 &&
             u.matched_readers(ends[k].action_out) == 1 &&
             u.matched_writers(ends[k].observation_in) == 1 &&
             u.matched_writers(ends[k].slot_in) == 1;
      }
      return ok;
    };
    const auto give_up = Clock::now() + kMatchTimeout;
    while (!all_matched()) {
      if (Clock::now() > give_up) {
        throw std::runtime_error("slot-floor: the " + std::to_string(uavs + 2) +
                                 " participants did not match within 60 s");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }

    env_side.begin();
    env_side.wait();
    // The last slot's slot starts may still be on their way: count them before closing.
    env.wait_for_acknowledgments(std::chrono::seconds(5));
    took_us = env_side.took_us();
    timed_s =
        std::chrono::duration<double>(env_side.finished_at() - env_side.started_of_timed()).count();
  }

  took_us.erase(took_us.begin(), took_us.begin() + kWarmUp);
  const auto p = percentiles(took_us).value();
  SlotFloorResult r;
  r.slot_us_p50 = p.p50;
  r.slot_us_p99 = p.p99;
  r.slots = slots;
  r.slots_per_s = timed_s > 0 ? slots / timed_s : 0;
  r.observations = count.observations;
  r.observations_foreign = count.observations_foreign;
  r.slot_starts = count.slot_starts;
  r.statuses = count.statuses;
  r.actions = count.actions;
  r.formations = count.formations;
  return r;
}

}  // namespace skyweave
