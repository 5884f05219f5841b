// `skyweave swarm` end to end: real processes over real Fast DDS on loopback (no mocks). The core
// test of the distribution (docs/protocol.md): lockstep swarm and sim give byte-identical CSVs.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/io/config.h"
#include "common/transport/dds/shm_cleanup.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

using testing::kPaper;

std::string common_args(int uavs, const std::string& extra) {
  return "--config " + kPaper + " --episodes 2 --seed 11 --uavs " + std::to_string(uavs) +
         " --policy random --set episode.slots=50 --set clock.stall_s=20 " + extra;
}

void expect_same_csvs(const fs::path& a, const fs::path& b) {
  for (const char* f : {"episodes.csv", "slots.csv"}) {
    const std::string x = read_file(a / f), y = read_file(b / f);
    ASSERT_GT(x.size(), 100u) << a / f;
    EXPECT_TRUE(x == y) << f << " differs between " << a << " and " << b;
  }
}

// `--restart never` runs the transport named; `on-failure` (what `swarm` does by default) runs
// `default` over UDP (swarm_transport).
struct Case {
  int uavs;
  const char* transport;
  const char* discovery = "auto";
  const char* restart = "never";
  const char* endpoints = "simple";  // dds.endpoint_discovery
  friend void PrintTo(const Case& c, std::ostream* os) {
    *os << c.uavs << " UAVs, " << c.transport << ", " << c.discovery << ", restart " << c.restart
        << ", " << c.endpoints << " endpoint discovery";
  }
};

class SwarmEqualsSim : public ::testing::TestWithParam<Case> {};

TEST_P(SwarmEqualsSim, LockstepCsvsAreByteIdentical) {
  const Case c = GetParam();
  const fs::path dir = scratch("swarm-" + std::to_string(c.uavs) + "-" + c.transport + "-" +
                               c.discovery + "-" + c.restart + "-" + c.endpoints);
  const std::string args = common_args(c.uavs, std::string("--set dds.transport=") + c.transport +
                                                   " --set dds.discovery=" + c.discovery +
                                                   " --set dds.endpoint_discovery=" + c.endpoints);
  const auto sim = run_skyweave("sim " + args + " --out " + (dir / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto swarm = run_skyweave("swarm " + args + " --restart " + c.restart + " --out " +
                                  (dir / "swarm").string());
  ASSERT_EQ(swarm.exit_code, 0) << swarm.output;
  expect_same_csvs(dir / "sim", dir / "swarm");
  // The transport the processes ran on, as the run's config.yaml gives it to them.
  const std::string ran_on = std::string(c.restart) == "never" ? c.transport : "udp";
  const std::string ran_with = read_file(dir / "swarm" / "config.yaml");
  EXPECT_NE(ran_with.find("  transport: " + ran_on + "\n"), std::string::npos) << ran_on;
  // The heartbeat period every process used, auto resolved: 100 ms for up to 16 UAVs, and the
  // NACK suppression, a quarter of it.
  EXPECT_NE(ran_with.find("  heartbeat_ms: 100\n"), std::string::npos) << ran_with;
  EXPECT_NE(ran_with.find("  nack_suppression_ms: 25\n"), std::string::npos) << ran_with;
  const auto summary = nlohmann::json::parse(read_file(dir / "swarm" / "summary.json"));
  EXPECT_EQ(summary["mode"], "swarm");
  EXPECT_GT(summary["topics"]["skyweave/action"]["messages"].get<long>(), 0);
  EXPECT_GT(summary["topics"]["skyweave/observation"]["bytes"].get<long>(), 0);
  EXPECT_TRUE(summary["slot_latency_us"].is_object());
  EXPECT_GT(summary["rss_mb_max"].get<double>(), 1.0);
  // Per role, each its own process's peak; the largest of them is the run's.
  double largest = 0;
  for (const char* role : {"env", "bs", "uav"}) {
    ASSERT_TRUE(summary["rss_mb_by_role"][role].is_number()) << role << " " << summary.dump();
    EXPECT_GT(summary["rss_mb_by_role"][role].get<double>(), 1.0) << role;
    largest = std::max(largest, summary["rss_mb_by_role"][role].get<double>());
  }
  EXPECT_EQ(summary["rss_mb_by_role"].size(), 3u) << summary.dump();
  EXPECT_DOUBLE_EQ(largest, summary["rss_mb_max"].get<double>());
  EXPECT_TRUE(summary["udp_receive_buffer_errors"].is_number_unsigned()) << summary.dump();
  EXPECT_TRUE(summary["rejected"].empty()) << summary.dump();
  // Every hop of the slot was measured where it arrived (one clock: this host's).
  for (const char* topic : {"skyweave/observation", "skyweave/action", "skyweave/status",
                            "skyweave/formation", "skyweave/slot"}) {
    const auto& hop = summary["hop_latency_us"][topic];
    ASSERT_TRUE(hop.is_object()) << topic << " " << summary.dump();
    EXPECT_GT(hop["p50"].get<double>(), 0.0) << topic;
    EXPECT_GE(hop["p99"].get<double>(), hop["p50"].get<double>()) << topic;
  }
  EXPECT_GT(summary["cpu_us_per_slot"].get<double>(), 0.0) << summary.dump();
  const auto sim_summary = nlohmann::json::parse(read_file(dir / "sim" / "summary.json"));
  EXPECT_TRUE(sim_summary["hop_latency_us"].is_null());  // no transport, no hops
  EXPECT_TRUE(sim_summary["cpu_us_per_slot"].is_null());
  EXPECT_TRUE(sim_summary["udp_receive_buffer_errors"].is_null());
}

INSTANTIATE_TEST_SUITE_P(Cases, SwarmEqualsSim,
                         ::testing::Values(Case{1, "default"}, Case{3, "default"},
                                           Case{8, "default"}, Case{3, "udp"}, Case{3, "shm"},
                                           Case{8, "default", "simple"},
                                           Case{3, "default", "auto", "on-failure"},
                                           Case{8, "default", "auto", "on-failure", "static"}),
                         [](const auto& info) {
                           const std::string d = info.param.discovery;
                           const std::string r = info.param.restart;
                           const std::string e = info.param.endpoints;
                           return "N" + std::to_string(info.param.uavs) + "_" +
                                  info.param.transport + (d == "auto" ? "" : "_" + d) +
                                  (r == "never" ? "" : "_restart") +
                                  (e == "simple" ? "" : "_static_endpoints");
                         });

TEST(Swarm, RestartOnFailureRefusesTheSharedMemoryTransportBeforeAnythingStarts) {
  const fs::path dir = scratch("swarm-restart-shm");
  const auto swarm = run_skyweave("swarm " + common_args(1, "--set dds.transport=shm") + " --out " +
                                  (dir / "run").string());
  EXPECT_EQ(swarm.exit_code, 2) << swarm.output;
  EXPECT_NE(swarm.output.find("dds.transport shm does not go with --restart on-failure"),
            std::string::npos)
      << swarm.output;
  EXPECT_FALSE(fs::exists(dir / "run" / "config.yaml"));
}

TEST(Swarm, RealtimeWithReportLatencyMeasuresReportAge) {
  const fs::path dir = scratch("swarm-realtime");
  const auto r = run_skyweave(
      "swarm --config " + kPaper +
      " --episodes 1 --policy random --set episode.slots=40 "
      "--set clock.mode=realtime --set clock.slot_ms=50 --set latency.u2b_ms=120 --out " +
      (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_file(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["clock"], "realtime");
  EXPECT_GE(summary["report_age_ms"]["p50"].get<double>(), 120.0) << summary.dump();
  // Reports held back 120 ms arrive two or more 50 ms slots late: the BS forms on stale reports.
  EXPECT_GE(summary["report_age_slots"]["p50"].get<double>(), 2.0) << summary.dump();
  EXPECT_GT(summary["formations_on_stale_reports"].get<long>(), 0);
  // The hop latency is the transport's alone: the 120 ms the adapter held each report back is in
  // the report age, not in the status hop.
  EXPECT_LT(summary["hop_latency_us"]["skyweave/status"]["p50"].get<double>(), 60000.0)
      << summary.dump();
  // 40 slots were stepped, with every row written.
  const std::string slots = read_file(dir / "run" / "slots.csv");
  EXPECT_EQ(std::count(slots.begin(), slots.end(), '\n'), 1 + 40 * 3);
  // The roles' CPU cannot exceed every core for the whole run (µs, not ms or ns), nor be nothing.
  const double cpu = summary["cpu_us_per_slot"].get<double>() * 40;
  EXPECT_GT(cpu, 0.0) << summary.dump();
  EXPECT_LE(cpu, std::thread::hardware_concurrency() * summary["wall_s"].get<double>() * 1e6)
      << summary.dump();
}

// A participant of the run's domain that is none of its processes: its malformed samples and its
// plausible forgeries (UAV 1's action and status, the BS's formation, the env's observation for
// the next slot and its metrics, final figures included) are all dropped as foreign by whoever
// reads them, and counted by topic; the run ends as the sim does.
TEST(Swarm, ForeignSamplesAreDroppedCountedByTopicAndChangeNothing) {
  const fs::path dir = scratch("swarm-rogue");
  const int domain = 150 + ::getpid() % 50;
  const std::string run_id = "rogue-test-" + std::to_string(::getpid());
  // Reports held back 50 ms make each lockstep slot last at least that, so the rogue, started
  // first, is in the domain long before slot 30 (1.5 s after the first slot). Simple discovery:
  // with hubs the swarm's processes announce themselves to each other only and never hear of it.
  const std::string sets =
      "--set episode.slots=60 --set latency.u2b_ms=50 --set dds.discovery=simple "
      "--set dds.domain=" +
      std::to_string(domain);
  const std::string args = "--config " + kPaper + " --episodes 1 --seed 5 --policy random " + sets;
  ASSERT_EQ(run_skyweave("sim " + args + " --out " + (dir / "clean").string()).exit_code, 0);
  ASSERT_EQ(run_skyweave("config resolve --config " + kPaper + " " + sets + " > " +
                         (dir / "config.yaml").string())
                .exit_code,
            0);

  std::string rogue_out;
  std::thread rogue([&] {
    const std::string cmd = std::string(SKYWEAVE_ROGUE) + " --config " +
                            (dir / "config.yaml").string() + " --run-id " + run_id +
                            " --at-slot 30 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    char buf[512];
    while (p && std::fgets(buf, sizeof buf, p)) rogue_out += buf;
    if (p) ::pclose(p);
  });
  const auto swarm =
      run_skyweave("swarm " + args + " --run-id " + run_id + " --out " + (dir / "swarm").string());
  rogue.join();
  ASSERT_EQ(swarm.exit_code, 0) << swarm.output;
  expect_same_csvs(dir / "clean", dir / "swarm");
  const auto summary = nlohmann::json::parse(read_file(dir / "swarm" / "summary.json"));
  const auto& rejected = summary["rejected"];
  const auto& foreign = summary["foreign_samples"];
  // The env reads the 5 actions (4 malformed, 1 forged) and the formation, the BS the status,
  // UAV 1 the observation, the launcher the 3 metrics samples and the rogue's ready; the UAVs
  // that route report delays read the formation too.
  EXPECT_EQ(foreign.value("skyweave/action", 0), 5) << summary.dump(2) << rogue_out;
  EXPECT_EQ(foreign.value("skyweave/status", 0), 1) << foreign.dump();
  EXPECT_EQ(foreign.value("skyweave/observation", 0), 1) << foreign.dump();
  EXPECT_EQ(foreign.value("skyweave/metrics", 0), 3) << foreign.dump();
  EXPECT_GE(foreign.value("skyweave/formation", 0), 1) << foreign.dump();
  int total = 0;
  for (const auto& [topic, n] : foreign.items()) total += n.get<int>();
  EXPECT_EQ(rejected.value("foreign_writer", 0), total) << rejected.dump();
  // Nothing of the rogue reached a role: no other rejection.
  EXPECT_EQ(rejected.size(), 1u) << rejected.dump();
}

TEST(Swarm, RunJsonAndTheLogsNameDomainDiscoveryProfileAndBuild) {
  const fs::path dir = scratch("swarm-run-record");
  const std::string args = "--config " + kPaper +
                           " --uavs 1 --episodes 1 --policy random --set episode.slots=5 "
                           "--set clock.stall_s=20 ";
  const std::string profile = std::string(SKYWEAVE_SOURCE_DIR) + "/configs/dds/udp_only.xml";
  // dds.domain 0 and discovery auto: the launcher picks both; a UDP profile of simple discovery
  // leaves auto at hubs.
  const auto picked = run_skyweave("swarm " + args + "--dds-profile " + profile + " --out " +
                                   (dir / "picked").string());
  ASSERT_EQ(picked.exit_code, 0) << picked.output;
  const auto p = nlohmann::json::parse(read_file(dir / "picked" / "run.json"));
  const Config resolved = load_config((dir / "picked" / "config.yaml").string());
  EXPECT_EQ(p["command"], "swarm");
  EXPECT_EQ(p["policy"], "random");
  EXPECT_EQ(p["dds"]["domain"], resolved.dds.domain) << p.dump();
  EXPECT_GE(resolved.dds.domain, 1);
  EXPECT_LE(resolved.dds.domain, 200);
  EXPECT_EQ(p["dds"]["discovery"], "hubs") << p.dump();
  EXPECT_EQ(p["dds"]["profile_file"], profile) << p.dump();
  EXPECT_EQ(p["build"]["version"], SKYWEAVE_EXPECTED_VERSION);
  const std::string march = SKYWEAVE_EXPECTED_MARCH;
  if (!march.empty()) {
    EXPECT_EQ(p["build"]["march"], march) << p.dump();
  }
  const std::string head = testing::source_head();
  if (!head.empty()) {
    EXPECT_EQ(head.rfind(testing::described_hash(p["build"]["commit"]), 0), 0u) << p.dump();
  }

  // Both given: recorded as given, and every role's log says so.
  const int domain = 100 + ::getpid() % 50;
  const std::string run_id = "record-test-" + std::to_string(::getpid());
  const auto given = run_skyweave(
      "swarm " + args + "--set dds.discovery=simple --set dds.domain=" + std::to_string(domain) +
      " --run-id " + run_id + " --out " + (dir / "given").string());
  ASSERT_EQ(given.exit_code, 0) << given.output;
  const auto g = nlohmann::json::parse(read_file(dir / "given" / "run.json"));
  EXPECT_EQ(g["run_id"], run_id);
  EXPECT_EQ(g["dds"]["domain"], domain) << g.dump();
  EXPECT_EQ(g["dds"]["discovery"], "simple") << g.dump();
  EXPECT_TRUE(g["dds"]["profile_file"].is_null()) << g.dump();
  for (const auto& [log, role] : std::vector<std::pair<std::string, std::string>>{
           {"env", "env"}, {"bs", "bs"}, {"uav-1", "uav 1"}}) {
    const std::string text = read_file(dir / "given" / "logs" / (log + ".log"));
    const std::string start = role + ": run " + run_id + ", 1 UAV, DDS domain " +
                              std::to_string(domain) + ", discovery simple";
    EXPECT_NE(text.find(start), std::string::npos) << log << ": " << text;
    EXPECT_NE(text.find(role + ": every process of the run is ready after"), std::string::npos)
        << log << ": " << text;
    EXPECT_NE(text.find(role + ": run " + run_id + " done after"), std::string::npos)
        << log << ": " << text;
  }
}

// With --restart never (with the default, the UAV is started again: restart_test.cc).
TEST(Swarm, KillingAUavStopsTheSwarmNamingItAndLeavesNothingBehind) {
  const fs::path dir = scratch("swarm-kill");
  const std::string run_id = "kill-test-" + std::to_string(::getpid());
  const auto shm_before = list_fastdds_shm_segments();
  testing::CommandResult result;
  std::thread launcher([&] {
    result = run_skyweave("swarm --config " + kPaper +
                          " --episodes 1000 --policy random "
                          "--set latency.u2b_ms=5 --set clock.stall_s=10 --restart never "
                          "--run-id " +
                          run_id + " --out " + (dir / "run").string());
  });
  // Wait until the run is stepping (episode rows appear), then kill uav 2.
  pid_t victim = 0;
  for (int i = 0; i < 600 && !victim; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string episodes = read_file(dir / "run" / "episodes.csv");
    if (std::count(episodes.begin(), episodes.end(), '\n') < 2) continue;
    const auto pids = testing::role_processes_with("--id 2 ");
    for (pid_t p : pids) {
      const std::string cmd = read_file("/proc/" + std::to_string(p) + "/cmdline");
      if (cmd.find(run_id) != std::string::npos) victim = p;
    }
  }
  ASSERT_NE(victim, 0) << "uav 2 never ran";
  const auto killed_at = std::chrono::steady_clock::now();
  ::kill(victim, SIGKILL);
  launcher.join();
  const double stop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.output.find("uav 2"), std::string::npos) << result.output;
  EXPECT_LT(stop_s, 10.0);
  EXPECT_TRUE(testing::role_processes_with(run_id).empty()) << "a child of the run is still alive";
  const auto shm_after = list_fastdds_shm_segments();
  for (const auto& seg : shm_after) {
    EXPECT_NE(std::find(shm_before.begin(), shm_before.end(), seg), shm_before.end())
        << "left behind: " << seg;
  }
  // The episodes finished before the kill are kept, each line whole.
  const std::string episodes = read_file(dir / "run" / "episodes.csv");
  EXPECT_GE(std::count(episodes.begin(), episodes.end(), '\n'), 2);
  EXPECT_EQ(episodes.back(), '\n');
}

}  // namespace
}  // namespace skyweave
