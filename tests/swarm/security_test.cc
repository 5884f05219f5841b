// DDS Security over a real swarm (docs/protocol.md "Security"): with `dds.security.dir` from
// scripts/make-certs.sh the lockstep results equal `skyweave sim`; a participant without
// credentials and one whose certificate another CA signed never get through discovery, so they
// receive nothing and inject nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_shell;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

TEST(Security, ASecureSwarmEqualsSimAndKeepsOutsidersOut) {
  const fs::path dir = scratch("security");
  const fs::path certs = dir / "certs", other = dir / "other-ca";
  const std::string make = std::string(SKYWEAVE_SOURCE_DIR) + "/scripts/make-certs.sh ";
  ASSERT_EQ(run_shell(make + certs.string() + " 2 2>&1").exit_code, 0);
  ASSERT_EQ(run_shell(make + other.string() + " 2 2>&1").exit_code, 0);
  const int domain = 150 + ::getpid() % 50;
  const std::string run_id = "security-test-" + std::to_string(::getpid());
  // Reports held back 50 ms make each slot last at least that, so the outsiders, started first,
  // are in the domain long before slot 30; simple discovery, so that they can find the run.
  const std::string sets =
      "--set episode.slots=60 --set latency.u2b_ms=50 "
      "--set dds.discovery=simple --set dds.domain=" +
      std::to_string(domain) + " --set dds.security.dir=" + certs.string();
  const std::string args =
      "--config " + kPaper + " --uavs 2 --episodes 1 --seed 5 --policy random " + sets;
  ASSERT_EQ(run_skyweave("sim " + args + " --out " + (dir / "sim").string()).exit_code, 0);
  auto config_with = [&](const std::string& name, const std::string& security) {
    const fs::path file = dir / (name + ".yaml");
    const std::string resolve = "config resolve --config " + kPaper + " --set uavs.count=2 " +
                                sets + " --set dds.security.dir=" + security + " > " +
                                file.string();
    EXPECT_EQ(run_skyweave(resolve).exit_code, 0);
    return file;
  };
  const fs::path uncredentialed = config_with("none", "\"''\"");
  const fs::path foreign_ca = config_with("other", other.string());

  struct Outsider {
    fs::path config;
    std::string options;
    std::string output;
  };
  auto rogue = [&](Outsider& o, const std::string& id) {
    return std::thread([&o, cmd = std::string(SKYWEAVE_ROGUE) + " --config " + o.config.string() +
                                  " --run-id " + id + " " + o.options +
                                  " 2>&1"] { o.output = run_shell(cmd).output; });
  };
  // One secure swarm with `outsiders` started ahead of it. Two runs, not one: in the sanitizer
  // build, the participant without credentials and the one of another CA started together ahead
  // of a run kept it from matching (not seen in release builds; docs/protocol.md "Security").
  auto secure_run = [&](const std::string& name, std::vector<Outsider> outsiders) {
    SCOPED_TRACE(name);
    const std::string id = run_id + "-" + name;
    std::vector<std::thread> threads;
    for (Outsider& o : outsiders) threads.push_back(rogue(o, id));
    const auto swarm =
        run_skyweave("swarm " + args + " --run-id " + id + " --out " + (dir / name).string());
    for (std::thread& t : threads) t.join();
    ASSERT_EQ(swarm.exit_code, 0) << swarm.output;
    for (const char* f : {"episodes.csv", "slots.csv"}) {
      EXPECT_EQ(read_file(dir / "sim" / f), read_file(dir / name / f)) << f;
    }
    // No outsider got through discovery: no slot of the run reached it, so it forged nothing.
    for (const Outsider& o : outsiders) {
      EXPECT_NE(o.output.find("discovery: after 15 s"), std::string::npos)
          << o.options << ": " << o.output;
      EXPECT_NE(o.output.find("skyweave/slot has 0 of 1 writers"), std::string::npos) << o.output;
    }
    const auto summary = nlohmann::json::parse(read_file(dir / name / "summary.json"));
    EXPECT_TRUE(summary["rejected"].empty()) << summary.dump(2);
    EXPECT_TRUE(summary["foreign_samples"].empty()) << summary.dump(2);
  };
  secure_run("uncredentialed", {{uncredentialed, "--at-slot 30 --discovery-timeout 15", ""}});
  secure_run("foreign-ca", {{foreign_ca, "--as 'uav 1' --at-slot 30 --discovery-timeout 15", ""}});
}

}  // namespace
}  // namespace skyweave
