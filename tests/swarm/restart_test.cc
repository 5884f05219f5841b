// Crash survival over real processes: a role process (env, BS or a UAV) killed with SIGKILL in the
// middle of a lockstep BO-MADDPG swarm is started again by the launcher, replays its journal and
// rejoins; the run completes with every result file byte-identical to `skyweave sim` of the same
// configuration, summary.json names the restart, and nothing of the run is left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/app/journaled_role.h"
#include "common/transport/dds/shm_cleanup.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_shell;
using testing::scratch;
namespace fs = std::filesystem;

// Small networks keep the sanitizer build quick; evaluations and checkpoints are in, so every
// result file is written.
const std::string kArgs =
    "--config " + kPaper +
    " --uavs 3 --seed 7 --algo bo_maddpg --episodes 4 --eval-every 2 --eval-episodes 1 "
    "--set episode.slots=30 --set learn.batch=16 --set learn.sync_every=7 "
    "--set learn.checkpoint_every=2 --set learn.actor_hidden=[16,16] "
    "--set learn.critic_hidden=[16,16]";

const char* const kResults[] = {"episodes.csv", "slots.csv", "eval.csv", "decisions.csv",
                                "checkpoints/checkpoint.bin"};

// The role killed, and the run's dds.endpoint_discovery: the process started again must be
// matched again either way.
struct Killed {
  const char* role;
  const char* endpoints = "simple";
  friend void PrintTo(const Killed& k, std::ostream* os) {
    *os << k.role << ", " << k.endpoints << " endpoint discovery";
  }
};

class RoleKilled : public ::testing::TestWithParam<Killed> {
 protected:
  static void SetUpTestSuite() {
    sim_ = scratch("restart-sim");
    const auto r = testing::run_skyweave("sim " + kArgs + " --out " + (sim_ / "run").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static fs::path sim_;
};
fs::path RoleKilled::sim_;

TEST_P(RoleKilled, IsRestartedAndTheRunEndsByteIdenticalToSim) {
  const std::string role = GetParam().role;  // "env", "bs", "uav 2"
  const std::string endpoints = GetParam().endpoints;
  std::string file = role;
  for (char& c : file) c = c == ' ' ? '-' : c;
  const fs::path dir = scratch("restart-" + file + "-" + endpoints), run = dir / "run";
  const std::string run_id = "restart-" + file + "-" + std::to_string(::getpid());
  const std::vector<std::string> shm_before = list_fastdds_shm_segments();

  testing::CommandResult swarm;
  std::thread launcher([&] {
    swarm = testing::run_skyweave("swarm " + kArgs + " --set dds.endpoint_discovery=" + endpoints +
                                  " --run-id " + run_id + " --out " + run.string());
  });
  // Killed once its journal reaches episode 1, slot 12: mid-episode, after a policy sync and a
  // checkpoint-free stretch, so the restart has both training and stepping to replay. The BS at
  // episode 3, slot 12: after its snapshot at the checkpoint ending episode 1 (training episodes
  // 0 and 1, then an evaluation), so it restores that and replays the journal's tail.
  const fs::path journal = run / "journal" / (file + ".journal");
  const JournalPosition target = role == "bs" ? JournalPosition{3, 12} : JournalPosition{1, 12};
  bool reached = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!reached && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    try {
      const auto at = journal_position(journal);
      reached = at && (at->episode > target.episode ||
                       (at->episode == target.episode && at->slot >= target.slot));
    } catch (const std::exception&) {
      // A record being written: read again.
    }
  }
  const std::vector<pid_t> victims =
      testing::role_processes_with("--journal " + journal.string() + " ");
  if (reached && victims.size() == 1) ::kill(victims.front(), SIGKILL);
  launcher.join();
  ASSERT_TRUE(reached) << "the journal of " << role << " never reached episode " << target.episode
                       << ", slot " << target.slot << "\n"
                       << swarm.output;
  ASSERT_EQ(victims.size(), 1u) << "processes of " << role << " found: " << victims.size();
  ASSERT_EQ(swarm.exit_code, 0) << swarm.output;

  for (const char* f : kResults) {
    const std::string a = read_file(sim_ / "run" / f), b = read_file(run / f);
    ASSERT_GT(a.size(), 50u) << f;
    EXPECT_TRUE(a == b) << f << " differs from sim's";
  }
  const auto summary = nlohmann::json::parse(read_file(run / "summary.json"));
  ASSERT_EQ(summary.at("restarts").size(), 1u) << summary.dump(2);
  const auto& restart = summary["restarts"][0];
  EXPECT_EQ(restart.at("role"), role);
  EXPECT_EQ(restart.at("cause"), "killed by signal 9 (SIGKILL)");
  // Killed at or after the target, and before the end of the next episode.
  const int episode = restart.at("episode"), slot = restart.at("slot");
  EXPECT_TRUE(episode == static_cast<int>(target.episode)
                  ? slot >= static_cast<int>(target.slot)
                  : episode == static_cast<int>(target.episode) + 1)
      << restart.dump();
  const std::string log = read_file(run / "logs" / (file + ".log"));
  EXPECT_NE(log.find("restarted: replayed"), std::string::npos);
  EXPECT_EQ(log.find("after its snapshot") != std::string::npos, role == "bs") << log;
  // Nothing of the run is left: no process, no shared-memory file.
  EXPECT_TRUE(testing::role_processes_with("--run-id " + run_id + " ").empty());
  std::set<std::string> left;
  for (const auto& f : list_fastdds_shm_segments()) {
    if (std::find(shm_before.begin(), shm_before.end(), f) == shm_before.end()) left.insert(f);
  }
  EXPECT_TRUE(left.empty()) << left.size() << " new files in /dev/shm, e.g. " << *left.begin();
}

INSTANTIATE_TEST_SUITE_P(Roles, RoleKilled,
                         ::testing::Values(Killed{"env"}, Killed{"bs"}, Killed{"uav 2"},
                                           Killed{"uav 2", "static"}),
                         [](const ::testing::TestParamInfo<Killed>& info) {
                           std::string name = info.param.role;
                           if (name == "uav 2") name = "uav2";
                           const std::string e = info.param.endpoints;
                           return e == "simple" ? name : name + "_static_endpoints";
                         });

}  // namespace
}  // namespace skyweave
