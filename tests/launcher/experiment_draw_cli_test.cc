// The quick versions of every experiment of experiments/, run and drawn end to end: every figure's
// tables hold numbers, every claim has a verdict, every picture is a PNG. Whether a claim holds
// is not tested here (2 seeds of 2 short episodes decide nothing); docs/results.md is the answer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "launcher/figures/run_table.h"
#include "launcher/python.h"
#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::read_file;
using testing::run_skyweave;
using testing::scratch;
namespace fs = std::filesystem;

const std::string kExperiments = std::string(SKYWEAVE_SOURCE_DIR) + "/experiments";

// What each experiment of experiments/ draws: its figures and their tables (docs/results.md).
const std::map<std::string, std::vector<std::string>> kTables = {
    {"fig3_trajectories",
     {"fig3_paths.csv", "fig3_scene.csv", "fig3_metrics.csv", "fig4_sensed.csv",
      "fig4_cumulative.csv", "claims.csv"}},
    {"fig5_convergence",
     {"fig5_reward.csv", "fig5_variance.csv", "fig5_metrics.csv", "claims.csv"}},
    {"fig6_formation",
     {"fig6_paths.csv", "fig6_metrics.csv", "fig7_costs.csv", "fig7_metrics.csv"}},
    {"fig8_strategies",
     {"fig8_reward.csv", "fig8_max_buffer.csv", "fig8_metrics.csv", "claims.csv"}},
    {"fig8_bs_reward",
     {"fig8_reward.csv", "fig8_max_buffer.csv", "fig8_metrics.csv", "claims.csv"}},
    {"fig9_completion", {"fig9_completion.csv", "fig9_remaining.csv", "claims.csv"}},
    {"regime_sweep", {"regime_completion.csv", "regime_eda_vs_non_coop.csv"}},
    {"latency_study",
     {"latency_reward.csv", "latency_curves.csv", "latency_completion.csv", "latency_tests.csv"}},
    {"swarm_overhead", {"overhead_topics.csv", "overhead.csv"}},
};
const std::map<std::string, std::vector<std::string>> kPictures = {
    {"fig3_trajectories", {"fig3_trajectories", "fig4_sensed"}},
    {"fig5_convergence", {"fig5_convergence"}},
    {"fig6_formation", {"fig6_formation", "fig7_costs"}},
    {"fig8_strategies", {"fig8_strategies"}},
    {"fig8_bs_reward", {"fig8_strategies"}},
    {"fig9_completion", {"fig9_completion"}},
    {"regime_sweep", {"regime_map"}},
    {"latency_study", {"latency_study"}},
    {"swarm_overhead", {"swarm_overhead"}},
};

bool matplotlib() {
  return std::system(("'" + plot_python() + "' -c 'import matplotlib' >/dev/null 2>&1").c_str()) ==
         0;
}

// Every row has at least one finite number: a table of numbers, not of empty cells.
void expect_numbers(const fs::path& file) {
  ASSERT_GT(RunTable::read(file).rows(), 0u) << file;  // also: every row has the header's cells
  std::istringstream lines(read_file(file));
  std::string line;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) {
    bool any = false;
    std::istringstream cells(line);
    std::string c;
    while (std::getline(cells, c, ',')) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      any = any || (!c.empty() && end == c.c_str() + c.size() && std::isfinite(v));
    }
    EXPECT_TRUE(any) << file << ": " << line;
  }
}

TEST(ExperimentDraw, EveryQuickExperimentDrawsItsTablesClaimsAndPictures) {
  const fs::path out = scratch("experiment-draw-all");
  const bool pictures = matplotlib();
  const auto r = run_skyweave("experiment run all --quick --jobs 2 --dir " + kExperiments +
                              " --out " + out.string() + (pictures ? "" : " --tables-only"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::set<std::string> claims;
  for (const auto& [experiment, tables] : kTables) {
    const fs::path root = out / experiment;
    EXPECT_TRUE(fs::exists(root / "report.md")) << experiment;
    for (const std::string& table : tables) expect_numbers(root / "tables" / table);
    if (fs::exists(root / "tables" / "claims.csv")) {
      const RunTable c = RunTable::read(root / "tables" / "claims.csv");
      for (std::size_t i = 0; i < c.rows(); ++i) {
        claims.insert(c.text(i, "claim"));
        const std::string v = c.text(i, "verdict");
        EXPECT_TRUE(v == "holds" || v == "holds partly" || v == "does not hold") << v;
        const double p = c.number(i, "welch_p"), u = c.number(i, "mw_p");
        // Welch is undefined (NaN) only when a side has one seed; here both have 2.
        EXPECT_TRUE(p >= 0 && p <= 1) << experiment << " row " << i << ": " << p;
        EXPECT_TRUE(u >= 0 && u <= 1) << experiment << " row " << i << ": " << u;
      }
    }
    if (!pictures) continue;
    for (const std::string& picture : kPictures.at(experiment)) {
      const std::string png = read_file(root / "figures" / (picture + ".png"));
      EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << picture;
    }
  }
  // Per stepped slot, every UAV writes one action and the env no slot start (lockstep): the
  // per-slot division of the swarm's topic counts, whatever N.
  const RunTable topics = RunTable::read(out / "swarm_overhead" / "tables" / "overhead_topics.csv");
  int checked = 0;
  for (std::size_t i = 0; i < topics.rows(); ++i) {
    const std::string& topic = topics.text(i, "topic");
    if (topic == "skyweave/action") {
      EXPECT_DOUBLE_EQ(topics.number(i, "messages_per_slot"), topics.number(i, "uavs"));
      ++checked;
    }
    EXPECT_NE(topic, "skyweave/slot") << "a lockstep slot has no slot start";
  }
  EXPECT_GT(checked, 0);
  // The swarm measured its UAVs' decisions in wall time (sim's virtual clock cannot).
  const RunTable overhead = RunTable::read(out / "swarm_overhead" / "tables" / "overhead.csv");
  ASSERT_GT(overhead.rows(), 0u);
  for (std::size_t i = 0; i < overhead.rows(); ++i) {
    EXPECT_GT(overhead.number(i, "planner_us_p50"), 0);
  }
  for (const std::string claim : {"C1", "C2 (learning reward)", "C2 (completion)",
                                  "C2 (gap grows with the workload)", "C3"}) {
    EXPECT_TRUE(claims.contains(claim)) << claim;
  }
  if (!pictures) GTEST_SKIP() << "no matplotlib: tables checked, pictures not drawn";
}

TEST(ExperimentDraw, DrawsFromTheFinishedRunsOnly) {
  // fig6_formation's quick version: 2 seeds of one variant. With the second seed's summary gone,
  // draw rests on seed 1 alone and says so.
  const fs::path out = scratch("experiment-draw-partial");
  const std::string args =
      "fig6_formation --quick --dir " + kExperiments + " --out " + out.string() + " --tables-only";
  ASSERT_EQ(run_skyweave("experiment run " + args).exit_code, 0);
  fs::remove(out / "fig6_formation" / "bo_maddpg-s2" / "summary.json");
  const auto r = run_skyweave("experiment draw " + args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 of 2 runs finished"), std::string::npos) << r.output;
  const RunTable m = RunTable::read(out / "fig6_formation" / "tables" / "fig6_metrics.csv");
  ASSERT_EQ(m.rows(), 1u);
  EXPECT_EQ(m.text(0, "seed"), "1");
}

}  // namespace
}  // namespace skyweave
