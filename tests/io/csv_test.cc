// episodes.csv rows written by append_episode_row and read back by read_episode_rows (a resumed
// run's summary reads the episodes before its checkpoint from the file); eval_slots.csv rows are
// slots.csv's with the trial after the episode.
#include "common/io/csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace skyweave {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(EpisodesCsv, RowsReadBackAsWritten) {
  EpisodeStats a;
  a.episode = 0;
  a.reward_uav = {1.25, -0.5};
  a.sensed_bits = 30'000'000;
  a.delivered_bits = 20'000'000;
  a.remaining_bits = 80'000'000;
  a.energy_j = 1234.5;
  a.completion_slot = -1;
  a.max_buffer_bits = 7'000'000;
  a.formation_changes = 3;
  a.outage_slots = 2;
  EpisodeStats b = a;
  b.episode = 1;
  b.completion_slot = 117;
  std::string text = episodes_csv_header(2);
  append_episode_row(a, text);
  append_episode_row(b, text);
  const auto rows = read_episode_rows(write_temp("episodes.csv", text), 2);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].episode, 0);
  EXPECT_EQ(rows[0].reward_uav, (std::vector<double>{1.25, -0.5}));
  EXPECT_DOUBLE_EQ(rows[0].reward_total(), 0.75);
  EXPECT_EQ(rows[0].sensed_bits, 30'000'000);
  EXPECT_EQ(rows[0].delivered_bits, 20'000'000);
  EXPECT_EQ(rows[0].remaining_bits, 80'000'000);
  EXPECT_DOUBLE_EQ(rows[0].energy_j, 1234.5);
  EXPECT_EQ(rows[0].completion_slot, -1);  // the empty field
  EXPECT_EQ(rows[0].max_buffer_bits, 7'000'000);
  EXPECT_EQ(rows[0].formation_changes, 3);
  EXPECT_EQ(rows[0].outage_slots, 2);
  EXPECT_EQ(rows[1].episode, 1);
  EXPECT_EQ(rows[1].completion_slot, 117);
}

TEST(EpisodesCsv, ABadRowNamesItsLine) {
  const std::string path =
      write_temp("bad-episodes.csv", episodes_csv_header(1) + "0,1.0,1.0,5,5,x,1.0,,0,0,0\n");
  try {
    read_episode_rows(path, 1);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2: not a number"), std::string::npos) << e.what();
  }
  const std::string short_row =
      write_temp("short-episodes.csv", episodes_csv_header(1) + "0,1.0\n");
  EXPECT_THROW(read_episode_rows(short_row, 1), std::runtime_error);
}

TEST(EvalSlotsCsv, IsSlotsCsvWithTheTrialAfterTheEpisode) {
  EXPECT_EQ(eval_slots_csv_header(),
            "episode,trial,slot,uav,x,y,buffer_bits,energy_j,battery_j,sensed_bits,sent_bits,"
            "next_hop,channels,reward,cost_c,balance_b,action_src\n");
  SlotRecord r;
  r.uav = 2;
  r.x = 12.5;
  r.y = -3.25;
  r.buffer_bits = 4096;
  r.energy_j = 1.5;
  r.battery_j = 9000;
  r.sensed_bits = 100;
  r.sent_bits = 50;
  r.next_hop = 1;
  r.channels = 0b101;
  r.reward = -0.125;
  r.cost_c = 2.5e6;
  r.balance_b = 0.75;
  r.action_src = "actor";
  std::string slots, eval;
  append_slot_row(3, 7, r, slots);
  append_eval_slot_row(3, 1, 7, r, eval);
  EXPECT_EQ(slots,
            "3,7,2,12.500,-3.250,4096,1.500,9000.000,100,50,1,1;3,-0.125000,2.5e+06,0.75,actor\n");
  EXPECT_EQ(eval,
            "3,1,7,2,12.500,-3.250,4096,1.500,9000.000,100,50,1,1;3,-0.125000,2.5e+06,0.75,"
            "actor\n");
}

}  // namespace
}  // namespace skyweave
