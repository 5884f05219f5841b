// `skyweave sim` end to end: the real binary, its run directory and its exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <vector>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

using testing::kPaper;

std::string sim(const fs::path& out, const std::string& extra) {
  return "sim --config " + kPaper + " --episodes 2 --set episode.slots=50 --out " + out.string() +
         " " + extra;
}

TEST(SimCli, SameSeedGivesByteIdenticalCsvsAndAnotherSeedDifferent) {
  const fs::path dir = scratch("determinism");
  for (const char* run : {"a", "b"}) {
    const auto r = run_skyweave(sim(dir / run, "--policy random --seed 7"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  ASSERT_EQ(run_skyweave(sim(dir / "c", "--policy random --seed 8")).exit_code, 0);
  for (const char* file : {"episodes.csv", "slots.csv"}) {
    const std::string a = read_file(dir / "a" / file);
    ASSERT_GT(a.size(), 100u) << file;
    EXPECT_EQ(a, read_file(dir / "b" / file)) << file;
    EXPECT_NE(a, read_file(dir / "c" / file)) << file;
  }
  for (const char* file : {"config.yaml", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / "a" / file));
  // 2 episodes x at most 50 slots x 3 UAVs rows, plus the header.
  const std::string slots = read_file(dir / "a" / "slots.csv");
  const auto rows = std::count(slots.begin(), slots.end(), '\n');
  EXPECT_GT(rows, 1);
  EXPECT_LE(rows, 1 + 2 * 50 * 3);
}

// Splits one CSV line into fields.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back().push_back(c);
    }
  }
  return out;
}

TEST(SimCli, SlotsCsvHasEveryUavRowOfEverySlotInOrder) {
  // 150 slots of 3 UAVs reach the collector as SLOT samples of up to 64 slots each (env_role.h):
  // the rows must still read episode, slot, uav in order, every slot once, nothing lost between
  // samples. Hovering delivers little, so no episode ends early.
  const fs::path dir = scratch("slot-rows");
  const auto r = run_skyweave("sim --config " + kPaper +
                              " --episodes 2 --set episode.slots=150 "
                              "--policy hover --out " +
                              (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(read_file(dir / "run" / "slots.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> got, want;
  while (std::getline(in, line)) {
    const auto f = fields(line);
    got.push_back(f.at(0) + "," + f.at(1) + "," + f.at(2));
  }
  for (int e = 0; e < 2; ++e) {
    for (int t = 0; t < 150; ++t) {
      for (int u = 1; u <= 3; ++u)
        want.push_back(std::to_string(e) + "," + std::to_string(t) + "," + std::to_string(u));
    }
  }
  EXPECT_EQ(got, want);
}

TEST(SimCli, HoverSlotSensesTheClosedFormBitsAndSpendsHoverEnergy) {
  const fs::path dir = scratch("hover");
  // One UAV at (100, -200), one GU 60 m east and 80 m north of it: horizontal 100 m, d^2 = 2e4.
  testing::write_file(dir / "hover.yaml",
                      "uavs: {count: 1, start: [[100, -200]]}\n"
                      "gus: {positions: [[160, -120]], data_bits: 1000000000}\n"
                      "episode: {slots: 3}\n");
  const auto r = run_skyweave("sim --config " + (dir / "hover.yaml").string() +
                              " --set uavs.buffer_bits=1000000000 --policy hover --out " +
                              (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = read_file(dir / "run" / "slots.csv");
  std::istringstream lines(csv);
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  const auto h = fields(header), a = fields(first), b = fields(second);
  auto col = [&](const char* name) { return std::find(h.begin(), h.end(), name) - h.begin(); };

  // s = floor(t_s B log2(1 + q b0 / (d^2 sigma^2))), q = 23 dBm, b0 = (c / (4 pi 2 GHz))^2,
  // sigma^2 = -90 dBm: SNR = 0.199526 * 1.42285e-4 / (2e4 * 1e-12) = 1419.5, 10.4718 Mbit/s,
  // s = floor(1.5 s * 10.4718 Mbit/s) = 15.7 Mbit (below W_m = 1 Gbit and the free buffer).
  const double b0 = std::pow(299792458.0 / (4 * M_PI * 2e9), 2);
  const double q = std::pow(10.0, 2.3) / 1000.0;
  const auto expected =
      static_cast<long long>(std::floor(1.5 * 1e6 * std::log2(1 + q * b0 / (2e4 * 1e-12))));
  EXPECT_EQ(std::stoll(a[col("sensed_bits")]), expected);
  EXPECT_EQ(a[col("slot")], "0");
  // Slot 0: empty buffer at the start, nothing sent: e = P(0) tau = 168.49 W * 5 s = 842.45 J.
  EXPECT_EQ(std::stoll(a[col("sent_bits")]), 0);
  EXPECT_NEAR(std::stod(a[col("energy_j")]), 842.45, 1e-3);
  // Slot 1 sends the buffered bits, and pays p t_o = 0.199526 J on top.
  EXPECT_GT(std::stoll(b[col("sent_bits")]), 0);
  EXPECT_NEAR(std::stod(b[col("energy_j")]), 842.45 + 0.199526, 1e-3);
  EXPECT_NEAR(std::stod(b[col("battery_j")]), 300000.0 - 2 * 842.45 - 0.199526, 2e-3);
}

struct BadConfig {
  const char* name;
  const char* yaml;      // nullptr: the file does not exist
  const char* set;       // extra --set, may be empty
  const char* expected;  // a part of the message that names the key (or the file)
};

class SimCliBadConfig : public ::testing::TestWithParam<BadConfig> {};

TEST_P(SimCliBadConfig, ExitsTwoNamesTheKeyAndWritesNothing) {
  const BadConfig& c = GetParam();
  const fs::path dir = scratch(std::string("bad-") + c.name);
  const fs::path config = dir / "bad.yaml";
  if (c.yaml) testing::write_file(config, c.yaml);
  const fs::path out = dir / "run";
  const auto r =
      run_skyweave("sim --config " + config.string() + " " + c.set + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a run directory was written";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SimCliBadConfig,
    ::testing::Values(
        BadConfig{"unknown_key", "uavs:\n  count: 3\n  speed: 4\n", "", "bad.yaml:3: uavs.speed"},
        BadConfig{"negative_vmax", "uavs:\n  v_max_mps: -5\n", "", "bad.yaml:2: uavs.v_max_mps"},
        BadConfig{"gu_outside", "gus:\n  positions: [[0, 0], [1500, 0]]\n", "", "gus.positions"},
        BadConfig{"string_for_number", "episode:\n  slots: many\n", "",
                  "bad.yaml:2: episode.slots"},
        BadConfig{"empty_file", "", "", "bad.yaml"},
        BadConfig{"missing_file", nullptr, "", "bad.yaml"},
        BadConfig{"bad_set", "{}\n", "--set radio.subchannels=0", "radio.subchannels"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SimCli, HelpExitsZero) {
  const auto r = run_skyweave("sim --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("--policy"), std::string::npos);
}

TEST(SimCli, HelpShowsTheDefaults) {
  const auto sim_help = run_skyweave("sim --help");
  ASSERT_EQ(sim_help.exit_code, 0);
  // --episodes 1 and --policy hover (docs/commands.md).
  EXPECT_TRUE(std::regex_search(sim_help.output, std::regex("--episodes \\S*=1\\b")))
      << sim_help.output;
  EXPECT_TRUE(std::regex_search(sim_help.output, std::regex("--policy \\S*=hover\\b")))
      << sim_help.output;
  const auto swarm_help = run_skyweave("swarm --help");
  EXPECT_TRUE(std::regex_search(swarm_help.output, std::regex("--discovery-timeout \\S*=60\\b")))
      << swarm_help.output;
}

TEST(SimCli, AnExistingNonEmptyOutIsABadCommandLine) {
  const fs::path dir = scratch("existing-out");
  const fs::path out = dir / "taken";
  fs::create_directories(out);
  testing::write_file(out / "notes.txt", "someone's results\n");
  for (const char* command : {"sim", "swarm"}) {
    const auto r = run_skyweave(std::string(command) + " --config " + kPaper +
                                " --episodes 1 --set episode.slots=5 --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.output;
    EXPECT_NE(r.output.find("output directory " + out.string() + " exists and is not empty"),
              std::string::npos)
        << r.output;
    // Refused before anything was written into it (a swarm would have made logs/ first).
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename());
    EXPECT_EQ(names, std::vector<std::string>{"notes.txt"}) << command;
  }
  EXPECT_EQ(read_file(out / "notes.txt"), "someone's results\n");
  // An empty directory is a fine --out.
  fs::create_directories(dir / "empty");
  EXPECT_EQ(run_skyweave(sim(dir / "empty", "")).exit_code, 0);
}

}  // namespace
}  // namespace skyweave
