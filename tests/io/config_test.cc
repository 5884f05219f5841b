#include "common/io/config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "common/io/config_schema.h"
#include "common/util/rng.h"

namespace skyweave {
namespace {

// The message of the ConfigError that parsing `text` (as "s.yaml") throws; "" if none is thrown.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config(text, "s.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string paper_yaml_path() { return std::string(SKYWEAVE_SOURCE_DIR) + "/configs/paper.yaml"; }

std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::vector<Vec2> gu_positions(const Config& c) {
  std::vector<Vec2> out;
  for (const auto& gu : c.scenario.gus) out.push_back(gu.position);
  return out;
}

// --- defaults and paper.yaml ---

TEST(Config, PaperYamlEqualsDefaults) {
  const Config paper = load_config(paper_yaml_path());
  const Config defaults = parse_config("{}", "empty-map");
  EXPECT_EQ(to_yaml(paper), to_yaml(defaults));
  EXPECT_EQ(gu_positions(paper), gu_positions(defaults));
}

TEST(Config, EmptyMapGivesSpecDefaults) {
  const Config c = parse_config("{}", "s.yaml");
  EXPECT_EQ(c.scenario.seed, 1u);
  ASSERT_EQ(c.scenario.gus.size(), 10u);
  for (const auto& gu : c.scenario.gus) {
    EXPECT_EQ(gu.data_bits, 10'000'000);
    EXPECT_TRUE(c.scenario.area.contains(gu.position));
  }
  // uavs.start: same = every UAV at the BS's ground position (1000, 1000).
  EXPECT_EQ(c.scenario.uavs.start, std::vector<Vec2>(3, Vec2{1000.0, 1000.0}));
  EXPECT_EQ(c.scenario.uavs.buffer_bits, 40'000'000);
  EXPECT_EQ(c.scenario.formation.strategy, "eda_nf");
  EXPECT_EQ(c.clock.mode, ClockMode::kLockstep);
  EXPECT_TRUE(c.waypoints.empty());
  EXPECT_EQ(c.dds.discovery_server, "");
  EXPECT_EQ(c.dds.extra_readers, 0);
}

TEST(Config, SchemaDefaultsEqualScenarioStructDefaults) {
  // scenario.h and the schema both state the defaults; they must not drift apart. The keys
  // resolved from other keys have no struct default to compare with.
  const std::set<std::string> resolved = {"uavs.start",    "gus.count",     "gus.layout",
                                          "gus.positions", "gus.data_bits", "bs.position"};
  const Config parsed = parse_config("{}", "s.yaml");
  const Config built;
  for (const SchemaEntry& entry : config_schema()) {
    if (resolved.count(entry.key) != 0) continue;
    YAML::Emitter a, b;
    a << entry.write(parsed);
    b << entry.write(built);
    EXPECT_EQ(std::string(a.c_str()), std::string(b.c_str())) << entry.key;
  }
  EXPECT_EQ(parsed.scenario.bs.position, built.scenario.bs.position);
}

// --- files ---

TEST(Config, EmptyFileIsAnErrorNamingTheFile) {
  const std::string path = write_temp_file("empty.yaml", "");
  try {
    load_config(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "config error: " + path + ": empty configuration");
  }
  EXPECT_EQ(error_of("# only a comment\n\n"), "config error: s.yaml: empty configuration");
}

// yaml-cpp 0.7 never returns from LoadAll on these (it keeps reading empty documents at the ','):
// a syntax error at the line where no node can start.
TEST(Config, TextWhereNoNodeCanStartIsASyntaxErrorNotAHang) {
  EXPECT_EQ(error_of(","), "config error: s.yaml:1: YAML syntax error: no node can start here");
  EXPECT_EQ(error_of("# comment\n, with 100 ms slots\nuavs:\n  count: 2\n"),
            "config error: s.yaml:2: YAML syntax error: no node can start here");
  EXPECT_EQ(error_of("uavs:\n  count: 2\n---\nseed: 1\n"),
            "config error: s.yaml:3: more than one YAML document (allowed: one map of sections)");
}

TEST(Config, MissingFileCannotBeRead) {
  const std::string path = testing::TempDir() + "/does-not-exist.yaml";
  try {
    load_config(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "config error: " + path + ": cannot read file");
  }
}

TEST(Config, LoadConfigNamesTheFileAndLineInErrors) {
  const std::string path = write_temp_file("bad.yaml", "seed: 4\nuavs:\n  cout: 3\n");
  try {
    load_config(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("config error: " + path + ":3: uavs.cout: unknown key", 0), 0u)
        << e.what();
  }
}

TEST(Config, YamlSyntaxErrorHasLine) {
  // The flow list opened on line 2 is never closed; yaml-cpp notices on line 3.
  EXPECT_EQ(error_of("uavs:\n  count: [1, 2\nbs:\n  height: 3\n")
                .rfind("config error: s.yaml:3: YAML syntax error:", 0),
            0u);
}

TEST(Config, TopLevelMustBeAMap) {
  EXPECT_NE(error_of("- 1\n- 2\n").find("config error: s.yaml:1: the top level is a list"),
            std::string::npos);
}

// --- unknown keys ---

TEST(Config, UnknownKeyNamesKeyAndLine) {
  EXPECT_EQ(error_of("uavs:\n  count: 3\n  speed: 4\n"),
            "config error: s.yaml:3: uavs.speed: unknown key (allowed: count, start, altitude_m, "
            "v_max_mps, buffer_bits, battery_j, tx_power_dbm)");
}

TEST(Config, UnknownTopLevelKeyListsSections) {
  EXPECT_EQ(error_of("seed: 2\nuav:\n  count: 3\n"),
            "config error: s.yaml:2: uav: unknown key (allowed: seed, area, uavs, gus, bs, radio, "
            "coverage, slot, energy, safety, reward, episode, formation, policy, clock, latency, "
            "dds, learn, bo)");
}

TEST(Config, LearnAndBoKeys) {
  EXPECT_EQ(error_of("learn: {}\nbo:\n"), "");
  const Config c = parse_config(
      "learn:\n  batch: 64\n  actor_hidden: [32, 16]\n  algo: bo_maddpg\nbo:\n  window: 7\n",
      "s.yaml");
  EXPECT_EQ(c.learn.batch, 64);
  EXPECT_EQ(c.learn.actor_hidden, (std::vector<int>{32, 16}));
  EXPECT_EQ(c.learn.critic_hidden, (std::vector<int>{64, 64}));
  EXPECT_EQ(c.learn.algo, Algo::kBoMaddpg);
  EXPECT_EQ(c.bo.window, 7);
  EXPECT_EQ(error_of("learn:\n  batch: 0\n"),
            "config error: s.yaml:2: learn.batch: 0 is out of range (allowed: [1, 65536])");
  EXPECT_EQ(
      error_of("learn:\n  actor_hidden: [64, 0]\n"),
      "config error: s.yaml:2: learn.actor_hidden[1]: 0 is out of range (allowed: [1, 4096])");
  EXPECT_EQ(error_of("bo:\n  kernel: rbf\n").substr(0, 44),
            "config error: s.yaml:2: bo.kernel: unknown k");
  EXPECT_EQ(error_of("learn:\n  algo: dqn\n"),
            "config error: s.yaml:2: learn.algo: dqn is not an allowed value (allowed: none, bo, "
            "layered, joint, bo_maddpg)");
}

TEST(Config, HubDiscoveryNeedsUdpAndNoServer) {
  EXPECT_EQ(error_of("dds:\n  discovery: hubs\n"), "");
  EXPECT_EQ(error_of("dds:\n  discovery: hubs\n  transport: udp\n"), "");
  EXPECT_EQ(error_of("dds:\n  discovery: hubs\n  transport: shm\n"),
            "config error: s.yaml:2: dds.discovery: hubs announces over UDP loopback, which "
            "dds.transport shm leaves out (allowed: simple)");
  EXPECT_EQ(error_of("dds:\n  discovery: hubs\n  discovery_server: 127.0.0.1:11811\n"),
            "config error: s.yaml:2: dds.discovery: hubs does not go with dds.discovery_server "
            "(allowed: simple)");
  EXPECT_EQ(error_of("dds:\n  discovery: mdns\n").substr(0, 57),
            "config error: s.yaml:2: dds.discovery: mdns is not an all");
}

TEST(Config, StaticEndpointDiscoveryNeedsHubsAndNoOutsiders) {
  EXPECT_EQ(error_of("dds:\n  endpoint_discovery: static\n"), "");
  EXPECT_EQ(error_of("dds:\n  endpoint_discovery: static\n  discovery: hubs\n"), "");
  EXPECT_EQ(parse_config("dds: {endpoint_discovery: static}", "s.yaml").dds.endpoint_discovery,
            "static");
  EXPECT_EQ(parse_config("{}", "s.yaml").dds.endpoint_discovery, "auto");
  EXPECT_EQ(error_of("dds:\n  endpoint_discovery: auto\n  extra_readers: 1\n"), "");
  const std::string refused = "config error: s.yaml:2: dds.endpoint_discovery: static ";
  EXPECT_EQ(error_of("dds:\n  endpoint_discovery: static\n  discovery: simple\n"),
            refused + "needs dds.discovery hubs (or auto), not simple (allowed: auto or simple)");
  EXPECT_EQ(error_of("dds:\n  endpoint_discovery: static\n  transport: shm\n"),
            refused +
                "needs dds.discovery hubs, which dds.transport shm leaves out (allowed: "
                "auto or simple)");
  EXPECT_EQ(error_of("dds:\n  endpoint_discovery: static\n  discovery_server: h:11811\n"),
            refused + "does not go with dds.discovery_server (allowed: auto or simple)");
  EXPECT_EQ(
      error_of("dds:\n  endpoint_discovery: static\n  extra_readers: 1\n"),
      refused +
          "leaves out the dds.extra_readers: they would never match (allowed: auto or simple)");
  const std::filesystem::path certs = std::filesystem::path(testing::TempDir()) / "static-certs";
  std::filesystem::create_directories(certs);
  for (const char* f : {"ca.pem", "governance.p7s"}) std::ofstream(certs / f) << "x";
  EXPECT_EQ(error_of("dds:\n  endpoint_discovery: static\n  security:\n    dir: " + certs.string() +
                     "\n"),
            refused + "does not go with dds.security.dir (DDS Security) (allowed: auto or simple)");
  EXPECT_EQ(error_of("dds:\n  endpoint_discovery: sedp\n").substr(0, 66),
            "config error: s.yaml:2: dds.endpoint_discovery: sedp is not an all");
}

TEST(Config, AUdpReceiveBufferHoldsAFastDdsMessage) {
  EXPECT_EQ(error_of("dds:\n  udp_receive_buffer_kb: 63\n"),
            "config error: s.yaml:2: dds.udp_receive_buffer_kb: 63 KiB is less than a UDP message "
            "of Fast DDS (64 KiB) (allowed: 0 (auto) or [64, 1048576])");
  EXPECT_EQ(error_of("dds:\n  udp_receive_buffer_kb: 64\n"), "");
  EXPECT_EQ(error_of("dds:\n  udp_receive_buffer_kb: 0\n"), "");
  EXPECT_EQ(error_of("dds:\n  udp_receive_buffer_kb: 1048577\n"),
            "config error: s.yaml:2: dds.udp_receive_buffer_kb: 1048577 is out of range (allowed: "
            "[0, 1048576])");
}

TEST(Config, AHeartbeatIsAutoOrAtLeastAMillisecond) {
  EXPECT_EQ(parse_config("{}", "s.yaml").dds.heartbeat_ms, 0.0);  // auto
  EXPECT_EQ(error_of("dds:\n  heartbeat_ms: 0.5\n"),
            "config error: s.yaml:2: dds.heartbeat_ms: 0.5 ms is less than 1 ms (allowed: 0 (auto) "
            "or [1, 10000])");
  EXPECT_EQ(error_of("dds:\n  heartbeat_ms: 1\n"), "");
  EXPECT_EQ(error_of("dds:\n  heartbeat_ms: 0\n"), "");
  EXPECT_EQ(error_of("dds:\n  heartbeat_ms: -1\n"),
            "config error: s.yaml:2: dds.heartbeat_ms: -1 is out of range (allowed: [0, 10000])");
}

// Auto (0): a quarter of the heartbeat period in force (hand-worked: 25 ms up to 16 UAVs, 100 ms at
// 64, 400 ms at 256, 2.5 ms beside a set 10 ms heartbeat); a set value stays whatever N.
TEST(Config, NackSuppressionIsAutoOrSetWithinTenSeconds) {
  DdsConfig dds = parse_config("{}", "s.yaml").dds;
  EXPECT_EQ(dds.nack_suppression_ms, 0.0);
  EXPECT_EQ(dds.nack_suppression_period_ms(3), 25.0);
  EXPECT_EQ(dds.of_swarm(16).nack_suppression_ms, 25.0);
  EXPECT_EQ(dds.of_swarm(64).nack_suppression_ms, 100.0);
  EXPECT_EQ(dds.of_swarm(256).nack_suppression_ms, 400.0);
  EXPECT_EQ(dds.nack_suppression_ms, 0.0);  // resolving makes a copy
  dds.heartbeat_ms = 10;
  EXPECT_EQ(dds.of_swarm(256).nack_suppression_ms, 2.5);
  dds.nack_suppression_ms = 7;
  EXPECT_EQ(dds.of_swarm(256).nack_suppression_ms, 7.0);
  EXPECT_EQ(parse_config("dds:\n  nack_suppression_ms: 2.5\n", "s.yaml").dds.nack_suppression_ms,
            2.5);
  EXPECT_EQ(error_of("dds:\n  nack_suppression_ms: -1\n"),
            "config error: s.yaml:2: dds.nack_suppression_ms: -1 is out of range (allowed: [0, "
            "10000])");
  EXPECT_EQ(error_of("dds:\n  nack_suppression_ms: 10001\n"),
            "config error: s.yaml:2: dds.nack_suppression_ms: 10001 is out of range (allowed: [0, "
            "10000])");
}

// Auto: 100 ms up to 16 UAVs, then 100 ms per 16 UAVs (hand-worked: 20 -> 125, 256 -> 1600);
// a period that was set stays whatever N.
TEST(Config, TheAutoHeartbeatGrowsWithTheSwarmAboveSixteenUavs) {
  DdsConfig dds;
  EXPECT_EQ(dds.heartbeat_period_ms(1), 100.0);
  EXPECT_EQ(dds.heartbeat_period_ms(16), 100.0);
  EXPECT_EQ(dds.heartbeat_period_ms(20), 125.0);
  EXPECT_EQ(dds.heartbeat_period_ms(32), 200.0);
  EXPECT_EQ(dds.heartbeat_period_ms(256), 1600.0);
  EXPECT_EQ(dds.of_swarm(64).heartbeat_ms, 400.0);
  EXPECT_EQ(dds.heartbeat_ms, 0.0);  // resolving makes a copy
  dds.heartbeat_ms = 10;
  EXPECT_EQ(dds.heartbeat_period_ms(1), 10.0);
  EXPECT_EQ(dds.heartbeat_period_ms(256), 10.0);
  EXPECT_EQ(dds.of_swarm(256).heartbeat_ms, 10.0);
}

TEST(Config, LearningRunsTakeEitherClock) {
  for (const char* algo : {"none", "bo", "layered", "joint", "bo_maddpg"}) {
    EXPECT_EQ(error_of(std::string("clock:\n  mode: realtime\nlearn:\n  algo: ") + algo + "\n"), "")
        << algo;
  }
}

TEST(Config, JointMaddpgTakesTheLearnedFormation) {
  EXPECT_EQ(parse_config("learn:\n  algo: joint\n", "s.yaml").scenario.formation.strategy,
            "learned");
  // A scenario file's strategy gives way (paper.yaml names eda_nf); an override does not.
  EXPECT_EQ(parse_config("learn:\n  algo: joint\nformation:\n  strategy: eda_nf\n", "s.yaml")
                .scenario.formation.strategy,
            "learned");
  EXPECT_EQ(error_of("learn:\n  algo: joint\n", {"formation.strategy=eda_nf"}),
            "config error: --set:1: formation.strategy: eda_nf does not go with learn.algo joint "
            "(allowed: learned)");
  EXPECT_EQ(error_of("formation:\n  strategy: learned\n"),
            "config error: s.yaml:2: formation.strategy: learned needs learn.algo joint (allowed: "
            "eda_nf, non_coop, buffer, dynamic_nf)");
}

TEST(Config, DuplicateKeyNamesBothLines) {
  EXPECT_EQ(error_of("seed: 1\nseed: 2\n"),
            "config error: s.yaml:2: seed: given twice (first on line 1) (allowed: each key once)");
}

// --- types ---

TEST(Config, StringWhereNumberBelongs) {
  EXPECT_EQ(error_of("radio:\n  bandwidth_hz: wide\n"),
            "config error: s.yaml:2: radio.bandwidth_hz: wide is not a number (allowed: a number "
            "> 0)");
}

TEST(Config, QuotedNumberIsAString) {
  EXPECT_EQ(error_of("slot:\n  fly_s: \"2\"\n"),
            "config error: s.yaml:2: slot.fly_s: \"2\" is not a number (allowed: a number >= 0)");
}

TEST(Config, MapWhereListBelongs) {
  EXPECT_EQ(error_of("bs:\n  position: {x: 1, y: 2}\n"),
            "config error: s.yaml:2: bs.position: a map is not a list (allowed: [x, y], inside the "
            "area or not)");
}

TEST(Config, ListWhereSectionBelongs) {
  EXPECT_NE(error_of("radio: [1, 2]\n").find("config error: s.yaml:1: radio: a list is not a map"),
            std::string::npos);
}

TEST(Config, PointWithThreeValuesIsAnError) {
  EXPECT_EQ(error_of("bs:\n  position: [1, 2, 3]\n"),
            "config error: s.yaml:2: bs.position: a list of 3 values is not an [x, y] pair "
            "(allowed: [x, y], inside the area or not)");
}

TEST(Config, IntegerKeyRejectsFractionButAcceptsExponent) {
  EXPECT_EQ(error_of("uavs:\n  count: 2.5\n"),
            "config error: s.yaml:2: uavs.count: 2.5 is not an integer (allowed: an integer in "
            "[1, 1024])");
  EXPECT_EQ(parse_config("uavs:\n  buffer_bits: 8e6\n", "s.yaml").scenario.uavs.buffer_bits,
            8'000'000);
}

TEST(Config, UnknownStrategyListsAllowedValues) {
  EXPECT_EQ(error_of("formation:\n  strategy: greedy\n"),
            "config error: s.yaml:2: formation.strategy: greedy is not an allowed value (allowed: "
            "eda_nf, non_coop, buffer, dynamic_nf, learned)");
}

TEST(Config, DiscoveryServerMustBeHostPort) {
  EXPECT_EQ(error_of("dds:\n  discovery_server: localhost\n"),
            "config error: s.yaml:2: dds.discovery_server: localhost is not HOST:PORT (allowed: "
            "HOST:PORT with PORT in [1, 65535], or empty)");
  EXPECT_EQ(parse_config("dds: {discovery_server: 'h:11811'}", "s.yaml").dds.discovery_server,
            "h:11811");
}

TEST(Config, SecurityDirMustHoldTheCaAndTheGovernance) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "skyweave-config-security";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string yaml = "dds:\n  security:\n    dir: " + dir.string() + "\n";
  EXPECT_EQ(error_of(yaml), "config error: s.yaml:3: dds.security.dir: " + dir.string() +
                                " has no ca.pem (allowed: a folder made by scripts/make-certs.sh, "
                                "or empty)");
  std::ofstream(dir / "ca.pem") << "x";
  EXPECT_NE(error_of(yaml).find("has no governance.p7s"), std::string::npos);
  std::ofstream(dir / "governance.p7s") << "x";
  EXPECT_EQ(parse_config(yaml, "s.yaml").dds.security_dir, dir.string());
  EXPECT_EQ(parse_config("{}", "s.yaml").dds.security_dir, "");
}

// --- ranges ---

TEST(Config, OutOfRangeNamesAllowedRange) {
  EXPECT_EQ(error_of("uavs:\n  v_max_mps: -3\n"),
            "config error: s.yaml:2: uavs.v_max_mps: -3 is out of range (allowed: > 0)");
  EXPECT_EQ(error_of("uavs:\n  count: 1025\n"),
            "config error: s.yaml:2: uavs.count: 1025 is out of range (allowed: [1, 1024])");
  EXPECT_EQ(error_of("radio: {subchannels: 33}"),
            "config error: s.yaml:1: radio.subchannels: 33 is out of range (allowed: [1, 32])");
  EXPECT_EQ(error_of("\n\nepisode:\n  slots: 0\n"),
            "config error: s.yaml:4: episode.slots: 0 is out of range (allowed: [1, 1000000])");
  EXPECT_EQ(error_of("dds:\n  domain: 233\n"),
            "config error: s.yaml:2: dds.domain: 233 is out of range (allowed: [0, 232])");
  EXPECT_EQ(error_of("dds:\n  extra_readers: 65\n"),
            "config error: s.yaml:2: dds.extra_readers: 65 is out of range (allowed: [0, 64])");
  EXPECT_EQ(error_of("dds:\n  extra_readers: -1\n"),
            "config error: s.yaml:2: dds.extra_readers: -1 is out of range (allowed: [0, 64])");
  EXPECT_EQ(parse_config("dds: {extra_readers: 2}", "s.yaml").dds.extra_readers, 2);
  EXPECT_EQ(error_of("slot:\n  sense_s: 0\n"),
            "config error: s.yaml:2: slot.sense_s: 0 is out of range (allowed: > 0)");
  EXPECT_EQ(error_of("slot:\n  fly_s: 0\n"), "");  // fly_s may be 0 (a hovering scenario)
}

TEST(Config, AreaMaxMustExceedMin) {
  EXPECT_EQ(error_of("area:\n  x_min_m: 5\n  x_max_m: 5\n"),
            "config error: s.yaml:3: area.x_max_m: 5 is not greater than area.x_min_m (allowed: > "
            "5)");
}

TEST(Config, LostMsMustCoverASlotInRealtime) {
  EXPECT_EQ(error_of("clock:\n  mode: realtime\n  slot_ms: 200\n  lost_ms: 150\n"),
            "config error: s.yaml:4: clock.lost_ms: 150 is less than clock.slot_ms in realtime "
            "mode (allowed: >= 200)");
  // The default 1000 ms against a longer slot names the key too.
  const std::string error = error_of("clock:\n  mode: realtime\n  slot_ms: 2000\n");
  EXPECT_NE(error.find("clock.lost_ms: the default 1000 is less than clock.slot_ms"),
            std::string::npos)
      << error;
  EXPECT_EQ(error_of("clock:\n  mode: realtime\n  slot_ms: 200\n  lost_ms: 200\n"), "");
  // Lockstep never marks a UAV lost: the key is not checked against the slot there.
  EXPECT_EQ(error_of("clock:\n  slot_ms: 2000\n"), "");
  EXPECT_EQ(error_of("clock:\n  lost_ms: 0\n"),
            "config error: s.yaml:2: clock.lost_ms: 0 is out of range (allowed: > 0)");
  EXPECT_DOUBLE_EQ(parse_config("{}", "s.yaml").clock.lost_ms, 1000.0);
}

// --- lists and the area ---

TEST(Config, GuOutsideAreaNamesIndexAndLine) {
  EXPECT_EQ(error_of("gus:\n"
                     "  positions:\n"
                     "    - [0, 0]\n"
                     "    - [10, 0]\n"
                     "    - [20, 0]\n"
                     "    - [1200, 0]\n"),
            "config error: s.yaml:6: gus.positions[3]: (1200, 0) is outside the area (allowed: x "
            "in [-1000, 1000], y in [-1000, 1000])");
}

TEST(Config, BsOutsideTheAreaStartsSameUavsAtTheNearestAreaPoint) {
  // BS at (1500, 1300), away from the upper right corner: the UAVs start at (1000, 1000).
  const Config far = parse_config("bs:\n  position: [1500, 1300]\n", "s.yaml");
  EXPECT_EQ(far.scenario.bs.position, (Vec2{1500.0, 1300.0}));
  EXPECT_EQ(far.scenario.uavs.start, std::vector<Vec2>(3, Vec2{1000.0, 1000.0}));
  // Below the area's middle and to the left of it: only y is clamped, to -1000.
  const Config below = parse_config("bs:\n  position: [0, -1600]\n", "s.yaml");
  EXPECT_EQ(below.scenario.uavs.start, std::vector<Vec2>(3, Vec2{0.0, -1000.0}));
  // The default BS (1000, 1000) outside a shrunk area: the area's corner (500, 500).
  const Config shrunk = parse_config("area: {x_max_m: 500, y_max_m: 500}\n", "s.yaml");
  EXPECT_EQ(shrunk.scenario.uavs.start, std::vector<Vec2>(3, Vec2{500.0, 500.0}));
}

TEST(Config, UavStartLengthMustEqualCount) {
  EXPECT_EQ(error_of("uavs:\n  count: 3\n  start: [[0, 0], [1, 1]]\n"),
            "config error: s.yaml:3: uavs.start: 2 points for 3 UAVs (allowed: a list of "
            "uavs.count = 3 [x, y] points, same, random)");
}

TEST(Config, UavStartOutsideAreaNamesIndex) {
  EXPECT_EQ(error_of("uavs:\n  count: 2\n  start:\n    - [0, 0]\n    - [0, 2000]\n"),
            "config error: s.yaml:5: uavs.start[1]: (0, 2000) is outside the area (allowed: x in "
            "[-1000, 1000], y in [-1000, 1000])");
}

TEST(Config, UavStartUnknownName) {
  EXPECT_EQ(error_of("uavs: {start: center}"),
            "config error: s.yaml:1: uavs.start: center is not an allowed value (allowed: same, "
            "random, or a list of uavs.count [x, y] points)");
}

TEST(Config, WaypointOutsideAreaNamesBothIndices) {
  EXPECT_EQ(error_of("policy:\n  waypoints:\n    - [[0, 0]]\n    - [[5, 5],\n       [-1001, 5]]\n"),
            "config error: s.yaml:5: policy.waypoints[1][1]: (-1001, 5) is outside the area "
            "(allowed: x in [-1000, 1000], y in [-1000, 1000])");
}

TEST(Config, MoreWaypointListsThanUavsIsAnError) {
  EXPECT_EQ(error_of("uavs: {count: 1}\npolicy:\n  waypoints: [[[0, 0]], [[1, 1]]]\n"),
            "config error: s.yaml:3: policy.waypoints: 2 lists for 1 UAV (allowed: at most "
            "uavs.count = 1 lists)");
}

TEST(Config, GuCountMustMatchPositions) {
  EXPECT_EQ(error_of("gus:\n  count: 3\n  positions: [[0, 0], [1, 1]]\n"),
            "config error: s.yaml:2: gus.count: 3 does not match the 2 points of gus.positions "
            "(allowed: absent or 2)");
  EXPECT_EQ(parse_config("gus:\n  count: 2\n  positions: [[0, 0], [1, 1]]\n", "s.yaml")
                .scenario.gus.size(),
            2u);
}

TEST(Config, GuLayoutAndPositionsAreExclusive) {
  EXPECT_EQ(error_of("gus:\n  positions: [[0, 0]]\n  layout: random\n"),
            "config error: s.yaml:3: gus.layout: given together with gus.positions (allowed: only "
            "one of gus.layout and gus.positions)");
}

TEST(Config, GuDataBitsListLengthMustMatchGus) {
  EXPECT_EQ(error_of("gus:\n  count: 3\n  data_bits: [1, 2]\n"),
            "config error: s.yaml:3: gus.data_bits: a list of 2 values for 3 GUs (allowed: one "
            "integer > 0, or a list of 3 integers > 0)");
  EXPECT_EQ(error_of("gus:\n  count: 2\n  data_bits: [1, 0]\n"),
            "config error: s.yaml:3: gus.data_bits[1]: 0 is out of range (allowed: > 0)");
  const Config c = parse_config("gus: {count: 2, data_bits: [5e6, 7]}", "s.yaml");
  EXPECT_EQ(c.scenario.gus[0].data_bits, 5'000'000);
  EXPECT_EQ(c.scenario.gus[1].data_bits, 7);
}

// --- --set overrides ---

TEST(Config, SetOverridesFileValue) {
  const Config c = parse_config("uavs:\n  count: 2\n", "s.yaml", {"uavs.count=5"});
  EXPECT_EQ(c.scenario.uavs.count, 5);
  EXPECT_EQ(c.scenario.uavs.start.size(), 5u);
}

TEST(Config, SetOverridesListValuedKey) {
  const Config c = parse_config("{}", "s.yaml", {"bs.position=[0,0]", "formation.strategy=buffer"});
  EXPECT_EQ(c.scenario.bs.position, (Vec2{0.0, 0.0}));
  EXPECT_EQ(c.scenario.uavs.start, std::vector<Vec2>(3, Vec2{0.0, 0.0}));  // start: same
  EXPECT_EQ(c.scenario.formation.strategy, "buffer");
}

TEST(Config, SetErrorNamesOverrideIndex) {
  EXPECT_EQ(error_of("{}", {"uavs.v_max_mps=-3"}),
            "config error: --set:1: uavs.v_max_mps: -3 is out of range (allowed: > 0)");
  EXPECT_EQ(error_of("{}", {"seed=3", "gus.positions=[[0, 0], [5000, 0]]"}),
            "config error: --set:2: gus.positions[1]: (5000, 0) is outside the area (allowed: x "
            "in [-1000, 1000], y in [-1000, 1000])");
  EXPECT_EQ(error_of("{}", {"bs.position={a: 1}"}),
            "config error: --set:1: bs.position: a map is not a list (allowed: [x, y], inside the "
            "area or not)");
}

TEST(Config, SetWithoutEqualsIsAnError) {
  EXPECT_EQ(error_of("{}", {"seed=2", "uavs.count"}),
            "config error: --set:2: uavs.count: no '=' in the override (allowed: KEY=VALUE)");
}

TEST(Config, SetUnknownKeyIsAnError) {
  EXPECT_EQ(error_of("{}", {"uavs.cont=3"}),
            "config error: --set:1: uavs.cont: unknown key (allowed: count, start, altitude_m, "
            "v_max_mps, buffer_bits, battery_j, tx_power_dbm)");
  EXPECT_EQ(error_of("{}", {"learn.batches=3"}).substr(0, 52),
            "config error: --set:1: learn.batches: unknown key (a");
  EXPECT_NE(error_of("{}", {"uavs=3"}).find("config error: --set:1: uavs: is a section, not a key"),
            std::string::npos);
}

TEST(Config, SetEmptyValueRestoresDefault) {
  const Config c = parse_config("uavs:\n  count: 7\n", "s.yaml", {"uavs.count="});
  EXPECT_EQ(c.scenario.uavs.count, 3);
}

TEST(Config, SetCanReplaceLayoutByPositions) {
  // gus.layout in the file conflicts with gus.positions from --set unless reset to absent.
  EXPECT_NE(error_of("gus: {layout: random}", {"gus.positions=[[1, 2]]"}).find("gus.layout"),
            std::string::npos);
  const Config c =
      parse_config("gus: {layout: random}", "s.yaml", {"gus.layout=", "gus.positions=[[1, 2]]"});
  EXPECT_EQ(gu_positions(c), std::vector<Vec2>{(Vec2{1.0, 2.0})});
}

// --- random layout ---

TEST(Config, RandomLayoutIsDeterministicPerSeed) {
  const Config a = parse_config("seed: 42\n", "a.yaml");
  const Config b = parse_config("seed: 42\n", "b.yaml");
  EXPECT_EQ(gu_positions(a), gu_positions(b));
}

TEST(Config, SetSeedChangesLayout) {
  const Config a = parse_config("seed: 42\n", "s.yaml");
  const Config b = parse_config("seed: 42\n", "s.yaml", {"seed=43"});
  EXPECT_EQ(b.scenario.seed, 43u);
  EXPECT_NE(gu_positions(a), gu_positions(b));
}

TEST(Config, RandomLayoutDrawsXThenYFromStreamOne) {
  // GU m takes the (2m)-th and (2m+1)-th draws of Rng::stream(seed, 1), scaled to the area.
  const Config c = parse_config("seed: 9\ngus: {count: 2}\n", "s.yaml");
  Rng rng = Rng::stream(9, 1);
  for (const auto& gu : c.scenario.gus) {
    const double x = rng.uniform(-1000.0, 1000.0);
    const double y = rng.uniform(-1000.0, 1000.0);
    EXPECT_EQ(gu.position, (Vec2{x, y}));
  }
}

TEST(Config, RandomUavStartsDrawFromStreamTwoInsideArea) {
  const Config c = parse_config("seed: 9\nuavs: {count: 2, start: random}\n", "s.yaml");
  Rng rng = Rng::stream(9, 2);
  ASSERT_EQ(c.scenario.uavs.start.size(), 2u);
  for (const Vec2& p : c.scenario.uavs.start) {
    const double x = rng.uniform(-1000.0, 1000.0);
    const double y = rng.uniform(-1000.0, 1000.0);
    EXPECT_EQ(p, (Vec2{x, y}));
  }
}

TEST(Config, RandomLayoutStaysInsideSmallArea) {
  const Config c = parse_config(
      "area: {x_min_m: 0, x_max_m: 10, y_min_m: -5, y_max_m: 5}\nbs: {position: [10, 5]}\n"
      "gus: {count: 500}\n",
      "s.yaml");
  ASSERT_EQ(c.scenario.gus.size(), 500u);
  for (const auto& gu : c.scenario.gus) EXPECT_TRUE(c.scenario.area.contains(gu.position));
}

// --- to_yaml ---

TEST(Config, ToYamlRoundTripsRandomScene) {
  const Config c = parse_config(
      "seed: 123456789012345\n"
      "uavs: {count: 4, start: random, v_max_mps: 0.30000000000000004}\n"
      "gus: {count: 6, data_bits: [1, 2, 3, 4, 5, 6]}\n"
      "bs: {position: [-3.25, 1e-7]}\n"
      "formation: {strategy: dynamic_nf, dynamic_margin: 0.123456789}\n"
      "policy: {waypoints: [[[1, 2], [3, 4]], [], [[0.1, -0.2]]]}\n"
      "clock: {mode: realtime}\n"
      "dds: {discovery_server: 'localhost:11811', transport: shm}\n",
      "s.yaml");
  const std::string yaml = to_yaml(c);
  const Config again = parse_config(yaml, "roundtrip");
  EXPECT_EQ(to_yaml(again), yaml);
  EXPECT_EQ(again.scenario.seed, c.scenario.seed);
  EXPECT_EQ(again.scenario.uavs.start, c.scenario.uavs.start);
  EXPECT_EQ(gu_positions(again), gu_positions(c));
  EXPECT_EQ(again.scenario.uavs.v_max_mps, c.scenario.uavs.v_max_mps);
  EXPECT_EQ(again.scenario.bs.position, c.scenario.bs.position);
  EXPECT_EQ(again.waypoints, c.waypoints);
  EXPECT_EQ(again.clock.mode, ClockMode::kRealtime);
  EXPECT_EQ(again.dds.discovery_server, "localhost:11811");
  for (std::size_t m = 0; m < c.scenario.gus.size(); ++m) {
    EXPECT_EQ(again.scenario.gus[m].data_bits, c.scenario.gus[m].data_bits);
  }
  EXPECT_EQ(yaml.find("layout"), std::string::npos);  // positions are explicit instead
}

TEST(Config, ToYamlWritesEqualDataBitsAsOneNumber) {
  const std::string yaml = to_yaml(parse_config("{}", "s.yaml"));
  EXPECT_NE(yaml.find("data_bits: 10000000\n"), std::string::npos) << yaml;
}

// --- key docs ---

TEST(Config, KeyDocsCoverEveryKey) {
  const std::vector<std::string> keys = {"seed",
                                         "area.x_min_m",
                                         "area.x_max_m",
                                         "area.y_min_m",
                                         "area.y_max_m",
                                         "uavs.count",
                                         "uavs.start",
                                         "uavs.altitude_m",
                                         "uavs.v_max_mps",
                                         "uavs.buffer_bits",
                                         "uavs.battery_j",
                                         "uavs.tx_power_dbm",
                                         "gus.count",
                                         "gus.layout",
                                         "gus.positions",
                                         "gus.data_bits",
                                         "gus.tx_power_dbm",
                                         "bs.position",
                                         "bs.height",
                                         "radio.subchannels",
                                         "radio.bandwidth_hz",
                                         "radio.path_loss_exponent",
                                         "radio.carrier_hz",
                                         "radio.noise_dbm",
                                         "radio.near_field_m",
                                         "coverage.radius_m",
                                         "coverage.min_snr_db",
                                         "slot.fly_s",
                                         "slot.sense_s",
                                         "slot.offload_s",
                                         "energy.blade_profile_w",
                                         "energy.induced_w",
                                         "energy.tip_speed_mps",
                                         "energy.hover_induced_velocity_mps",
                                         "energy.fuselage_drag_ratio",
                                         "energy.air_density_kgpm3",
                                         "energy.rotor_solidity",
                                         "energy.rotor_disc_area_m2",
                                         "safety.d_min_m",
                                         "safety.penalty",
                                         "reward.g1",
                                         "reward.g2",
                                         "reward.g3",
                                         "reward.transmission",
                                         "episode.slots",
                                         "formation.strategy",
                                         "formation.b_o",
                                         "formation.d_k",
                                         "formation.r_min",
                                         "formation.lambda",
                                         "formation.buffer_threshold_bits",
                                         "formation.dynamic_margin",
                                         "formation.hold",
                                         "formation.relay",
                                         "policy.waypoints",
                                         "clock.mode",
                                         "clock.slot_ms",
                                         "clock.stall_s",
                                         "clock.lost_ms",
                                         "latency.u2b_ms",
                                         "latency.u2u_ms",
                                         "latency.jitter_ms",
                                         "dds.domain",
                                         "dds.transport",
                                         "dds.heartbeat_ms",
                                         "dds.nack_delay_ms",
                                         "dds.nack_suppression_ms",
                                         "dds.shm_segment_kb",
                                         "dds.udp_receive_buffer_kb",
                                         "dds.discovery",
                                         "dds.endpoint_discovery",
                                         "dds.discovery_server",
                                         "dds.extra_readers",
                                         "dds.security.dir",
                                         "learn.algo",
                                         "learn.actor_lr",
                                         "learn.critic_lr",
                                         "learn.gamma",
                                         "learn.tau",
                                         "learn.batch",
                                         "learn.replay_capacity",
                                         "learn.actor_hidden",
                                         "learn.critic_hidden",
                                         "learn.warmup",
                                         "learn.noise_sigma",
                                         "learn.epsilon",
                                         "learn.actor_reg",
                                         "learn.sync_every",
                                         "learn.checkpoint_every",
                                         "learn.eval_every",
                                         "learn.eval_episodes",
                                         "learn.threads",
                                         "bo.window",
                                         "bo.length_scale",
                                         "bo.noise",
                                         "bo.optimizer",
                                         "bo.max_evaluations",
                                         "bo.random_starts",
                                         "bo.xtol",
                                         "bo.xi"};
  const auto& docs = config_key_docs();
  std::set<std::string> documented;
  for (const auto& doc : docs) {
    documented.insert(doc.key);
    EXPECT_FALSE(doc.description.empty()) << doc.key;
    EXPECT_FALSE(doc.default_value.empty()) << doc.key;
  }
  for (const auto& key : keys) EXPECT_EQ(documented.count(key), 1u) << key;
  EXPECT_EQ(docs.size(), keys.size());
}

}  // namespace
}  // namespace skyweave
