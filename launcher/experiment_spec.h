// Experiments as data: `experiments/NAME.yaml` describes one study (docs/commands.md,
// "skyweave experiment") and expands into its run list, the cross product of its variants and
// seeds. Parsing and expansion only: no file is written and nothing runs here.
//
//   description: one line            episodes: 60        seeds: 5 (default)
//   config: ../configs/paper.yaml    eval_every: 5       eval_episodes: 1
//   set: [KEY=VALUE, ...]            quick: {episodes, seeds, eval_every, eval_episodes, set, grid}
//   jobs: 5                          runs at a time unless --jobs says (default: the cores)
//   runs: [{name: bo_maddpg, algo: bo_maddpg, set: [...]}, {name: n, policy: nearest_gu}, ...]
//         a run entry may also give `command: swarm` (default sim) and its own `episodes`
//   figures: [fig5_convergence, ...]  (launcher/figures/figures.h: the tables and claims drawn)
//   grid: {KEY: [V1, V2, ...], ...}   every run entry crossed with every combination: the variant
//                                     NAME-V1-..., its set + KEY=V (the first key varying slowest)
//
// `config` is relative to the experiment file's folder. Every run gets the id VARIANT-sSEED
// (seeds 1..K) and the directory OUT/NAME/VARIANT-sSEED.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace skyweave {

// The launcher command a run is: `skyweave sim` (one process) or `skyweave swarm` (one process
// per role over Fast DDS; with clock.mode realtime the study of what real processes add).
enum class RunCommand { kSim, kSwarm };
const char* command_name(RunCommand c);

struct ExperimentVariant {
  std::string name;
  RunCommand command = RunCommand::kSim;
  std::optional<int> episodes;        // the entry's own training episodes (quick's win over it)
  std::optional<std::string> algo;    // learn.algo (--algo)
  std::optional<std::string> policy;  // a scripted policy (--policy), e.g. nearest_gu
  std::vector<std::string> sets;      // KEY=VALUE, applied after the experiment's
};

// The smoke version's overrides (`--quick`); unset fields keep the full version's values.
struct ExperimentQuick {
  std::optional<int> episodes;
  std::optional<int> seeds;
  std::optional<int> eval_every;
  std::optional<int> eval_episodes;
  std::vector<std::string> sets;  // applied after the experiment's `set`, before a variant's
  // quick.grid: the runs crossed with this grid instead of the experiment's `grid`.
  std::optional<std::vector<ExperimentVariant>> variants;
};

struct ExperimentSpec {
  std::string name;    // the file's stem
  std::string source;  // the file, for messages
  std::string description;
  std::string config;  // the scenario file as a path from the working directory; empty = defaults
  std::vector<std::string> sets;
  int episodes = 0;
  std::optional<int> eval_every;     // empty: the config's learn.eval_every
  std::optional<int> eval_episodes;  // empty: the config's learn.eval_episodes
  int seeds = 5;
  ExperimentQuick quick;
  std::vector<ExperimentVariant> variants;
  std::vector<std::string> figures;  // drawn by `skyweave experiment draw` (and after `run`)
  // Runs at a time when --jobs is not given: a realtime experiment's runs wait on the clock, not
  // on the CPU, so more of them than the cores fit.
  std::optional<int> jobs;
};

// One `skyweave sim` (or `swarm`) of an experiment.
struct ExperimentRun {
  std::string id;  // VARIANT-sSEED
  std::string variant;
  RunCommand command = RunCommand::kSim;
  std::uint64_t seed = 1;
  std::string config;  // empty: the defaults
  std::vector<std::string> sets;
  std::optional<std::string> algo;
  std::optional<std::string> policy;
  int episodes = 0;
  std::optional<int> eval_every;
  std::optional<int> eval_episodes;
  std::filesystem::path out;  // OUT/NAME/ID
};

struct ExpandOptions {
  std::optional<int> seeds;  // --seeds: overrides the file's (and the quick block's) count
  bool quick = false;
};

// Parses an experiment from YAML text. `source` names the file in messages, `name` is the
// experiment's name and `base_dir` the folder that `config` is relative to. Throws ConfigError
// "experiment error: SOURCE:LINE: KEY: what is wrong" for a bad, missing or unknown key.
ExperimentSpec parse_experiment(const std::string& yaml_text, const std::string& source,
                                const std::string& name, const std::filesystem::path& base_dir);

// Reads FILE (NAME = its stem). Throws ConfigError, also when FILE cannot be read.
ExperimentSpec load_experiment(const std::filesystem::path& file);

// Every DIR/*.yaml, sorted by name. Throws ConfigError when DIR is not a folder.
std::vector<ExperimentSpec> load_experiments(const std::filesystem::path& dir);

// The variants the run list is made of: the file's, or with `quick` and a quick.grid, those.
const std::vector<ExperimentVariant>& variants_of(const ExperimentSpec& spec, bool quick);

// The run list, seed by seed and in each seed the variants in file order, so that an interrupted
// experiment has every variant of its first seeds.
std::vector<ExperimentRun> expand(const ExperimentSpec& spec, const ExpandOptions& options,
                                  const std::filesystem::path& out);

// The arguments of `skyweave` for the run: sim|swarm [--config C] [--set KV]... [--algo A]
// [--policy P] --episodes N [--eval-every K] [--eval-episodes E] --seed S --out DIR.
std::vector<std::string> run_arguments(const ExperimentRun& run);

// `program` and `args` as one POSIX shell command line, quoting what needs it.
std::string shell_command(const std::string& program, const std::vector<std::string>& args);

}  // namespace skyweave
