// run.json and `skyweave --version` end to end: a run says how it was made (docs/outputs.md), and
// the build says what it is, checked against what the test knows on its own (git, the compiler's
// macros, the CMake options, /proc/cpuinfo).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

std::string sim(const fs::path& out, const std::string& extra) {
  return "sim --config " + kPaper + " --episodes 1 --set episode.slots=5 --seed 3 --out " +
         out.string() + " " + extra;
}

// The compiler as CMake names it, from the macros of the compiler that built this test (the
// same one that built skyweave).
std::string this_compiler() {
#if defined(__clang__)
  return "Clang " + std::to_string(__clang_major__) + "." + std::to_string(__clang_minor__) + "." +
         std::to_string(__clang_patchlevel__);
#elif defined(__GNUC__)
  return "GNU " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
         std::to_string(__GNUC_PATCHLEVEL__);
#else
  return "";
#endif
}

// The first "model name" of /proc/cpuinfo, "unknown" without one.
std::string this_cpu() {
  std::ifstream in("/proc/cpuinfo");
  const std::regex line(R"(^model name\s*:\s*(.*)$)");
  std::smatch m;
  for (std::string l; std::getline(in, l);) {
    if (std::regex_match(l, m, line)) return m[1];
  }
  return "unknown";
}

void expect_names_this_build(const nlohmann::json& build) {
  EXPECT_EQ(build["version"], SKYWEAVE_EXPECTED_VERSION);
  const std::string head = testing::source_head(), commit = build["commit"];
  if (head.empty()) {
    EXPECT_EQ(commit, "unknown");
  } else {
    const std::string hash = testing::described_hash(commit);
    EXPECT_GE(hash.size(), 7u) << commit;
    EXPECT_EQ(head.rfind(hash, 0), 0u) << commit << " is not HEAD " << head;
  }
  if (!this_compiler().empty()) {
    EXPECT_EQ(build["compiler"], this_compiler());
  }
  const std::string march = SKYWEAVE_EXPECTED_MARCH;
  if (march.empty()) {
    EXPECT_TRUE(build["march"].is_null()) << build.dump();
  } else {
    EXPECT_EQ(build["march"], march);
  }
}

TEST(RunRecordCli, SimsDifferingOnlyInThePolicyHaveDifferentRunJson) {
  const fs::path dir = scratch("run-record-policy");
  ASSERT_EQ(run_skyweave(sim(dir / "hover", "--policy hover")).exit_code, 0);
  ASSERT_EQ(run_skyweave(sim(dir / "random", "--policy random")).exit_code, 0);
  // config.yaml cannot tell them apart: the policy is a command-line choice.
  EXPECT_EQ(read_file(dir / "hover" / "config.yaml"), read_file(dir / "random" / "config.yaml"));
  const std::string hover_text = read_file(dir / "hover" / "run.json");
  EXPECT_NE(hover_text, read_file(dir / "random" / "run.json"));
  const auto hover = nlohmann::json::parse(hover_text);
  const auto random = nlohmann::json::parse(read_file(dir / "random" / "run.json"));
  EXPECT_EQ(hover["policy"], "hover");
  EXPECT_EQ(random["policy"], "random");
  EXPECT_EQ(hover["episodes"], 1);
  EXPECT_EQ(hover["command"], "sim");
  EXPECT_EQ(hover["run_id"], "sim");
  EXPECT_EQ(hover["algo"], "none");
  EXPECT_TRUE(hover["dds"].is_null());  // no DDS in a sim
  const std::vector<std::string> args = random["args"];
  EXPECT_EQ(args.front(), "sim");
  EXPECT_NE(std::find(args.begin(), args.end(), "random"), args.end());
  expect_names_this_build(hover["build"]);
  EXPECT_EQ(hover["host"]["cpu"], this_cpu());
  EXPECT_GE(hover["host"]["cores"].get<int>(), 1);
}

TEST(RunRecordCli, ALearningRunNamesItsAlgorithmAndNoPolicy) {
  const fs::path dir = scratch("run-record-algo");
  const auto r = run_skyweave(
      sim(dir / "run", "--algo bo --policy random --set bo.window=4 --set bo.random_starts=0"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_file(dir / "run" / "run.json"));
  EXPECT_EQ(j["algo"], "bo");
  EXPECT_TRUE(j["policy"].is_null())
      << j.dump();  // --policy does not apply to a planner that learns
}

TEST(RunRecordCli, VersionNamesTheCommitCompilerAndTarget) {
  const auto r = run_skyweave("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind(std::string("skyweave ") + SKYWEAVE_EXPECTED_VERSION + "\n", 0), 0u)
      << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("commit: (\\S+)\n"))) << r.output;
  const std::string head = testing::source_head();
  if (!head.empty()) {
    EXPECT_EQ(head.rfind(testing::described_hash(m[1]), 0), 0u) << r.output;
  }
  if (!this_compiler().empty()) {
    EXPECT_NE(r.output.find("compiler: " + this_compiler() + "\n"), std::string::npos) << r.output;
  }
  const std::string march = SKYWEAVE_EXPECTED_MARCH;
  EXPECT_NE(
      r.output.find(march.empty() ? "target: the compiler's default" : "target: -march=" + march),
      std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace skyweave
