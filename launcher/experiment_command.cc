#include "launcher/experiment_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "launcher/experiment_draw.h"
#include "launcher/experiment_runner.h"
#include "launcher/experiment_spec.h"

namespace skyweave {
namespace {

struct Args {
  std::string dir = "experiments";
  std::string name;
  std::optional<int> seeds;
  bool quick = false;
  std::optional<int> jobs;  // empty: the experiment's `jobs`, else the cores
  std::string out;
  bool tables_only = false;
};

// The experiments NAME names (`all`: every one in the folder).
std::vector<ExperimentSpec> selected(const Args& a) {
  if (a.name == "all") return load_experiments(a.dir);
  const std::filesystem::path file = std::filesystem::path(a.dir) / (a.name + ".yaml");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    std::string names;
    for (const auto& s : load_experiments(a.dir)) names += (names.empty() ? "" : ", ") + s.name;
    throw std::invalid_argument("experiment error: no experiment " + a.name + " (" + file.string() +
                                "); experiments in " + a.dir + ": " + names + ", or all");
  }
  return {load_experiment(file)};
}

// Every run's configuration resolved, so a bad key fails before anything runs; with the
// estimate of each run.
std::vector<double> estimates(const ExperimentSpec& spec, const std::vector<ExperimentRun>& runs) {
  std::vector<double> out;
  for (const auto& run : runs) {
    out.push_back(estimated_run_seconds(resolve_run_config(spec, run), run.episodes, run.command));
  }
  return out;
}

std::string duration(double s) {
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.0f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

void add_selection_options(CLI::App& cmd, Args& a, bool with_name) {
  cmd.add_option("--dir", a.dir, "folder of the experiment files")->capture_default_str();
  if (with_name) {
    cmd.add_option("name", a.name, "an experiment (the file NAME.yaml in --dir) or all")
        ->required();
  }
  cmd.add_option("--seeds", a.seeds, "seeds 1..K (overrides the file's `seeds` and quick's)")
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--quick", a.quick, "the smoke version: the file's `quick` overrides");
}

int cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// Runs at a time: --jobs, else the experiment's `jobs`, else the cores.
int jobs_for(const ExperimentSpec& spec, const Args& a) {
  return a.jobs.value_or(spec.jobs.value_or(cores()));
}

int list(const Args& a) {
  for (const ExperimentSpec& spec : load_experiments(a.dir)) {
    const auto runs = expand(spec, {a.seeds, a.quick}, "out");
    double serial = 0;
    for (double s : estimates(spec, runs)) serial += s;
    const int jobs = std::min(jobs_for(spec, a), static_cast<int>(runs.size()));
    std::cout << fmt::format("{}  {} runs  est. {} on {} jobs ({} serial)  {}\n", spec.name,
                             runs.size(), duration(serial / jobs), jobs, duration(serial),
                             spec.description);
  }
  return 0;
}

int plan(const Args& a) {
  for (const ExperimentSpec& spec : selected(a)) {
    const auto runs = expand(spec, {a.seeds, a.quick}, a.out);
    estimates(spec, runs);  // validates every run's configuration
    for (const auto& run : runs) std::cout << shell_command("skyweave", run_arguments(run)) << "\n";
  }
  return 0;
}

int run(const Args& a) {
  const std::string program = std::filesystem::canonical("/proc/self/exe").string();
  bool all_finished = true;
  // Every experiment validated before the first run starts.
  const auto specs = selected(a);
  std::vector<std::vector<ExperimentRun>> run_lists;
  std::vector<std::vector<double>> estimate_lists;
  for (const auto& spec : specs) {
    run_lists.push_back(expand(spec, {a.seeds, a.quick}, a.out));
    estimate_lists.push_back(estimates(spec, run_lists.back()));
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const ExperimentOutcome outcome = run_experiment(specs[i].name, run_lists[i], estimate_lists[i],
                                                     {jobs_for(specs[i], a), program});
    if (outcome != ExperimentOutcome::kAllFinished) all_finished = false;
    if (outcome == ExperimentOutcome::kInterrupted) break;
    // A failed run leaves the others drawn; its figure says how many runs it rests on.
    if (draw_experiment(specs[i], run_lists[i], a.out, {!a.tables_only}) != 0) {
      all_finished = false;
    }
  }
  return all_finished ? 0 : 1;
}

int draw(const Args& a) {
  int status = 0;
  for (const ExperimentSpec& spec : selected(a)) {
    const auto runs = expand(spec, {a.seeds, a.quick}, a.out);
    if (draw_experiment(spec, runs, a.out, {!a.tables_only}) != 0) status = 1;
  }
  return status;
}

}  // namespace

void add_experiment(CLI::App& app, Commands& commands) {
  CLI::App* experiment = app.add_subcommand(
      "experiment",
      "the studies of experiments/NAME.yaml: each a list of variants x seeds, run by skyweave sim "
      "or swarm");
  experiment->require_subcommand(1);

  auto list_args = std::make_shared<Args>();
  CLI::App* list_cmd = experiment->add_subcommand(
      "list", "one line per experiment: name, runs, estimated wall time, description");
  add_selection_options(*list_cmd, *list_args, false);
  commands.add(list_cmd, [list_args] { return list(*list_args); });

  auto plan_args = std::make_shared<Args>();
  CLI::App* plan_cmd = experiment->add_subcommand(
      "plan",
      "print each run as one `skyweave sim` (or swarm) command line (GNU parallel, job arrays)");
  add_selection_options(*plan_cmd, *plan_args, true);
  plan_cmd->add_option("--out", plan_args->out, "output folder: runs go to OUT/NAME/VARIANT-sSEED")
      ->required();
  commands.add(plan_cmd, [plan_args] { return plan(*plan_args); });

  auto run_args = std::make_shared<Args>();
  CLI::App* run_cmd = experiment->add_subcommand(
      "run", "run every run not finished yet in OUT, J at a time; exit 0 when all are finished");
  add_selection_options(*run_cmd, *run_args, true);
  run_cmd->add_option("--out", run_args->out, "output folder: runs go to OUT/NAME/VARIANT-sSEED")
      ->required();
  run_cmd
      ->add_option("--jobs", run_args->jobs,
                   "runs at a time (default: the experiment's `jobs`, else the cores)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_flag("--tables-only", run_args->tables_only,
                    "draw the tables and report.md, no pictures (no Python)");
  commands.add(run_cmd, [run_args] { return run(*run_args); });

  auto draw_args = std::make_shared<Args>();
  CLI::App* draw_cmd = experiment->add_subcommand("draw",
                                                  "the figures' tables, claims and pictures from "
                                                  "the runs finished in OUT (OUT/NAME/report.md)");
  add_selection_options(*draw_cmd, *draw_args, true);
  draw_cmd->add_option("--out", draw_args->out, "the output folder the runs were written to")
      ->required();
  draw_cmd->add_flag("--tables-only", draw_args->tables_only,
                     "the tables and report.md, no pictures (no Python)");
  commands.add(draw_cmd, [draw_args] { return draw(*draw_args); });
}

}  // namespace skyweave
