// The floor with a process per participant: the real skyweave binary started N + 2 times, the
// shares they write, and how they add up.
#include "launcher/slot_floor_processes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "tests/launcher/cli_util.h"
#include "tests/transport/slot_floor_flow.h"

namespace skyweave {
namespace {

TEST(SlotFloorProcesses, EachParticipantInAProcessOfItsOwnDeliversExactlyTheFlow) {
  // dds.domain 0: the floor picks a domain with its hub ports free (auto discovery: hubs).
  const Config config = load_config(testing::kPaper, {"dds.transport=udp"});
  const int uavs = 3, slots = 30;
  testing::expect_flow_of_each_slot(
      measure_slot_floor_processes(config, uavs, slots, SKYWEAVE_BINARY), uavs, slots);
}

// The paper's sync_every 10: of the 40 slots stepped, 0, 10, 20, 30 are sync points.
TEST(SlotFloorProcesses, EachParticipantInAProcessOfItsOwnDeliversExactlyTheTrainingFlow) {
  const Config config = load_config(testing::kPaper, {"dds.transport=udp"});
  const int uavs = 2, slots = 30;
  testing::expect_training_flow_of_each_slot(
      measure_slot_floor_processes(config, uavs, slots, SKYWEAVE_BINARY, true), uavs, slots, 4);
}

TEST(SlotFloorProcesses, AParticipantThatFailsIsNamedWithWhatItSaid) {
  const std::filesystem::path program =
      std::filesystem::temp_directory_path() / ("floor-fails-" + std::to_string(getpid()));
  {
    std::ofstream out(program);
    out << "#!/bin/sh\necho \"cannot be ${12}\" >&2\nexit 3\n";
  }
  std::filesystem::permissions(program, std::filesystem::perms::owner_all);
  try {
    measure_slot_floor_processes(load_config(testing::kPaper), 2, 5, program.string());
    FAIL() << "measured";
  } catch (const std::runtime_error& e) {
    // Arguments: bench slot-floor --config C --uavs N --slots S --flow F --role R: $12 is the
    // role.
    const std::string what = e.what();
    EXPECT_NE(what.find(" exited with status 3: cannot be "), std::string::npos) << what;
    const std::size_t named = what.find("slot-floor: ") + 12;
    const std::string role = what.substr(named, what.find(" exited") - named);
    EXPECT_NE(what.find("cannot be " + role + " (every participant's log: "), std::string::npos)
        << what;
    const std::size_t logs = what.find("log: ") + 5;
    std::filesystem::remove_all(what.substr(logs, what.size() - 1 - logs));
  }
  std::filesystem::remove(program);
}

TEST(SlotFloorProcesses, ARoleTheFloorHasNotIsRefused) {
  for (const char* role : {"uav 0", "uav 4", "uav 1x", "uav", "planner", ""}) {
    EXPECT_THROW(run_slot_floor_role(DdsConfig{}, role, 3, 5), std::invalid_argument) << role;
  }
  EXPECT_THROW(run_slot_floor_role(DdsConfig{}, "env", 0, 5), std::invalid_argument);
  EXPECT_THROW(run_slot_floor_role(DdsConfig{}, "env", 3, 0), std::invalid_argument);
}

// Hand-worked: the env's 10 warm-up slots are left out; of 10, 40, 30, 20 µs the nearest-rank
// p50 is 20 and p99 40; 4 slots in 0.5 s are 8 slots/s.
TEST(SlotFloorProcesses, SharesAddUpAndTheEnvsTimesGiveTheSlot) {
  SlotFloorShare env;
  env.cpu_s = 0.001;
  env.actions = 42;
  env.formations = 14;
  env.took_us = std::vector<double>(10, 1e6);
  for (double t : {10.0, 40.0, 30.0, 20.0}) env.took_us.push_back(t);
  env.timed_s = 0.5;
  SlotFloorShare bs;
  bs.cpu_s = 0.0002;
  bs.statuses = 42;
  bs.experiences = 39;
  SlotFloorShare uav;
  uav.cpu_s = 0.0006;
  uav.observations = 14;
  uav.observations_foreign = 1;
  uav.proposals = 28;
  uav.policies = 6;
  const SlotFloorResult r = combine_slot_floor({bs, env, uav}, 4);
  EXPECT_EQ(r.slot_us_p50, 20.0);
  EXPECT_EQ(r.slot_us_p99, 40.0);
  EXPECT_EQ(r.slots_per_s, 8.0);
  EXPECT_EQ(r.slots, 4);
  EXPECT_EQ(r.actions, 42);
  EXPECT_EQ(r.formations, 14);
  EXPECT_EQ(r.statuses, 42);
  EXPECT_EQ(r.observations, 14);
  EXPECT_EQ(r.observations_foreign, 1);
  EXPECT_EQ(r.experiences, 39);
  EXPECT_EQ(r.proposals, 28);
  EXPECT_EQ(r.policies, 6);
  // 1.8 ms of CPU in all over 4 slots.
  EXPECT_NEAR(r.cpu_us_per_slot, 450.0, 1e-9);
  // No share with the times, or times of another number of slots.
  EXPECT_THROW(combine_slot_floor({bs, uav}, 4), std::invalid_argument);
  EXPECT_THROW(combine_slot_floor({env}, 5), std::invalid_argument);
}

TEST(SlotFloorProcesses, AShareSurvivesItsJsonAndABadOneIsNamed) {
  SlotFloorShare s;
  s.observations = 1;
  s.observations_foreign = 2;
  s.statuses = 4;
  s.actions = 5;
  s.formations = 6;
  s.experiences = 8;
  s.proposals = 9;
  s.policies = 10;
  s.cpu_s = 0.125;
  s.took_us = {0.5, 1234.25};
  s.timed_s = 7.75;
  const SlotFloorShare back = share_from_json(share_to_json(s), "f");
  EXPECT_EQ(back.observations, 1);
  EXPECT_EQ(back.observations_foreign, 2);
  EXPECT_EQ(back.statuses, 4);
  EXPECT_EQ(back.actions, 5);
  EXPECT_EQ(back.formations, 6);
  EXPECT_EQ(back.experiences, 8);
  EXPECT_EQ(back.proposals, 9);
  EXPECT_EQ(back.policies, 10);
  EXPECT_EQ(back.cpu_s, 0.125);
  EXPECT_EQ(back.took_us, s.took_us);
  EXPECT_EQ(back.timed_s, 7.75);
  for (const char* bad : {"", "{}", "{\"observations\": \"x\"}", "[1]"}) {
    try {
      share_from_json(bad, "/tmp/uav-2.json");
      FAIL() << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("/tmp/uav-2.json holds no share"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace skyweave
