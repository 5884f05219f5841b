// eval_slots.csv end to end through `skyweave sim`: the slot rows of every evaluation episode,
// numbered as eval.csv numbers its evaluations, and summing to eval.csv's rewards.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

// The lines of a CSV after its header, each split into fields.
std::vector<std::vector<std::string>> rows(const std::string& csv, std::string* header = nullptr) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<std::vector<std::string>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f(1);
    for (char c : line) {
      if (c == ',') {
        f.emplace_back();
      } else {
        f.back().push_back(c);
      }
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::string key(int episode, int trial, int slot, int uav) {
  return std::to_string(episode) + "," + std::to_string(trial) + "," + std::to_string(slot) + "," +
         std::to_string(uav);
}

// 2 training episodes of 5 slots, 2 UAVs, an evaluation of 2 episodes after each: on the wire
// T0 E E T1 E E. Five slots of the paper's workload never complete an episode, so every episode
// has all its slots.
std::string small_run(const fs::path& out, const std::string& extra) {
  return "sim --config " + kPaper +
         " --uavs 2 --seed 5 --episodes 2 --algo layered --set episode.slots=5 "
         "--set learn.batch=4 --set learn.actor_hidden=[8] --set learn.critic_hidden=[8] " +
         extra + " --out " + out.string();
}

TEST(EvalSlotsCli, HoldsEverySlotOfEveryEvaluationEpisodeAndSumsToEvalCsv) {
  const fs::path dir = scratch("eval-slots");
  const auto r = run_skyweave(small_run(dir / "run", "--eval-every 1 --eval-episodes 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  std::string header;
  const auto evals = rows(read_file(dir / "run" / "eval_slots.csv"), &header);
  EXPECT_EQ(header,
            "episode,trial,slot,uav,x,y,buffer_bits,energy_j,battery_j,sensed_bits,sent_bits,"
            "next_hop,channels,reward,cost_c,balance_b,action_src");
  // eval.csv's `episode` is the training episodes done before the evaluation: 1 and 2. In each,
  // trial 0 then 1, each with slots 0..4 of UAVs 1 and 2: 2 x 2 x 5 x 2 = 40 rows.
  std::vector<std::string> got, want;
  for (const auto& f : evals) {
    ASSERT_EQ(f.size(), 17u);
    got.push_back(f[0] + "," + f[1] + "," + f[2] + "," + f[3]);
  }
  for (int e = 1; e <= 2; ++e) {
    for (int trial = 0; trial < 2; ++trial) {
      for (int t = 0; t < 5; ++t) {
        for (int u = 1; u <= 2; ++u) want.push_back(key(e, trial, t, u));
      }
    }
  }
  EXPECT_EQ(got, want);

  // A second computation of eval.csv's reward_total: the mean over the trials of each trial's sum
  // of R_i over its slots and UAVs. The 6-decimal rewards of 10 rows add at most 5e-6 of rounding.
  std::map<int, std::map<int, double>> reward;  // episode -> trial -> sum
  for (const auto& f : evals) reward[std::stoi(f[0])][std::stoi(f[1])] += std::stod(f[13]);
  const auto eval_rows = rows(read_file(dir / "run" / "eval.csv"));
  ASSERT_EQ(eval_rows.size(), 2u);
  for (const auto& f : eval_rows) {
    const int episode = std::stoi(f[0]);
    ASSERT_EQ(reward[episode].size(), 2u) << "episode " << episode;
    const double mean = (reward[episode][0] + reward[episode][1]) / 2;
    EXPECT_NEAR(mean, std::stod(f[1]), 1e-5) << "episode " << episode;
  }

  // slots.csv keeps the training episodes only: 0 and 1, 5 slots x 2 UAVs each.
  const auto training = rows(read_file(dir / "run" / "slots.csv"));
  ASSERT_EQ(training.size(), 2u * 5 * 2);
  EXPECT_EQ(training.front()[0], "0");
  EXPECT_EQ(training.back()[0], "1");
}

TEST(EvalSlotsCli, ARunWithoutEvaluationsHasNoEvalSlotsCsv) {
  const fs::path dir = scratch("eval-slots-none");
  const auto r = run_skyweave(small_run(dir / "run", ""));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "run" / "slots.csv"));
  EXPECT_FALSE(fs::exists(dir / "run" / "eval_slots.csv"));
  EXPECT_FALSE(fs::exists(dir / "run" / "eval.csv"));
}

}  // namespace
}  // namespace skyweave
