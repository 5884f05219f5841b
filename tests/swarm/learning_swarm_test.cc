// Learning over real processes and real Fast DDS: BO-MADDPG trained in a swarm equals
// the same training in `skyweave sim` byte for byte (episodes, evaluations and their slots, the
// final checkpoint), and a swarm killed after a checkpoint and resumed ends identical to an
// uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

// Small networks and batches keep the sanitizer build quick; the protocol is the same. Two
// episodes per evaluation: eval_slots.csv numbers them (trial) within it.
std::string training_args(int episodes) {
  return "--config " + kPaper + " --uavs 3 --seed 7 --algo bo_maddpg --episodes " +
         std::to_string(episodes) +
         " --eval-every 1 --eval-episodes 2 --set episode.slots=30 --set learn.batch=16 "
         "--set learn.sync_every=7 --set learn.checkpoint_every=2 --set learn.actor_hidden=[16,16] "
         "--set learn.critic_hidden=[16,16] --set clock.stall_s=30";
}

void expect_same_files(const fs::path& a, const fs::path& b) {
  for (const char* f :
       {"episodes.csv", "slots.csv", "eval.csv", "eval_slots.csv", "checkpoints/checkpoint.bin"}) {
    const std::string x = read_file(a / f), y = read_file(b / f);
    ASSERT_GT(x.size(), 50u) << a / f;
    EXPECT_TRUE(x == y) << f << " differs between " << a << " and " << b;
  }
}

TEST(LearningSwarm, BoMaddpgSwarmEqualsSim) {
  const fs::path dir = scratch("learning-swarm");
  const std::string args = training_args(5);
  const auto sim = run_skyweave("sim " + args + " --out " + (dir / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto swarm = run_skyweave("swarm " + args + " --out " + (dir / "swarm").string());
  ASSERT_EQ(swarm.exit_code, 0) << swarm.output;
  expect_same_files(dir / "sim", dir / "swarm");
  // Both candidates ran at some point, and every slot's row says which.
  const std::string slots = read_file(dir / "swarm" / "slots.csv");
  EXPECT_NE(slots.find(",actor\n"), std::string::npos);
  EXPECT_NE(slots.find(",bo\n"), std::string::npos);
  const std::string summary = read_file(dir / "swarm" / "summary.json");
  EXPECT_NE(summary.find("skyweave/experience"), std::string::npos) << summary;
  EXPECT_NE(summary.find("skyweave/proposal"), std::string::npos) << summary;
  // The same files although the swarm's BS trained beside its formations and sim's inline.
  const auto s = nlohmann::json::parse(summary);
  EXPECT_EQ(s["training_thread"], true) << summary;
  // What each process received. 5 training episodes of 30 slots: 150 training slots g, a sync
  // after each multiple of 7 (21) and each episode's end (30 .. 150, none a multiple of 7: 5),
  // and the initial weights: 27 policies per UAV, each UAV's own alone, so a third of what the
  // BS wrote (the 3 UAVs' networks have the same shapes). The BS: 3 UAVs' parts of 150 slots.
  const auto& received = s["received"];
  ASSERT_TRUE(received.is_object()) << summary;
  for (const char* uav : {"uav 1", "uav 2", "uav 3"}) {
    SCOPED_TRACE(uav);
    EXPECT_EQ(received[uav]["skyweave/policy"]["messages"], 27);
    EXPECT_EQ(received[uav]["skyweave/policy"]["bytes"].get<std::uint64_t>() * 3,
              s["topics"]["skyweave/policy"]["bytes"].get<std::uint64_t>());
  }
  EXPECT_EQ(received["bs"]["skyweave/experience"]["messages"], 3 * 150);
  EXPECT_EQ(received["bs"]["skyweave/experience"]["bytes"],
            s["topics"]["skyweave/experience"]["bytes"]);
  const auto in_sim = nlohmann::json::parse(read_file(dir / "sim" / "summary.json"));
  EXPECT_EQ(in_sim["training_thread"], false) << in_sim.dump();
  // --restart on-failure runs over UDP alone: no shared-memory segment to size.
  EXPECT_EQ(read_file(dir / "swarm" / "logs" / "bs.log").find("shared-memory segment"),
            std::string::npos);
}

TEST(LearningSwarm, KilledAfterACheckpointAndResumedEndsIdentical) {
  const fs::path dir = scratch("learning-resume");
  const std::string args = training_args(6);
  ASSERT_EQ(run_skyweave("sim " + args + " --out " + (dir / "whole").string()).exit_code, 0);

  // The swarm in the background; its launcher is killed with SIGKILL once the first checkpoint
  // (after training episode 2 of 6) is on disk, so it has written episodes past the checkpoint.
  const fs::path run = dir / "killed", pid_file = dir / "pid";
  std::thread launcher([&] {
    const std::string cmd = "sh -c 'echo $$ > " + pid_file.string() + "; exec " +
                            std::string(SKYWEAVE_BINARY) + " swarm " + args + " --out " +
                            run.string() + "' > " + (dir / "killed.log").string() + " 2>&1";
    (void)std::system(cmd.c_str());
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(run / "checkpoints" / "checkpoint.bin") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const bool checkpointed = fs::exists(run / "checkpoints" / "checkpoint.bin");
  const pid_t pid = std::atoi(read_file(pid_file).c_str());
  if (pid > 0) ::kill(pid, SIGKILL);
  launcher.join();
  ASSERT_TRUE(checkpointed) << read_file(dir / "killed.log");
  // Killed mid-run: a finished run would have written its summary.
  ASSERT_FALSE(fs::exists(run / "summary.json")) << "the run ended before the kill";

  const auto resumed = run_skyweave("swarm --resume " + run.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expect_same_files(dir / "whole", run);
  // The resumed run's summary covers the whole run.
  const auto summary = nlohmann::json::parse(read_file(run / "summary.json"));
  EXPECT_EQ(summary["episodes"], 6) << summary.dump();
}

// Training slots of slots.csv (no evaluation here) with at least one UAV's row "hover": the env
// applied no action of that UAV, so the BS must have left exactly these out of training.
int slots_with_a_hover(const std::string& csv) {
  std::set<std::string> slots;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (!line.ends_with(",hover")) continue;
    const auto second = line.find(',', line.find(',') + 1);
    slots.insert(line.substr(0, second));  // "episode,slot"
  }
  return static_cast<int>(slots.size());
}

std::string realtime_args(const std::string& algo) {
  return "--config " + kPaper + " --uavs 3 --seed 7 --algo " + algo +
         " --episodes 2 --set episode.slots=30 --set learn.batch=16 --set learn.sync_every=5 "
         "--set learn.actor_hidden=[16,16] --set learn.critic_hidden=[16,16] "
         "--set clock.mode=realtime --set clock.slot_ms=20 --set latency.u2b_ms=50 "
         "--set learn.checkpoint_every=0";
}

TEST(LearningRealtime, SimShowsTheReportLatencyInThePolicyLag) {
  // Virtual time: deterministic, and every action is in time (none skipped). The experience
  // reports come 50 ms = 2.5 slots late, so at a sync point the UAVs act with an older policy
  // than lockstep's, whose lag stays below learn.sync_every.
  const fs::path dir = scratch("learning-realtime-sim");
  const std::string args = realtime_args("layered");
  ASSERT_EQ(run_skyweave("sim " + args + " --out " + (dir / "a").string()).exit_code, 0);
  ASSERT_EQ(run_skyweave("sim " + args + " --out " + (dir / "b").string()).exit_code, 0);
  ASSERT_EQ(run_skyweave("sim " + args + " --set clock.mode=lockstep --out " +
                         (dir / "lockstep").string())
                .exit_code,
            0);
  for (const char* f : {"episodes.csv", "slots.csv"}) {
    EXPECT_TRUE(read_file(dir / "a" / f) == read_file(dir / "b" / f)) << f;
  }
  const auto rt = nlohmann::json::parse(read_file(dir / "a" / "summary.json"));
  const auto ls = nlohmann::json::parse(read_file(dir / "lockstep" / "summary.json"));
  EXPECT_EQ(rt["transitions_skipped"], 0) << rt.dump();
  EXPECT_EQ(rt["maddpg_updates"], 2 * 30 - 16 + 1) << rt.dump();  // from the 16th transition on
  EXPECT_EQ(ls["maddpg_updates"], 2 * 30 - 16 + 1) << ls.dump();
  EXPECT_LE(ls["policy_lag_slots"]["p99"].get<double>(), 4.0) << ls.dump();
  EXPECT_GT(rt["policy_lag_slots"]["p99"].get<double>(), 4.0) << rt.dump();
  EXPECT_GE(rt["report_age_slots"]["p50"].get<double>(), 2.0) << rt.dump();
}

TEST(LearningRealtime, SwarmTrainsOnTheSlotsWhoseActionsWereApplied) {
  // Real time over Fast DDS: an action after its slot's deadline hovers the UAV, and that slot
  // leaves training; how many is up to the machine, but the BS's count must match slots.csv.
  const fs::path dir = scratch("learning-realtime-swarm");
  const auto run =
      run_skyweave("swarm " + realtime_args("bo_maddpg") + " --out " + (dir / "r").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto s = nlohmann::json::parse(read_file(dir / "r" / "summary.json"));
  const int skipped = s["transitions_skipped"].get<int>();
  EXPECT_EQ(skipped, slots_with_a_hover(read_file(dir / "r" / "slots.csv"))) << s.dump();
  EXPECT_EQ(s["maddpg_updates"].get<int>(), std::max(0, 2 * 30 - skipped - 16 + 1)) << s.dump();
  EXPECT_GE(s["report_age_ms"]["p50"].get<double>(), 50.0) << s.dump();
  EXPECT_TRUE(s["policy_lag_slots"].is_object()) << s.dump();
}

}  // namespace
}  // namespace skyweave
