// run_role_over_dds over real Fast DDS on loopback: two tiny roles, each in a thread with its own
// participant, on a two-participant topology (env: slot -> uav 1: action).
#include "common/transport/dds/dds_transport.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/transport/dds/dds_session.h"
#include "common/transport/dds/delay_queue.h"
#include "common/transport/dds/hub_discovery.h"
#include "common/transport/dds/intraprocess.h"
#include "common/transport/dds/outlets.h"
#include "common/transport/dds/pingpong.h"
#include "common/transport/dds/slot_floor.h"
#include "tests/transport/slot_floor_flow.h"

namespace skyweave {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<Participant> two_participants() {
  const TopicSet ready = topic_bit(Topic::kReady);
  return {{"env", topic_bit(Topic::kSlot) | ready, topic_bit(Topic::kAction) | ready},
          {"uav 1", topic_bit(Topic::kAction) | ready, topic_bit(Topic::kSlot) | ready, 1}};
}

// Parallel test processes (ctest -j) get different domains, and each test its own run id.
DdsOptions options_for(const std::string& self, const std::string& transport, int test) {
  DdsOptions o;
  o.run_id = "test-" + std::to_string(getpid()) + "-" + std::to_string(test);
  o.self = self;
  o.topology = two_participants();
  o.dds.domain = 100 + getpid() % 100;
  o.dds.transport = transport;
  o.stall_s = 10;
  o.discovery_timeout_s = 20;
  return o;
}

// Publishes SlotStart 0..slots-1, each after the UAV's action for the previous one.
class EnvRole : public Role {
 public:
  EnvRole(std::string run_id, int slots, double delay_ms)
      : run_id_(std::move(run_id)), slots_(slots), delay_ms_(delay_ms) {}
  std::string name() const override { return "env"; }
  TopicSet subscriptions() const override { return topic_bit(Topic::kAction); }
  void start(Port& out) override { send(0, out); }
  void on_message(const Message& m, Port& out) override {
    const auto& action = std::get<msg::UavAction>(m);
    if (action.run_id().to_string() != run_id_) return;
    replies.push_back(static_cast<int>(action.slot()));
    rtt_ms.push_back(static_cast<double>(out.now() - sent_ns_) / 1e6);
    last_reply = Clock::now();
    if (static_cast<int>(action.slot()) + 1 < slots_)
      send(static_cast<int>(action.slot()) + 1, out);
    if (finished()) traffic = out.traffic();
  }
  bool finished() const override { return static_cast<int>(replies.size()) == slots_; }
  std::string waiting_for() const override {
    return "the action of uav 1 for slot " + std::to_string(replies.size());
  }

  std::vector<int> replies;
  std::vector<double> rtt_ms;
  Clock::time_point last_reply = Clock::now();
  Traffic traffic;  // what the port reported when the role finished

 private:
  void send(int slot, Port& out) {
    msg::SlotStart s;
    s.run_id(run_id_);
    s.slot(static_cast<std::uint32_t>(slot));
    sent_ns_ = out.now();
    s.sent_ns(static_cast<std::uint64_t>(sent_ns_));
    out.publish(Message(s), PublishOptions{delay_ms_});
  }
  std::string run_id_;
  int slots_;
  double delay_ms_;
  TimeNs sent_ns_ = 0;
};

// Answers slots 0..answer-1; finishes after answering the last of `slots`, or silently on
// receiving slot `answer` (the peer that "stops answering").
class UavRole : public Role {
 public:
  UavRole(std::string run_id, int slots, int answer)
      : run_id_(std::move(run_id)), slots_(slots), answer_(answer) {}
  std::string name() const override { return "uav 1"; }
  TopicSet subscriptions() const override { return topic_bit(Topic::kSlot); }
  void start(Port&) override {}
  void on_message(const Message& m, Port& out) override {
    const auto& slot = std::get<msg::SlotStart>(m);
    const int t = static_cast<int>(slot.slot());
    if (t >= answer_) {
      done_ = true;
      return;
    }
    msg::UavAction a;
    a.run_id(slot.run_id());
    a.slot(slot.slot());
    a.uav(1);
    out.publish(Message(a));
    done_ = t + 1 == slots_;
  }
  bool finished() const override { return done_; }

 private:
  std::string run_id_;
  int slots_;
  int answer_;
  bool done_ = false;
};

// Runs a role in a thread; join() rethrows what it threw.
class RoleThread {
 public:
  RoleThread(Role& role, DdsOptions options, TransportStats* stats)
      : options_(std::move(options)), thread_([this, &role, stats] {
          try {
            run_role_over_dds(role, options_, stats);
          } catch (...) {
            error_ = std::current_exception();
          }
        }) {}
  ~RoleThread() {
    if (thread_.joinable()) thread_.join();
  }
  void join() {
    thread_.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  DdsOptions options_;
  std::exception_ptr error_;
  std::thread thread_;
};

// `adjust` changes both processes' options alike.
void exchange(const std::string& transport, int test,
              const std::function<void(DdsOptions&)>& adjust = {}) {
  auto env_options = options_for("env", transport, test);
  auto uav_options = options_for("uav 1", transport, test);
  if (adjust) {
    adjust(env_options);
    adjust(uav_options);
  }
  EnvRole env(env_options.run_id, 100, 0);
  UavRole uav(env_options.run_id, 100, 100);
  TransportStats env_stats, uav_stats;
  RoleThread uav_thread(uav, uav_options, &uav_stats);
  RoleThread env_thread(env, env_options, &env_stats);
  EXPECT_NO_THROW(env_thread.join());
  ASSERT_NO_THROW(uav_thread.join());

  std::vector<int> in_order(100);
  for (int t = 0; t < 100; ++t) in_order[t] = t;
  EXPECT_EQ(env.replies, in_order);
  EXPECT_EQ(env_stats[Topic::kSlot].messages_written, 100u);
  // Every SlotStart carries the same run_id, so all have one CDR size.
  EXPECT_GT(env_stats[Topic::kSlot].bytes_written, 0u);
  EXPECT_EQ(env_stats[Topic::kSlot].bytes_written % 100, 0u);
  EXPECT_EQ(env_stats[Topic::kAction].samples_taken, 100u);
  EXPECT_EQ(env_stats[Topic::kReady].messages_written, 1u);
  EXPECT_EQ(uav_stats[Topic::kSlot].samples_taken, 100u);
  EXPECT_EQ(uav_stats[Topic::kAction].messages_written, 100u);

  // The port's report at the end: what the role wrote, the hops of what it read, but none of
  // Ready's, which waited for discovery.
  EXPECT_EQ(env.traffic[Topic::kSlot].messages_written, 100u);
  EXPECT_EQ(env.traffic[Topic::kSlot].bytes_written, env_stats[Topic::kSlot].bytes_written);
  EXPECT_EQ(env.traffic[Topic::kReady].messages_written, 1u);
  EXPECT_EQ(env.traffic[Topic::kAction].hop_latency_us.size(), 100u);
  EXPECT_TRUE(env.traffic[Topic::kReady].hop_latency_us.empty());
  EXPECT_TRUE(env.traffic.stepping_cpu_us.has_value());
}

TEST(DdsTransport, LockstepExchangeArrivesInOrderAndIsCounted) { exchange("default", 1); }

// Without intraprocess delivery the two participants really talk through the transport asked for.
TEST(DdsTransport, ExchangeOverSharedMemory) {
  const dds::ScopedIntraprocessOff off;
  exchange("shm", 2);
}

TEST(DdsTransport, ExchangeOverUdp) {
  const dds::ScopedIntraprocessOff off;
  exchange("udp", 3);
}

// Hub discovery finds the participants; static endpoint discovery matches their endpoints from
// the topology alone, and the exchange is the same.
TEST(DdsTransport, ExchangeWithStaticEndpointDiscovery) {
  int domain = 100 + getpid() % 100;
  while (!dds::hub_ports_free(domain, 2) && domain < 232) ++domain;
  exchange("udp", 9, [domain](DdsOptions& o) {
    o.dds.domain = domain;
    o.dds.discovery = "hubs";
    o.dds.endpoint_discovery = "static";
  });
}

TEST(DdsTransport, StaticEndpointDiscoveryWithoutHubsIsRefused) {
  DdsOptions o = options_for("env", "default", 10);
  o.dds.discovery = "simple";
  o.dds.endpoint_discovery = "static";
  EnvRole env(o.run_id, 1, 0);
  try {
    run_role_over_dds(env, o);
    FAIL() << "ran without hub discovery";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dds.endpoint_discovery static needs hub discovery"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("dds.discovery simple"), std::string::npos) << e.what();
  }
}

TEST(DdsTransport, DelayHoldsSampleBack) {
  constexpr double kDelayMs = 50;
  const auto env_options = options_for("env", "default", 4);
  EnvRole env(env_options.run_id, 5, kDelayMs);
  UavRole uav(env_options.run_id, 5, 5);
  RoleThread uav_thread(uav, options_for("uav 1", "default", 4), nullptr);
  RoleThread env_thread(env, env_options, nullptr);
  env_thread.join();
  uav_thread.join();
  ASSERT_EQ(env.rtt_ms.size(), 5u);
  // Only the slot is delayed, the action is not: the round trip is at least the delay.
  for (double rtt : env.rtt_ms) EXPECT_GE(rtt, kDelayMs);
}

TEST(DdsTransport, StallNamesWhatTheRoleWaitsFor) {
  auto env_options = options_for("env", "default", 5);
  env_options.stall_s = 1;
  EnvRole env(env_options.run_id, 100, 0);
  UavRole uav(env_options.run_id, 100, 3);  // answers slots 0, 1, 2, then goes away
  RoleThread uav_thread(uav, options_for("uav 1", "default", 5), nullptr);
  RoleThread env_thread(env, env_options, nullptr);
  uav_thread.join();
  try {
    env_thread.join();
    FAIL() << "no stall";
  } catch (const std::runtime_error& e) {
    const double after_s = std::chrono::duration<double>(Clock::now() - env.last_reply).count();
    EXPECT_EQ(std::string(e.what()),
              "stall: no message for 1 s; env is waiting for the action of uav 1 for slot 3");
    EXPECT_GE(after_s, 1.0);
    EXPECT_LE(after_s, 2.0);  // stall_s + 1 s
  }
}

TEST(DdsTransport, DiscoveryTimeoutNamesMissingParticipant) {
  auto env_options = options_for("env", "default", 6);
  env_options.discovery_timeout_s = 1;
  EnvRole env(env_options.run_id, 1, 0);
  try {
    run_role_over_dds(env, env_options);
    FAIL() << "no discovery timeout";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "discovery: after 1 s without progress, still waiting for uav 1", 0),
              0u)
        << e.what();
  }
}

TEST(DdsTransport, WatchdogEndsTheRunWithItsText) {
  auto env_options = options_for("env", "default", 8);
  const auto since = Clock::now();
  env_options.watchdog = [&]() -> std::optional<std::string> {
    if (Clock::now() - since < std::chrono::milliseconds(200)) return std::nullopt;
    return "uav 1 exited with status 3";
  };
  EnvRole env(env_options.run_id, 1, 0);
  try {
    run_role_over_dds(env, env_options);
    FAIL() << "watchdog ignored";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "uav 1 exited with status 3");
    EXPECT_LT(Clock::now() - since, std::chrono::seconds(2));
  }
}

TEST(DdsTransport, RejectsParticipantOutsideTopology) {
  auto options = options_for("uav 7", "default", 7);
  EnvRole env(options.run_id, 1, 0);
  EXPECT_THROW(run_role_over_dds(env, options), std::invalid_argument);
}

TEST(DelayQueue, EqualDueTimesKeepPublishOrder) {
  DelayQueue q;
  const auto t0 = SteadyClock::now();
  auto slot = [](std::uint32_t t) {
    msg::SlotStart s;
    s.slot(t);
    return Message(s);
  };
  q.push(t0 + std::chrono::milliseconds(5), slot(2));
  q.push(t0 + std::chrono::milliseconds(1), slot(0));
  q.push(t0 + std::chrono::milliseconds(5), slot(3));
  q.push(t0 + std::chrono::milliseconds(1), slot(1));
  EXPECT_TRUE(q.pop_due(t0).empty());
  std::vector<std::uint32_t> order;
  for (const auto& m : q.pop_due(t0 + std::chrono::milliseconds(5))) {
    order.push_back(std::get<msg::SlotStart>(m).slot());
  }
  EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_TRUE(q.empty());
}

// A writer and a reader of two sessions match: each session says so, the writer's on the writer's
// side, the reader's on the reader's, as they happen.
TEST(DdsSession, SaysWhenItsEndpointsMatch) {
  DdsConfig config;
  config.domain = 100 + getpid() % 100;
  std::mutex mutex;
  std::condition_variable changed;
  int writer_side = 0, reader_side = 0;
  dds::DdsSession env(config, "", {"match-test", "env"});
  dds::DdsSession uav(config, "", {"match-test", "uav 1"});
  env.on_match_change([&] {
    std::lock_guard lock(mutex);
    ++writer_side;
    changed.notify_all();
  });
  uav.on_match_change([&] {
    std::lock_guard lock(mutex);
    ++reader_side;
    changed.notify_all();
  });
  const int out = env.add_writer(Topic::kSlot, "match-test/slot");
  const int in = uav.add_reader(Topic::kSlot, "match-test/slot", [](Message&&) {});
  std::unique_lock lock(mutex);
  ASSERT_TRUE(changed.wait_for(lock, std::chrono::seconds(10),
                               [&] { return writer_side >= 1 && reader_side >= 1; }))
      << writer_side << " " << reader_side;
  lock.unlock();  // a listener may be calling in, waiting for it
  EXPECT_EQ(env.matched_readers(out), 1);
  EXPECT_EQ(uav.matched_writers(in), 1);
  env.on_match_change({});  // no calls into this test's state once it is gone
  uav.on_match_change({});
}

// Policy weights are the largest samples (some 400 KB); 1 MB must fragment and reassemble.
TEST(DdsSession, LargePolicyArrivesOverUdp) {
  const dds::ScopedIntraprocessOff off;
  DdsConfig config;
  config.domain = 100 + getpid() % 100;
  config.transport = "udp";
  std::mutex mutex;
  std::condition_variable arrived;
  std::optional<msg::Policy> got;
  dds::DdsSession bs(config, "", {"test", "bs"});
  dds::DdsSession uav(config, "", {"test", "uav 1"});
  const int out = bs.add_writer(Topic::kPolicy, topic_name(Topic::kPolicy));
  uav.add_reader(Topic::kPolicy, topic_name(Topic::kPolicy), [&](Message&& m) {
    std::lock_guard lock(mutex);
    got = std::get<msg::Policy>(std::move(m));
    arrived.notify_one();
  });
  msg::Policy policy;
  policy.run_id("large");
  policy.uav(1);
  policy.version(7);
  policy.actor(std::vector<float>(256 * 1024, 0.5F));
  // Transient local: written before the reader matched, it must still arrive.
  bs.write(out, Message(policy));
  std::unique_lock lock(mutex);
  ASSERT_TRUE(arrived.wait_for(lock, std::chrono::seconds(10), [&] { return got.has_value(); }));
  EXPECT_EQ(got->version(), 7u);
  EXPECT_EQ(got->actor().size(), 256u * 1024);
  EXPECT_EQ(got->actor().back(), 0.5F);
  // CDR body: run_id 4 + 6 ("large" + NUL) = 10; uav 2 -> 12; version aligned to 16, + 8 -> 24;
  // slot (uint64, aligned) 8 -> 32; actor 4 + 4 * 262144 -> 1048612; critic length 4 -> 1048616;
  // plus the 4-byte encapsulation header = 1048620.
  EXPECT_EQ(bs.serialized_size(Message(policy)), 1048620u);
}

// Addressed topics: the env's observation for UAV i must reach UAV i's participant and no other.
TEST(DdsOutlets, AnObservationReachesOnlyItsAddressee) {
  DdsConfig config;
  config.domain = 100 + getpid() % 100;
  const TopicSet obs = topic_bit(Topic::kObservation);
  const std::vector<Participant> all = {
      {"env", obs, 0}, {"uav 1", 0, obs, 1}, {"uav 2", 0, obs, 2}};
  std::mutex mutex;
  std::condition_variable arrived;
  std::vector<std::vector<int>> got(3);  // per reading UAV: the addressees of what it took
  std::vector<int> markers(3, 0);
  dds::DdsSession env(config, "", {"test", "env"});
  std::vector<std::unique_ptr<dds::DdsSession>> uavs;
  for (int id = 1; id <= 2; ++id) {
    uavs.push_back(std::make_unique<dds::DdsSession>(
        config, "", dds::ParticipantIdentity{"test", uav_name(id)}));
    uavs.back()->add_reader(
        Topic::kObservation, topic_name(Topic::kObservation),
        [&, id](Message&& m) {
          std::lock_guard lock(mutex);
          const auto& o = std::get<msg::Observation>(m);
          got[id].push_back(o.uav());
          markers[id] += o.slot() == 1 ? 1 : 0;
          arrived.notify_one();
        },
        read_partition(all[id], Topic::kObservation));
  }
  const dds::Outlets outlets(env, all, "env");
  ASSERT_EQ(outlets.of(Topic::kObservation).size(), 2U);
  const auto give_up = Clock::now() + std::chrono::seconds(10);
  for (const auto& o : outlets.of(Topic::kObservation)) {
    while (env.matched_readers(o.writer) < 1 && Clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(env.matched_readers(o.writer), 1) << o.route.partition;
  }
  // Then one marker (slot 1) per UAV: each writer is reliable and in order, so once both markers
  // are in, anything a writer carried before them is in too.
  for (auto [uav, slot] : {std::pair{1, 0}, {2, 0}, {2, 0}, {1, 1}, {2, 1}}) {
    msg::Observation o;
    o.run_id("routes");
    o.uav(static_cast<std::uint16_t>(uav));
    o.slot(static_cast<std::uint32_t>(slot));
    outlets.write(Message(o));
  }
  std::unique_lock lock(mutex);
  ASSERT_TRUE(arrived.wait_for(lock, std::chrono::seconds(10),
                               [&] { return markers[1] == 1 && markers[2] == 1; }));
  EXPECT_EQ(got[1], (std::vector<int>{1, 1}));
  EXPECT_EQ(got[2], (std::vector<int>{2, 2, 2}));
}

TEST(DdsPingPong, MeasuresRoundTrips) {
  DdsConfig dds;
  dds.domain = 100 + getpid() % 100;
  const PingPongResult r = measure_pingpong(dds, 50);
  EXPECT_EQ(r.samples, 50);
  EXPECT_GT(r.rtt_us_p50, 0);
  EXPECT_GE(r.rtt_us_p99, r.rtt_us_p50);
}

// The floor's flow delivers, per slot, one observation to each UAV (its own only), the slot start
// to the N UAVs and the BS, N statuses to the BS, N actions and one formation to the env; over 10
// warm-up slots and the timed ones. A slot started early or an answer lost would change a count.
// Hub discovery's fixed ports by the RTPS mapping: participant p of domain d listens for discovery
// on 7400 + 250 d + 10 + 2 p and for data on 7400 + 250 d + 11 + 2 p.
TEST(DdsHubPorts, ATakenOrOutOfRangePortRulesTheDomainOut) {
  const int domain = 150 + getpid() % 50;
  ASSERT_TRUE(dds::hub_ports_free(domain, 3));
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(7400 + 250 * domain + 11 + 2 * 2));
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  EXPECT_FALSE(dds::hub_ports_free(domain, 3));  // participant 2's data port
  EXPECT_TRUE(dds::hub_ports_free(domain, 2));   // participants 0 and 1 are not touched
  ::close(fd);
  EXPECT_TRUE(dds::hub_ports_free(domain, 3));
  // Domain 232: 7400 + 58000 + 10 + 2 p passes 65535 from p = 63.
  EXPECT_TRUE(dds::hub_ports_free(232, 63));
  EXPECT_FALSE(dds::hub_ports_free(232, 64));
}

TEST(DdsHubPorts, BelowTheEphemeralRangeUpToItsFirstPort) {
  int first = 32768;
  if (std::ifstream range("/proc/sys/net/ipv4/ip_local_port_range"); range) range >> first;
  // The highest port of participants 0..p-1 of domain d is the data port 7400 + 250 d + 11 +
  // 2 (p - 1), for p = 6 7421 + 250 d: the last domain wholly below `first` is the largest d
  // with 7421 + 250 d < first.
  const int last = (first - 7421 - 1) / 250;
  EXPECT_TRUE(dds::hub_ports_below_ephemeral(last, 6));
  EXPECT_FALSE(dds::hub_ports_below_ephemeral(last + 1, 6));
  // More participants reach higher: at 32768, domain 101 holds 6 (up to 32671) but not 60
  // (7411 + 25250 + 118 = 32779).
  if (first == 32768) {
    EXPECT_TRUE(dds::hub_ports_below_ephemeral(101, 6));
    EXPECT_FALSE(dds::hub_ports_below_ephemeral(101, 60));
  }
}

TEST(DdsSlotFloor, DeliversExactlyTheFlowOfEachSlot) {
  DdsConfig dds;
  dds.domain = 100 + getpid() % 100;
  const int uavs = 3, slots = 40;
  testing::expect_flow_of_each_slot(measure_slot_floor(dds, uavs, slots), uavs, slots);
}

// 50 slots stepped with a sync point every 7: slots 0, 7, ..., 49, the last one's policies sent
// on the experiences of slot 48.
TEST(DdsSlotFloor, DeliversExactlyTheTrainingFlowOfEachSlot) {
  DdsConfig dds;
  dds.domain = 100 + getpid() % 100;
  SlotFloorFlow flow;
  flow.training = true;
  flow.sync_every = 7;
  flow.obs_dim = 13;
  flow.actor_floats = 5000;
  flow.critic_floats = 7000;
  const int uavs = 3, slots = 40;
  testing::expect_training_flow_of_each_slot(measure_slot_floor(dds, uavs, slots, flow), uavs,
                                             slots, 8);
}

TEST(DdsSlotFloor, RefusesAnEmptySwarm) {
  EXPECT_THROW(measure_slot_floor(DdsConfig{}, 0, 10), std::invalid_argument);
  EXPECT_THROW(measure_slot_floor(DdsConfig{}, 1, 0), std::invalid_argument);
  SlotFloorFlow never;
  never.training = true;
  never.sync_every = 0;
  EXPECT_THROW(measure_slot_floor(DdsConfig{}, 1, 10, never), std::invalid_argument);
  SlotFloorFlow negative;
  negative.training = true;
  negative.critic_floats = -1;
  EXPECT_THROW(measure_slot_floor(DdsConfig{}, 1, 10, negative), std::invalid_argument);
}

}  // namespace
}  // namespace skyweave
