// DDS Security over a real swarm (docs/protocol.md "Security"): with `dds.security.dir` from
// scripts/make-certs.sh the lockstep results equal `skyweave sim`; a participant without
// credentials and one whose certificate another CA signed never get through discovery, so they
// receive nothing and inject nothing; UAV 2's certificate cannot write from UAV 1's partition
// (access control refuses the writer), and what it writes in UAV 1's name from its own is
// rejected and counted as foreign.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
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
      "--set episode.slots=300 --set latency.u2b_ms=50 "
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
    int exit_code = -1;
  };
  auto rogue = [&](Outsider& o, const std::string& id) {
    return std::thread([&o, cmd = std::string(SKYWEAVE_ROGUE) + " --config " + o.config.string() +
                                  " --run-id " + id + " " + o.options + " 2>&1"] {
      const auto r = run_shell(cmd);
      o.output = r.output;
      o.exit_code = r.exit_code;
    });
  };
  // One secure swarm with `outsiders` started ahead of it, or once it steps (`joining`). Two runs
  // of outsiders, not one: in the sanitizer build, the participant without credentials and the
  // one of another CA started together ahead of a run kept it from matching (not seen in release
  // builds; docs/protocol.md "Security").
  //
  // Fast DDS 2.9's authentication handshake under simple discovery sometimes never completes
  // between two participants (measured: 2 of 20 secure release runs of 2 UAVs without any
  // outsider did not finish discovery, 0 of 20 with hubs discovery; about 1 in 3 late joiners in
  // the sanitizer build; docs/protocol.md "Security"). An attempt lost that way (the run's or a
  // joiner's discovery timed out) is made again, at most twice, with a new run id, and said.
  auto secure_run = [&](const std::string& name, std::vector<Outsider>& outsiders,
                        bool joining) -> nlohmann::json {
    SCOPED_TRACE(name);
    for (int attempt = 1;; ++attempt) {
      const std::string out = name + (attempt > 1 ? "-" + std::to_string(attempt) : "");
      const std::string id = run_id + "-" + out;
      for (Outsider& o : outsiders) o = Outsider{o.config, o.options, "", -1};
      std::vector<std::thread> threads;
      std::thread starter;
      if (joining) {
        // Once the env has started stepping (its log says so): slots last at least 50 ms, so
        // the run has about 15 s to go.
        starter = std::thread([&, id] {
          const fs::path log = dir / out / "logs" / "env.log";
          for (int i = 0; i < 600; ++i) {
            if (fs::exists(log) && read_file(log).find("ready after") != std::string::npos) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
          }
          for (Outsider& o : outsiders) threads.push_back(rogue(o, id));
        });
      } else {
        for (Outsider& o : outsiders) threads.push_back(rogue(o, id));
      }
      const auto swarm = run_skyweave("swarm " + args + " --discovery-timeout 20 --run-id " + id +
                                      " --out " + (dir / out).string());
      if (starter.joinable()) starter.join();
      for (std::thread& t : threads) t.join();
      bool lost = swarm.output.find("discovery: after") != std::string::npos;
      for (const Outsider& o : outsiders) {
        lost = lost || (joining && o.output.find("joining the run,") != std::string::npos);
      }
      if (lost && attempt < 3) {
        std::cerr << "[ NOTE ] " << out << ": discovery did not finish (Fast DDS's handshake); "
                  << "again\n";
        continue;
      }
      EXPECT_EQ(swarm.exit_code, 0) << swarm.output;
      if (swarm.exit_code != 0) return nlohmann::json::object();
      for (const char* f : {"episodes.csv", "slots.csv"}) {
        EXPECT_EQ(read_file(dir / "sim" / f), read_file(dir / out / f)) << f;
      }
      const auto run = nlohmann::json::parse(read_file(dir / out / "run.json"));
      EXPECT_EQ(run["dds"]["security_dir"], certs.string());
      return nlohmann::json::parse(read_file(dir / out / "summary.json"));
    }
  };
  // No outsider got through discovery: no slot of the run reached it, so it forged nothing.
  auto kept_out = [](const Outsider& o, const nlohmann::json& summary) {
    EXPECT_NE(o.output.find("discovery: after 15 s"), std::string::npos)
        << o.options << ": " << o.output;
    EXPECT_NE(o.output.find("skyweave/slot has 0 of 1 writers"), std::string::npos) << o.output;
    EXPECT_TRUE(summary["rejected"].empty()) << summary.dump(2);
    EXPECT_TRUE(summary["foreign_samples"].empty()) << summary.dump(2);
  };
  for (const auto& [name, outsider] :
       {std::pair{"uncredentialed",
                  Outsider{uncredentialed, "--at-slot 30 --discovery-timeout 15", ""}},
        std::pair{"foreign-ca",
                  Outsider{foreign_ca, "--as 'uav 1' --at-slot 30 --discovery-timeout 15", ""}}}) {
    std::vector<Outsider> ahead = {outsider};
    const auto summary = secure_run(name, ahead, false);
    kept_out(ahead[0], summary);
  }

  // UAV 2's certificate, joining the run as two participants once it runs. One writes from UAV
  // 1's partition: its permissions grant UAV 2 the UAV topics only in "from uav 2", so access
  // control refuses its action writer (its own Fast DDS, when it creates it; a participant that
  // skipped that check would meet the same check of the signed permissions on the env's side).
  // The other writes from its own partition: its action and status of UAV 1 at slot 250 reach the
  // env and the BS, authenticated as UAV 2's, and are rejected as foreign, counted by topic.
  const fs::path secure = config_with("secure", certs.string());
  std::vector<Outsider> joining = {
      {secure, "--as 'uav 2' --partition-of 1 --join --at-slot 250 --discovery-timeout 10", ""},
      {secure, "--as 'uav 2' --join --at-slot 250 --discovery-timeout 30", ""}};
  const auto summary = secure_run("impostor", joining, true);
  const std::string& trespasser = joining[0].output;
  EXPECT_NE(trespasser.find("from uav 1 partition not found in rule"), std::string::npos)
      << trespasser;
  EXPECT_NE(trespasser.find("cannot create a writer on skyweave/action in partition 'from uav 1' "
                            "(DDS Security"),
            std::string::npos)
      << trespasser;
  // The other forged what it came for and left (Fast DDS may log the run's writers as they go).
  EXPECT_EQ(joining[1].exit_code, 0) << joining[1].output;
  EXPECT_EQ(summary["foreign_samples"].value("skyweave/action", 0), 1) << summary.dump(2);
  EXPECT_EQ(summary["foreign_samples"].value("skyweave/status", 0), 1) << summary.dump(2);
  EXPECT_TRUE(summary["rejected"].empty() ||
              (summary["rejected"].size() == 1 && summary["rejected"].contains("foreign_writer")))
      << summary.dump(2);
}

}  // namespace
}  // namespace skyweave
