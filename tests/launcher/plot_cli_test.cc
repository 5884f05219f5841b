// `skyweave plot DIR` (run_plot + scripts/plot.py) on run directories written by hand.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "launcher/plot_command.h"
#include "launcher/python.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::read_file;
using testing::scratch;
using testing::write_file;
namespace fs = std::filesystem;

const char kSlotsHeader[] =
    "episode,slot,uav,x,y,buffer_bits,energy_j,battery_j,sensed_bits,sent_bits,next_hop,channels,"
    "reward,cost_c,balance_b,action_src\n";
const char kEpisodes[] =
    "episode,reward_total,reward_uav1,reward_uav2,sensed_bits,delivered_bits,remaining_bits,"
    "energy_j,completion_slot,max_buffer_bits,formation_changes,outage_slots\n"
    "0,1.5,1,0.5,6000,6000,2000,10,,3000,0,0\n"
    "1,2.5,1,1.5,4800,4500,3500,10,,3000,0,0\n";

// The tests need matplotlib in the interpreter run_plot uses; without it they cannot say anything.
class PlotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string probe = "'" + plot_python() + "' -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) != 0) {
      GTEST_SKIP() << plot_python() << " cannot import matplotlib (apt install python3-matplotlib)";
    }
  }
};

bool is_png(const fs::path& p) { return read_file(p).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

// A run of 2 UAVs over 2 GUs; episode 0 is there to be ignored (plots show the last episode).
fs::path write_run(const std::string& name, const std::string& data_bits,
                   const std::string& last_episode_rows) {
  const fs::path dir = scratch(name);
  const std::string gus =
      "gus: {positions: [[-50, 50], [50, -50]], data_bits: " + data_bits + "}\n";
  write_file(dir / "config.yaml",
             "area: {x_min_m: -100, x_max_m: 100, y_min_m: -100, y_max_m: 100}\n" + gus +
                 "bs: {position: [100, 100]}\n");
  write_file(dir / "episodes.csv", kEpisodes);
  write_file(dir / "eval.csv",
             "episode,reward_total,completion_slot,delivered_bits,energy_j\n"
             "1,2.0,,4000,10\n"
             "2,3.0,5,8000,10\n");
  write_file(dir / "slots.csv", std::string(kSlotsHeader) +
                                    "0,0,1,0,0,0,1,1,6000,6000,0,1,0,0,0,script\n"
                                    "0,0,2,10,0,0,1,1,0,0,0,2,0,0,0,script\n" +
                                    last_episode_rows);
  return dir;
}

TEST_F(PlotCli, DrawsTheThreeFiguresAndTheDataNotYetAtTheBsOfTheLastEpisode) {
  // Workload: data_bits 4000 for each of the 2 GUs = 8000 bit. Only hops to the BS (next_hop 0)
  // deliver: slot 0: UAV 1 sends 1000 to the BS, UAV 2 500 to UAV 1 (relayed, not delivered):
  // 8000 - 1000 = 7000. Slot 1: UAV 1 sends 1500 to the BS: 7000 - 1500 = 5500. Slot 2: UAV 1
  // sends 300 to UAV 2, UAV 2 2000 to the BS: 5500 - 2000 = 3500 (= episode 1's remaining_bits).
  // Episode 0's 6000 bit to the BS do not count.
  const fs::path dir = write_run("plot-run", "4000",
                                 "1,0,1,-20,20,2000,1,1,3000,1000,0,1,0,0,0,script\n"
                                 "1,0,2,30,-20,2500,1,1,3000,500,1,2,0,0,0,script\n"
                                 "1,1,1,-40,40,1000,1,1,0,1500,0,1,0,0,0,script\n"
                                 "1,1,2,50,-40,2500,1,1,0,0,1,,0,0,0,script\n"
                                 "1,2,1,-30,60,700,1,1,0,300,2,1,0,0,0,script\n"
                                 "1,2,2,60,-10,800,1,1,0,2000,0,2;3,0,0,0,script\n");
  ASSERT_EQ(run_plot(dir.string()), 0);
  for (const char* png : {"learning_curve.png", "trajectories.png", "buffers.png"}) {
    EXPECT_TRUE(is_png(dir / "plots" / png)) << png;
    EXPECT_FALSE(fs::exists(dir / "plots" / (std::string(png) + ".tmp"))) << png;
  }
  EXPECT_EQ(read_file(dir / "plots" / "remaining_bits.csv"),
            "slot,remaining_bits\n0,7000\n1,5500\n2,3500\n");
}

TEST_F(PlotCli, AListOfDataBitsIsOneWorkloadPerGu) {
  // 1000 + 2500 = 3500 bit; UAV 1 delivers 700 in slot 0: 2800; UAV 2 sends nothing.
  const fs::path dir = write_run("plot-list", "[1000, 2500]",
                                 "1,0,1,-20,20,0,1,1,700,700,0,1,0,0,0,script\n"
                                 "1,0,2,30,-20,0,1,1,0,0,0,2,0,0,0,script\n");
  ASSERT_EQ(run_plot(dir.string()), 0);
  EXPECT_EQ(read_file(dir / "plots" / "remaining_bits.csv"), "slot,remaining_bits\n0,2800\n");
}

TEST_F(PlotCli, DirectoryWithoutEpisodesCsvIsExitTwo) {
  const fs::path dir = write_run("plot-no-episodes", "4000", "");
  fs::remove(dir / "episodes.csv");
  ::testing::internal::CaptureStderr();  // fd 2, which the script inherits
  const int code = run_plot(dir.string());
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("episodes.csv: no such file"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "plots" / "learning_curve.png"));
}

TEST_F(PlotCli, MalformedSlotRowIsExitTwoNamingFileAndLine) {
  // Line 1 the header, 2-3 episode 0, 4 this row: sent_bits is not an integer.
  const fs::path dir =
      write_run("plot-bad-row", "4000", "1,0,1,-20,20,0,1,1,700,many,0,1,0,0,0,script\n");
  ::testing::internal::CaptureStderr();
  const int code = run_plot(dir.string());
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("slots.csv:4: sent_bits: 'many' is not an integer"), std::string::npos) << err;
}

}  // namespace
}  // namespace skyweave
