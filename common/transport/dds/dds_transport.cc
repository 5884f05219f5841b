#include "common/transport/dds/dds_transport.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <deque>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "common/io/summary.h"
#include "common/transport/dds/dds_session.h"
#include "common/transport/dds/delayed_writer.h"
#include "common/transport/dds/dispatcher.h"
#include "common/transport/dds/outlets.h"
#include "common/transport/dds/static_discovery.h"
#include "common/transport/discovery_patience.h"
#include "common/transport/static_endpoints.h"

namespace skyweave {

namespace {

using dds::DdsSession;
using dds::Dispatcher;
using dds::Outlets;
constexpr auto kFlushTimeout = std::chrono::seconds(5);
constexpr auto kMatchPoll = std::chrono::milliseconds(10);
// While waiting for everyone to be ready a process wakes on each sample and each endpoint that
// matched (DdsSession::on_match_change), and besides only this often, for the watchdog and the
// discovery timeout: with hundreds of processes waiting, polling every 10 ms cost a quarter of
// the start-up's CPU (N = 256 on 2 cores: 53.7 s of CPU in a 27 s start-up, 40.4 s polling every
// 100 ms). Acknowledgments have no listener: with extra readers the wait still polls at 10 ms.
constexpr auto kReadyCheck = std::chrono::milliseconds(200);
constexpr auto kWatchdogPeriod = std::chrono::milliseconds(100);

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

// CLOCK_REALTIME: comparable between processes (port.h); waits use the steady clock.
TimeNs realtime_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::chrono::nanoseconds to_duration(double seconds) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(seconds));
}

// The ready protocol needs skyweave/ready both ways for everyone, whatever the topology says.
std::vector<Participant> with_ready(std::vector<Participant> all) {
  for (auto& p : all) {
    p.publishes |= topic_bit(Topic::kReady);
    p.subscribes |= topic_bit(Topic::kReady);
  }
  return all;
}

void validate(const DdsOptions& o) {
  // The IDL bounds (Ready: string<64> run_id, string<32> source): longer ones would not serialize.
  if (o.run_id.empty() || o.run_id.size() > 64) {
    throw std::invalid_argument("dds: run_id '" + o.run_id + "' must have 1 to 64 characters");
  }
  if (o.self.empty() || o.self.size() > 32) {
    throw std::invalid_argument("dds: participant name '" + o.self +
                                "' must have 1 to 32 characters");
  }
  if (std::none_of(o.topology.begin(), o.topology.end(),
                   [&](const Participant& p) { return p.name == o.self; })) {
    throw std::invalid_argument("dds: '" + o.self + "' is not a participant of the topology");
  }
  dds::check_endpoint_discovery(o.dds);
  if (!(o.stall_s > 0) || !(o.discovery_timeout_s > 0)) {
    throw std::invalid_argument("dds: stall_s and discovery_timeout_s must be > 0");
  }
}

class DdsPort : public Port {
 public:
  DdsPort(DdsSession& session, const Outlets& outlets, DelayedWriter& delayed,
          TransportStats& stats, const std::string& self, const WriterBinding& binding)
      : session_(session),
        outlets_(outlets),
        delayed_(delayed),
        stats_(stats),
        self_(self),
        binding_(binding) {}

  void publish(const Message& m, const PublishOptions& options) override {
    const Topic t = topic_of(m);
    if (!outlets_.publishes(t)) {
      throw std::logic_error("dds: " + self_ + " publishes " + topic_name(t) +
                             ", which the topology does not give it");
    }
    // Counted when handed over: delayed samples are written later, never dropped on success.
    stats_[t].messages_written += 1;
    stats_[t].bytes_written += session_.serialized_size(m);
    if (options.delay_ms > 0) {
      delayed_.schedule(SteadyClock::now() + to_duration(options.delay_ms / 1000.0), m);
    } else {
      outlets_.write(m);
    }
  }

  TimeNs now() const override { return realtime_ns(); }

  Traffic traffic() const override {
    Traffic t;
    if (cpu_at_live_us_) t.stepping_cpu_us = process_cpu_us() - *cpu_at_live_us_;
    const auto foreign = binding_.foreign();
    for (int k = 0; k < kTopicCount; ++k) {
      t.topics[k].foreign_samples = foreign[k];
      const auto topic = static_cast<Topic>(k);
      // Ready samples wait for discovery; their latency says nothing about the run's hops.
      if (topic != Topic::kReady) t[topic].hop_latency_us = session_.hop_latency_us(topic);
      t[topic].messages_written = stats_[topic].messages_written;
      t[topic].bytes_written = stats_[topic].bytes_written;
      t[topic].messages_received = stats_[topic].messages_received.load();
      t[topic].bytes_received = stats_[topic].bytes_received.load();
    }
    return t;
  }

  // The run starts: CPU from here on is the run's (summary.json cpu_us_per_slot).
  void mark_live() { cpu_at_live_us_ = process_cpu_us(); }

 private:
  DdsSession& session_;
  const Outlets& outlets_;
  DelayedWriter& delayed_;
  TransportStats& stats_;
  const std::string& self_;
  const WriterBinding& binding_;
  std::optional<std::uint64_t> cpu_at_live_us_;
};

// dds.discovery hubs: this process's id and peers from the run's topology (the same in every
// process of the run).
std::optional<dds::HubPeers> hub_peers(const std::vector<Participant>& topology,
                                       const DdsOptions& o, int rejoin_id) {
  if (o.dds.discovery != "hubs") return std::nullopt;
  return dds::HubPeers{rejoin_id >= 0 ? rejoin_id : participant_index(topology, o.self),
                       discovery_peers(topology, o.self)};
}

// dds.endpoint_discovery static: this process's endpoints and its peers' from the run's topology
// (the same in every process of the run).
std::optional<StaticPeers> told_of(const std::vector<Participant>& topology, const DdsOptions& o) {
  if (o.dds.endpoint_discovery != "static") return std::nullopt;
  return static_peers(topology, o.self);
}

// A rejoining process's participant id: the first free one beyond the topology's (the ids a
// recorder takes too; the port check keeps them apart).
int rejoin_participant_id(const std::vector<Participant>& topology, const DdsOptions& o) {
  if (!o.rejoin) return -1;
  return dds::free_participant_id(o.dds.domain, static_cast<int>(topology.size()));
}

std::vector<std::string> names_of(const std::vector<Participant>& topology) {
  std::vector<std::string> names;
  for (const Participant& p : topology) names.push_back(p.name);
  return names;
}

// Counts a listener's sample while it is being handed on.
struct InFlight {
  explicit InFlight(std::atomic<int>& count) : count(count) { ++count; }
  ~InFlight() { --count; }
  InFlight(const InFlight&) = delete;
  InFlight& operator=(const InFlight&) = delete;
  std::atomic<int>& count;
};

// One process's run: endpoints, ready protocol, the role's loop, flush.
class Runner {
 public:
  Runner(Role& role, const DdsOptions& options, TransportStats& stats)
      : role_(role),
        options_(options),
        stats_(stats),
        topology_(with_ready(options.topology)),
        dispatcher_(role_, port_, stats_),  // port_ is used only once the role runs
        rejoin_id_(rejoin_participant_id(topology_, options)),
        hubs_(hub_peers(topology_, options, rejoin_id_)),
        told_(told_of(topology_, options)),
        session_(options.dds, options.profile_file,
                 {options.run_id, options.self, rejoin_id_, options.rejoin},
                 hubs_ ? &*hubs_ : nullptr, told_ ? &*told_ : nullptr),
        binding_(options.run_id, names_of(topology_), options.self, session_.own_key()),
        outlets_(session_, topology_, options_.self),
        delayed_([this](const Message& m) { outlets_.write(m); }),
        port_(session_, outlets_, delayed_, stats_, options_.self, binding_) {
    readers_.fill(-1);
    session_.on_match_change([this] { dispatcher_.wake(); });
    for (int k = 0; k < kTopicCount; ++k) {
      const auto t = static_cast<Topic>(k);
      if (me().subscribes & topic_bit(t)) {
        readers_[k] = session_.add_reader(
            t, topic_name(t),
            DdsSession::SampleFromHandler([this](Message&& m, const ParticipantKey& writer) {
              const InFlight in_flight(delivering_);
              if (gate_shut_.load()) return;
              if (binding_.admit(m, writer, [&] { return session_.claim_of(writer); })) {
                TopicTraffic& received = stats_[topic_of(m)];
                received.messages_received.fetch_add(1, std::memory_order_relaxed);
                received.bytes_received.fetch_add(session_.serialized_size(m),
                                                  std::memory_order_relaxed);
                dispatcher_.deliver(std::move(m));
              }
            }),
            read_partition(topology_, me(), t));
      }
    }
  }

  ~Runner() {
    // Waits for the samples being delivered; later ones stop at the gate.
    gate_shut_.store(true);
    while (delivering_.load() > 0) std::this_thread::sleep_for(std::chrono::microseconds(100));
    role_.set_wake({});
    session_.on_match_change({});
    dispatcher_.close();
    const auto foreign = binding_.foreign();
    for (int k = 0; k < kTopicCount; ++k) stats_.topics[k].foreign_samples = foreign[k];
  }

  void run() {
    role_.set_wake([this] { dispatcher_.wake(); });
    wait_until_everyone_ready();
    dispatcher_.locked([&] {
      role_.start(port_);
      for (auto& m : backlog_) {
        if (role_.finished()) break;
        role_.on_message(m, port_);
      }
    });
    backlog_.clear();
    port_.mark_live();
    dispatcher_.go_live();
    const auto stall = to_duration(options_.stall_s);
    auto last_deadline = SteadyClock::now();
    while (!dispatcher_.finished()) {
      delayed_.rethrow_error();
      const std::optional<TimeNs> deadline =
          dispatcher_.locked([&] { return role_.next_deadline(); });
      const TimeNs now_ns = realtime_ns();
      if (deadline && now_ns >= *deadline) {
        dispatcher_.locked([&] { role_.on_deadline(now_ns, port_); });
        last_deadline = SteadyClock::now();
        continue;
      }
      auto stall_at = [&] { return std::max(dispatcher_.last_message(), last_deadline) + stall; };
      const auto wake =
          deadline ? SteadyClock::now() + std::chrono::nanoseconds(*deadline - now_ns) : stall_at();
      check_watchdog();
      const bool handled = dispatcher_.handle_next(
          options_.watchdog ? std::min(wake, SteadyClock::now() + kWatchdogPeriod) : wake);
      if (!handled && !deadline && SteadyClock::now() >= stall_at()) {
        const std::string waiting = dispatcher_.locked([&] { return role_.waiting_for(); });
        throw std::runtime_error("stall: no message for " + seconds_text(options_.stall_s) +
                                 " s; " + options_.self + " is waiting for " + waiting);
      }
    }
    delayed_.drain();
    delayed_.rethrow_error();
    // The last slot/metrics samples must reach their readers before the participant goes away.
    session_.wait_for_acknowledgments(kFlushTimeout);
  }

 private:
  const Participant& me() const {
    return *std::find_if(topology_.begin(), topology_.end(),
                         [&](const Participant& p) { return p.name == options_.self; });
  }

  void check_watchdog() const {
    if (!options_.watchdog) return;
    if (auto failure = options_.watchdog()) throw std::runtime_error(*failure);
  }

  bool endpoints_matched(std::string* missing) const {
    bool all = true;
    for (int k = 0; k < kTopicCount; ++k) {
      const auto t = static_cast<Topic>(k);
      auto check = [&](int have, int want, const char* what) {
        if (have >= want) return;
        all = false;
        if (missing) {
          *missing += std::string(missing->empty() ? "" : ", ") + topic_name(t) + " has " +
                      std::to_string(have) + " of " + std::to_string(want) + " " + what;
        }
      };
      // A participant's own writer and reader of one topic match each other (ready, proposal)
      // when they share a partition: the matched counts include that one, the topology's
      // expectations do not.
      const std::string mine =
          readers_[k] >= 0 ? read_partition(topology_, me(), t) : std::string();
      // Readers are told apart by their participant's user data: a recorder (or a rogue) must
      // not stand in for a process of the run that has not matched yet.
      int own = 0;
      for (const auto& o : outlets_.of(t)) {
        const int self_match =
            readers_[k] >= 0 && partitions_match(o.route.partition, mine) ? 1 : 0;
        own = std::max(own, self_match);
        const auto matched = session_.matched_readers_by_run(o.writer, options_.run_id);
        check(matched.run - self_match, o.route.readers, "readers");
        // dds.extra_readers: every writer, the ready protocol's too, must reach the recorders.
        check(matched.extra, options_.dds.extra_readers, "extra readers");
      }
      if (readers_[k] >= 0) {
        check(session_.matched_writers(readers_[k]) - own,
              expected_writers(topology_, options_.self, t), "writers");
      }
    }
    return all;
  }

  void wait_until_everyone_ready() {
    // With a hub (topology.h ready_hub) a process waits for the hub's Ready alone, and the hub
    // announces itself only once it heard everyone: its Ready means every process is matched.
    const std::string hub = ready_hub(topology_);
    const bool am_hub = !hub.empty() && hub == options_.self;
    std::set<std::string> waiting;
    for (const auto& p : topology_) {
      if (p.name == options_.self) continue;
      if (hub.empty() || am_hub || p.name == hub) waiting.insert(p.name);
    }
    bool self_ready = false;
    const std::size_t everyone = waiting.size();
    auto progress = [&] {
      return matched_endpoints() + static_cast<long>(everyone - waiting.size());
    };
    DiscoveryPatience patience(options_.discovery_timeout_s, topology_.size(), SteadyClock::now(),
                               progress());
    auto stuck = [&] {
      const auto now = SteadyClock::now();
      if (!patience.due(now)) return false;
      // In touch with the hub: the hub sees everyone's progress and gives up for the run (the
      // launcher then stops every process; a collector started by hand goes away, which
      // unmatches this one).
      if (!hub.empty() && !am_hub && in_touch_with_hub()) {
        patience.restart(now, progress());
        return false;
      }
      return patience.exhausted(now, progress());
    };
    if (options_.join_running) {
      while (!endpoints_matched(nullptr)) {
        check_watchdog();
        if (stuck()) {
          std::string unmatched;
          endpoints_matched(&unmatched);
          throw std::runtime_error("discovery: after " + seconds_text(patience.window_s()) +
                                   " s without progress joining the run, " + options_.self +
                                   " unmatched: " + unmatched);
        }
        std::this_thread::sleep_for(kMatchPoll);
      }
      return;
    }
    while (!self_ready || !waiting.empty() || !ready_acknowledged(self_ready)) {
      if (!self_ready && (!am_hub || waiting.empty()) && endpoints_matched(nullptr)) {
        msg::Ready ready;
        ready.run_id(options_.run_id);
        ready.source(options_.self);
        port_.publish(Message(std::in_place_type<msg::Ready>, std::move(ready)), {});
        self_ready = true;
      }
      check_watchdog();
      const auto check = options_.dds.extra_readers > 0 ? kMatchPoll : kReadyCheck;
      if (auto m = dispatcher_.pop_until(SteadyClock::now() + check)) {
        stats_[topic_of(*m)].samples_taken += 1;
        if (const auto* ready = std::get_if<msg::Ready>(&*m)) {
          // Another run's Ready (same domain by mistake) must not start this one.
          if (ready->run_id().to_string() == options_.run_id) {
            waiting.erase(ready->source().to_string());
          }
        } else {
          backlog_.push_back(std::move(*m));
        }
      }
      if ((!self_ready || !waiting.empty() || !ready_acknowledged(self_ready)) && stuck()) {
        throw std::runtime_error(discovery_error(waiting, self_ready, patience.window_s()));
      }
    }
  }

  // With dds.extra_readers, whether every reader of this process's Ready (the launcher's and the
  // extra readers') acknowledged it. A matched reader may not know the writer yet (discovery is
  // two one-way announcements): Cyclone DDS, say, drops samples of a writer it has not discovered
  // and, for a volatile reader, everything before the first heartbeat it sees. Each participant
  // announces its writers in the order it creates them, the ready writer last (the last topic),
  // so a reader that acknowledged the Ready sample has discovered every writer of this process,
  // and the role, started only then, writes nothing it would drop.
  bool ready_acknowledged(bool self_ready) const {
    if (options_.dds.extra_readers == 0) return true;
    if (!self_ready) return false;
    for (const auto& o : outlets_.of(Topic::kReady)) {
      if (!session_.acknowledged(o.writer)) return false;
    }
    return true;
  }

  // Whether this process's skyweave/ready writer and reader have matched the hub's (topology.h
  // ready_hub): the one peer whose Ready it waits for.
  bool in_touch_with_hub() const {
    const int k = static_cast<int>(Topic::kReady);
    if (readers_[k] < 0 || session_.matched_writers(readers_[k]) <
                               expected_writers(topology_, options_.self, Topic::kReady)) {
      return false;
    }
    for (const auto& o : outlets_.of(Topic::kReady)) {
      if (session_.matched_readers_by_run(o.writer, options_.run_id).run < o.route.readers)
        return false;
    }
    return true;
  }

  // How many of this process's endpoints are matched to how many peers, summed: it grows as
  // discovery advances.
  long matched_endpoints() const {
    long matched = 0;
    for (int k = 0; k < kTopicCount; ++k) {
      for (const auto& o : outlets_.of(static_cast<Topic>(k))) {
        const auto readers = session_.matched_readers_by_run(o.writer, options_.run_id);
        matched += readers.run + readers.extra;
      }
      if (readers_[k] >= 0) matched += session_.matched_writers(readers_[k]);
    }
    return matched;
  }

  std::string discovery_error(const std::set<std::string>& waiting, bool self_ready,
                              double window_s) const {
    std::string names;
    for (const auto& p : topology_) {  // topology order, not alphabetical: "uav 2" before "uav 10"
      if (waiting.count(p.name)) names += (names.empty() ? "" : ", ") + p.name;
    }
    std::string unmatched;
    endpoints_matched(&unmatched);
    std::string text = "discovery: after " + seconds_text(window_s) +
                       " s without progress, still waiting for " +
                       (names.empty() ? "no Ready" : names);
    if (!unmatched.empty()) text += "; " + options_.self + " unmatched: " + unmatched;
    if (self_ready && !ready_acknowledged(self_ready)) {
      text += "; the Ready of " + options_.self + " is not acknowledged by all its " +
              std::to_string(options_.dds.extra_readers) + " extra reader(s)";
    }
    return text;
  }

  Role& role_;
  const DdsOptions& options_;
  TransportStats& stats_;
  std::vector<Participant> topology_;
  // Declaration order is destruction order reversed: the timer thread stops before the session
  // is deleted, and the session (whose listeners deliver to the dispatcher) before the
  // dispatcher; ~Runner closes the dispatcher before the port goes.
  Dispatcher dispatcher_;
  // The listeners' way into the binding and the dispatcher, shut by ~Runner before the members
  // after the session go (a listener may deliver until the session deletes its readers). A
  // count, not a lock: a role's write to its own reader enters the handler again on its thread.
  std::atomic<int> delivering_{0};
  std::atomic<bool> gate_shut_{false};
  std::array<int, kTopicCount> readers_{};
  int rejoin_id_;                      // -1: the participant id Fast DDS or the hubs pick
  std::optional<dds::HubPeers> hubs_;  // dds.discovery hubs
  std::optional<StaticPeers> told_;    // dds.endpoint_discovery static
  DdsSession session_;
  WriterBinding binding_;  // who may write what; foreign samples stop here
  Outlets outlets_;
  DelayedWriter delayed_;
  DdsPort port_;
  std::deque<Message> backlog_;
};

}  // namespace

void run_role_over_dds(Role& role, const DdsOptions& options, TransportStats* stats) {
  validate(options);
  TransportStats local;
  Runner runner(role, options, stats ? *stats : local);
  runner.run();
}

}  // namespace skyweave
