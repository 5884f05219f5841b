// A UAV lost over real processes (docs/protocol.md "Clocks"): in a realtime swarm of scripted
// `random` UAVs, each starting above a GU with 1 Gbit (so that there are bits aboard to strand),
// uav 2 is killed with SIGKILL and kept down 2 s (--restart-delay 2) before the launcher starts
// it again. The run completes; summary.json's lost_uav_slots and
// stranded_bits_max are what the rule gives on slots.csv's own rows (a missed action is an
// action_src `hover` row, the policy's are `script`); and every slot of slots.csv conserves the
// bits of every UAV: buffer(t) - buffer(t-1) = sensed - sent + the bits sent to it.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/app/journaled_role.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::read_file;
using testing::scratch;
namespace fs = std::filesystem;

struct Row {
  int episode, slot, uav;
  std::int64_t buffer, sensed, sent;
  int next_hop;
  std::string action_src;
};

std::vector<Row> read_slots(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> column;
  {
    std::istringstream header(line);
    std::size_t i = 0;
    for (std::string name; std::getline(header, name, ',');) column[name] = i++;
  }
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    auto at = [&](const char* name) { return cells.at(column.at(name)); };
    rows.push_back({std::stoi(at("episode")), std::stoi(at("slot")), std::stoi(at("uav")),
                    std::stoll(at("buffer_bits")), std::stoll(at("sensed_bits")),
                    std::stoll(at("sent_bits")), std::stoi(at("next_hop")), at("action_src")});
  }
  return rows;
}

TEST(LostUav, AKilledUavIsLostWhileAwayAndNoBitIsDestroyed) {
  constexpr int kUavs = 3, kSlots = 80, kLostAfter = 3;  // ceil(300 ms / 100 ms)
  const fs::path dir = scratch("lost-uav"), run = dir / "run";
  testing::write_file(dir / "lost.yaml",
                      "uavs:\n  count: 3\n  start: [[-500, -500], [0, 0], [500, -500]]\n"
                      "gus:\n  positions: [[-500, -500], [0, 0], [500, -500]]\n"
                      "  data_bits: 1e9\nepisode:\n  slots: " +
                          std::to_string(kSlots) +
                          "\nclock:\n  mode: realtime\n  slot_ms: 100\n  lost_ms: 300\n");
  testing::CommandResult swarm;
  std::thread launcher([&] {
    swarm = testing::run_skyweave(
        "swarm --config " + (dir / "lost.yaml").string() +
        " --episodes 2 --policy random --seed 3 --restart-delay 2 --out " + run.string());
  });
  // Killed once its journal is at episode 0, slot 20: 2 s away is some 20 slots of 100 ms.
  const fs::path journal = run / "journal" / "uav-2.journal";
  bool reached = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!reached && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    try {
      const auto at = journal_position(journal);
      reached = at && (at->episode > 0 || at->slot >= 20);
    } catch (const std::exception&) {
      // A record being written: read again.
    }
  }
  const std::vector<pid_t> found =
      testing::role_processes_with("--journal " + journal.string() + " ");
  const pid_t victim = found.size() == 1 ? found.front() : 0;
  if (reached && victim > 0) ::kill(victim, SIGKILL);
  launcher.join();
  ASSERT_TRUE(reached) << swarm.output;
  ASSERT_GT(victim, 0);
  ASSERT_EQ(swarm.exit_code, 0) << swarm.output;

  const std::vector<Row> rows = read_slots(run / "slots.csv");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(2 * kSlots * kUavs));
  // The lost rule over the rows, in order (the count of missed slots runs across episodes), and
  // the bits aboard lost UAVs at each slot's end.
  std::vector<int> missed_in_a_row(kUavs + 1, 0);
  std::uint64_t lost_uav_slots = 0;
  std::int64_t stranded_max = 0;
  std::map<std::pair<int, int>, std::int64_t> stranded;  // (episode, slot) -> bits
  for (const Row& r : rows) {
    missed_in_a_row[r.uav] = r.action_src == "hover" ? missed_in_a_row[r.uav] + 1 : 0;
    if (missed_in_a_row[r.uav] < kLostAfter) continue;
    ++lost_uav_slots;
    EXPECT_EQ(r.sensed, 0) << "uav " << r.uav << " slot " << r.slot;
    EXPECT_EQ(r.sent, 0) << "uav " << r.uav << " slot " << r.slot;
    stranded_max = std::max(stranded_max, stranded[{r.episode, r.slot}] += r.buffer);
  }
  const auto summary = nlohmann::json::parse(read_file(run / "summary.json"));
  // Away 2 s and more: at least 20 missed slots, of which the first 2 are not yet lost.
  EXPECT_GE(summary.at("lost_uav_slots").get<std::uint64_t>(), 18u) << summary.dump(2);
  EXPECT_EQ(summary.at("lost_uav_slots").get<std::uint64_t>(), lost_uav_slots);
  EXPECT_EQ(summary.at("stranded_bits_max").get<std::int64_t>(), stranded_max);
  EXPECT_GT(stranded_max, 0);  // it was sensing when it died: its bits waited aboard
  ASSERT_EQ(summary.at("restarts").size(), 1u) << summary.dump(2);
  EXPECT_EQ(summary["restarts"][0].at("role"), "uav 2");

  // Conservation, UAV by UAV and slot by slot: each episode starts with empty buffers.
  std::map<std::pair<int, int>, std::int64_t> received;  // (episode * kSlots + slot, uav)
  for (const Row& r : rows) {
    if (r.next_hop != 0) received[{r.episode * kSlots + r.slot, r.next_hop}] += r.sent;
  }
  std::vector<std::int64_t> buffer(kUavs + 1, 0);
  for (const Row& r : rows) {
    if (r.slot == 0) buffer[r.uav] = 0;
    const std::int64_t in = received[{r.episode * kSlots + r.slot, r.uav}];
    EXPECT_EQ(r.buffer - buffer[r.uav], r.sensed - r.sent + in)
        << "episode " << r.episode << " slot " << r.slot << " uav " << r.uav;
    buffer[r.uav] = r.buffer;
  }
}

}  // namespace
}  // namespace skyweave
