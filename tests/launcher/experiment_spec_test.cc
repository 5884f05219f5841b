// experiments/NAME.yaml: parsing, validation and the run list, from hand-written YAML.
#include "launcher/experiment_spec.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/io/config.h"

namespace skyweave {
namespace {

namespace fs = std::filesystem;

const char* kTwoVariants = R"(
description: two algorithms
config: ../configs/paper.yaml
set: [episode.slots=100]
episodes: 30
eval_every: 5
eval_episodes: 2
seeds: 3
quick:
  episodes: 4
  seeds: 2
  set: [episode.slots=20]
runs:
  - name: bo_maddpg
    algo: bo_maddpg
  - name: layered_buffer
    algo: layered
    set: [formation.strategy=buffer]
)";

ExperimentSpec parse(const std::string& text) {
  return parse_experiment(text, "experiments/study.yaml", "study", "experiments");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExperimentSpec, ParsesEveryKeyWithConfigRelativeToTheFile) {
  const ExperimentSpec s = parse(kTwoVariants);
  EXPECT_EQ(s.name, "study");
  EXPECT_EQ(s.description, "two algorithms");
  EXPECT_EQ(s.config, "configs/paper.yaml");  // experiments/../configs/paper.yaml
  EXPECT_EQ(s.sets, std::vector<std::string>{"episode.slots=100"});
  EXPECT_EQ(s.episodes, 30);
  EXPECT_EQ(s.eval_every, 5);
  EXPECT_EQ(s.eval_episodes, 2);
  EXPECT_EQ(s.seeds, 3);
  EXPECT_EQ(s.quick.episodes, 4);
  EXPECT_EQ(s.quick.seeds, 2);
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[1].name, "layered_buffer");
  EXPECT_EQ(s.variants[1].algo, "layered");
  EXPECT_EQ(s.variants[1].sets, std::vector<std::string>{"formation.strategy=buffer"});
}

TEST(ExperimentSpec, DefaultsToFiveSeedsAndTheConfigsOwnEvaluation) {
  const ExperimentSpec s = parse("description: d\nepisodes: 2\nruns: [{name: a}]\n");
  EXPECT_EQ(s.seeds, 5);
  EXPECT_FALSE(s.eval_every.has_value());
  EXPECT_TRUE(s.config.empty());
  // 1 variant x 5 seeds.
  EXPECT_EQ(expand(s, {}, "out").size(), 5u);
}

TEST(ExperimentSpec, ExpandsVariantsTimesSeedsSeedBySeed) {
  const auto runs = expand(parse(kTwoVariants), {}, "out");
  // 2 variants x 3 seeds = 6 runs, seed 1's variants first.
  ASSERT_EQ(runs.size(), 6u);
  const std::vector<std::string> ids{"bo_maddpg-s1",      "layered_buffer-s1", "bo_maddpg-s2",
                                     "layered_buffer-s2", "bo_maddpg-s3",      "layered_buffer-s3"};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(runs[i].id, ids[i]);
    EXPECT_EQ(runs[i].out, fs::path("out/study") / ids[i]);
  }
  EXPECT_EQ(runs[3].seed, 2u);
  EXPECT_EQ(runs[3].episodes, 30);
  // The experiment's set, then the variant's.
  EXPECT_EQ(runs[3].sets,
            (std::vector<std::string>{"episode.slots=100", "formation.strategy=buffer"}));
}

TEST(ExperimentSpec, QuickOverridesEpisodesAndSeedsAndAppliesItsSetBeforeTheVariants) {
  const auto runs = expand(parse(kTwoVariants), {.seeds = std::nullopt, .quick = true}, "out");
  ASSERT_EQ(runs.size(), 4u);  // 2 variants x quick's 2 seeds
  EXPECT_EQ(runs[1].id, "layered_buffer-s1");
  EXPECT_EQ(runs[1].episodes, 4);
  EXPECT_EQ(runs[1].eval_every, 5);  // not in quick: the full version's
  EXPECT_EQ(runs[1].sets, (std::vector<std::string>{"episode.slots=100", "episode.slots=20",
                                                    "formation.strategy=buffer"}));
  // --seeds wins over quick's seeds.
  EXPECT_EQ(expand(parse(kTwoVariants), {.seeds = 1, .quick = true}, "out").size(), 2u);
}

TEST(ExperimentSpec, RunArgumentsAreTheRunsCommandLine) {
  const auto runs = expand(parse(kTwoVariants), {}, "out");
  EXPECT_EQ(shell_command("skyweave", run_arguments(runs[1])),
            "skyweave sim --config configs/paper.yaml --set episode.slots=100 --set "
            "formation.strategy=buffer --algo layered --episodes 30 --eval-every 5 "
            "--eval-episodes 2 --seed 1 --out out/study/layered_buffer-s1");
}

TEST(ExperimentSpec, ARunEntryMayBeASwarmWithItsOwnEpisodesThatQuickOverrides) {
  const ExperimentSpec s = parse(
      "description: d\nepisodes: 20\njobs: 5\nquick: {episodes: 1}\nruns:\n"
      "  - {name: real, command: swarm, policy: nearest_gu, episodes: 3}\n"
      "  - {name: one, command: sim}\n");
  EXPECT_EQ(s.jobs, 5);
  const auto runs = expand(s, {.seeds = 1}, "out");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].command, RunCommand::kSwarm);
  EXPECT_EQ(runs[0].episodes, 3);
  EXPECT_EQ(runs[1].command, RunCommand::kSim);
  EXPECT_EQ(runs[1].episodes, 20);
  EXPECT_EQ(shell_command("skyweave", run_arguments(runs[0])),
            "skyweave swarm --policy nearest_gu --episodes 3 --seed 1 --out out/study/real-s1");
  EXPECT_EQ(expand(s, {.seeds = 1, .quick = true}, "out")[0].episodes, 1);
  EXPECT_EQ(error_of("description: d\nepisodes: 2\nruns: [{name: a, command: launch}]\n"),
            "experiment error: experiments/study.yaml:3: runs[0].command: unknown command "
            "'launch' (allowed: sim, swarm)");
}

TEST(ExperimentSpec, ShellCommandQuotesWhatTheShellWouldInterpret) {
  EXPECT_EQ(shell_command("skyweave", {"--set", "bs.position=[0, 0]", "it's"}),
            "skyweave --set 'bs.position=[0, 0]' 'it'\\''s'");
}

TEST(ExperimentSpec, UnknownKeyNamesTheFileTheLineAndTheKey) {
  EXPECT_EQ(error_of("description: d\nepisodes: 2\nsedes: 3\nruns: [{name: a}]\n"),
            "experiment error: experiments/study.yaml:3: sedes: unknown key (allowed: config, "
            "description, episodes, eval_episodes, eval_every, figures, grid, jobs, quick, runs, "
            "seeds, set)");
  EXPECT_EQ(error_of("description: d\nepisodes: 2\nruns:\n  - name: a\n    algorithm: bo\n"),
            "experiment error: experiments/study.yaml:5: runs[0].algorithm: unknown key "
            "(allowed: algo, command, episodes, name, policy, set)");
}

TEST(ExperimentSpec, BadValuesNameTheKey) {
  EXPECT_EQ(error_of("description: d\nruns: [{name: a}]\n"),
            "experiment error: experiments/study.yaml:1: episodes: missing (training episodes "
            "per run)");
  EXPECT_EQ(error_of("description: d\nepisodes: 0\nruns: [{name: a}]\n"),
            "experiment error: experiments/study.yaml:2: episodes: 0 is out of range (allowed: "
            ">= 1)");
  EXPECT_EQ(error_of("description: d\nepisodes: 2\nset: [slots]\nruns: [{name: a}]\n"),
            "experiment error: experiments/study.yaml:3: set[0]: 'slots' is not KEY=VALUE");
  EXPECT_EQ(error_of("description: d\nepisodes: 2\nruns: [{name: a}, {name: a}]\n"),
            "experiment error: experiments/study.yaml:3: runs[1].name: 'a' is used by an "
            "earlier run");
  EXPECT_EQ(error_of("description: d\nepisodes: 2\nruns: [{name: a b}]\n"),
            "experiment error: experiments/study.yaml:3: runs[0].name: 'a b' must be letters, "
            "digits, '_', '.' or '-'");
}

TEST(ExperimentSpec, GridCrossesEveryRunWithEveryCombination) {
  const ExperimentSpec s = parse(
      "description: d\nepisodes: 2\n"
      "grid:\n  formation.strategy: [eda_nf, non_coop]\n  bs.position: [[1000, 1000], [1500, "
      "1500]]\n"
      "runs: [{name: hover, set: [gus.count=4]}, {name: bo, algo: bo}]\n");
  // 2 runs x 2 strategies x 2 positions, the first grid key varying slowest within a run.
  std::vector<std::string> names;
  for (const auto& v : s.variants) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"hover-eda_nf-1000_1000", "hover-eda_nf-1500_1500",
                                             "hover-non_coop-1000_1000", "hover-non_coop-1500_1500",
                                             "bo-eda_nf-1000_1000", "bo-eda_nf-1500_1500",
                                             "bo-non_coop-1000_1000", "bo-non_coop-1500_1500"}));
  EXPECT_EQ(s.variants[3].sets,
            (std::vector<std::string>{"gus.count=4", "formation.strategy=non_coop",
                                      "bs.position=[1500, 1500]"}));
  EXPECT_EQ(s.variants[4].algo, "bo");
  EXPECT_EQ(parse("description: d\nepisodes: 1\nruns: [{name: n, policy: nearest_gu}]\n")
                .variants[0]
                .policy,
            "nearest_gu");
  EXPECT_NE(error_of("description: d\nepisodes: 1\nruns: [{name: n, policy: tsp}]\n")
                .find("runs[0].policy: unknown policy 'tsp' (allowed: "),
            std::string::npos);
  EXPECT_EQ(error_of("description: d\nepisodes: 2\ngrid:\n  seed: []\nruns: [{name: a}]\n"),
            "experiment error: experiments/study.yaml:4: grid.seed: must be a non-empty list of "
            "values");
  EXPECT_EQ(error_of("description: d\nepisodes: 2\ngrid:\n  gus.data_bits: [1e6, 1e6]\n"
                     "runs: [{name: a}]\n"),
            "experiment error: experiments/study.yaml:4: grid: two combinations give the variant "
            "name 'a-1e6'");
}

TEST(ExperimentSpec, QuickGridReplacesTheGridForTheQuickVersion) {
  const ExperimentSpec s = parse(
      "description: d\nepisodes: 2\ngrid: {uavs.count: [3, 6, 9]}\n"
      "quick: {seeds: 1, grid: {uavs.count: [3]}}\nruns: [{name: a}]\n");
  ASSERT_EQ(s.variants.size(), 3u);
  const auto quick = expand(s, {.seeds = std::nullopt, .quick = true}, "out");
  ASSERT_EQ(quick.size(), 1u);  // 1 quick seed x 1 quick combination
  EXPECT_EQ(quick[0].id, "a-3-s1");
  EXPECT_EQ(quick[0].sets, std::vector<std::string>{"uavs.count=3"});
  EXPECT_EQ(expand(s, {}, "out").size(), 15u);  // the full version: 5 seeds x 3
}

TEST(ExperimentSpec, FiguresAreNamesOfTheFigureRegistry) {
  EXPECT_EQ(parse("description: d\nepisodes: 2\nfigures: [fig5_convergence, fig7_costs]\n"
                  "runs: [{name: a}]\n")
                .figures,
            (std::vector<std::string>{"fig5_convergence", "fig7_costs"}));
  EXPECT_EQ(error_of("description: d\nepisodes: 2\nfigures: [fig5]\nruns: [{name: a}]\n"),
            "experiment error: experiments/study.yaml:3: figures[0]: unknown figure 'fig5' "
            "(allowed: fig3_trajectories, fig4_sensed, fig5_convergence, fig6_formation, "
            "fig7_costs, fig8_strategies, fig9_completion, regime_map, latency_study, "
            "swarm_overhead)");
}

}  // namespace
}  // namespace skyweave
