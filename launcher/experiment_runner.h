// Running an experiment's run list (`skyweave experiment run`): J child `skyweave sim` (or `swarm`)
// processes at a time, skipping the runs already finished in the output folder, with progress on
// stderr; and the estimate of a run's wall time that `skyweave experiment list` prints.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "launcher/experiment_spec.h"

namespace skyweave {

// The run's configuration as its `skyweave sim` would resolve it. Throws ConfigError whose
// message names the experiment file and the run.
Config resolve_run_config(const ExperimentSpec& spec, const ExperimentRun& run);

// Measured `skyweave sim` slots per second (training and evaluation slots over wall time, start-up
// included) of one process on the 2-core development VM, by learn.algo (table in the .cc).
double sim_slots_per_second(Algo algo);

// Estimated wall time of one run alone: (training + evaluation episodes) x episode.slots /
// sim_slots_per_second, for a swarm at the lockstep swarm's measured share of the sim's pace plus
// its start-up, and a realtime swarm no faster than its clock (clock.slot_ms per slot). An upper
// bound on the slots: an episode that completes ends early.
double estimated_run_seconds(const Config& config, int episodes,
                             RunCommand command = RunCommand::kSim);

// A run directory is finished when its state.json (common/io/run_state.h) says complete, its
// summary.json has no `error` and counts as many episodes as its run.json (all written whole,
// summary.json and then state.json last, when the sim ends) and as `episodes`; finished with
// another length when the two agree on another count (e.g. a --quick run). A directory without
// state.json (of an older build) is judged by the rest alone. Absent: no directory. Running:
// another process runs it now (it holds the lock of state.json). Anything else (interrupted,
// failed) is partial.
enum class RunState { kAbsent, kPartial, kRunning, kFinished, kFinishedOtherLength };
RunState run_state(const std::filesystem::path& dir, int episodes);

// "runs/x is interrupted (skyweave sim, pid ...)": what a message says of an unfinished run.
std::string run_state_text(const std::filesystem::path& dir);

struct RunnerOptions {
  int jobs = 1;
  std::string program;  // the skyweave binary the children run
};

// Runs every run of `runs` that is not finished (a partial directory is removed first), `jobs`
// at a time. Throws std::invalid_argument, before running anything, when a run directory holds a
// finished run of another length (that is another experiment's result, not ours to remove) or a
// run another process is running.
// Each child's output goes to OUT/NAME/logs/ID.log (the run's parent folder).
// `estimates` (seconds, one per run) give the first line's estimate; the ETA after each run
// scales them by the pace of the runs finished so far. Progress on stderr. A failed run does not
// stop the others; SIGINT/SIGTERM stop the children.
enum class ExperimentOutcome { kAllFinished, kSomeFailed, kInterrupted };
ExperimentOutcome run_experiment(const std::string& name, const std::vector<ExperimentRun>& runs,
                                 const std::vector<double>& estimates,
                                 const RunnerOptions& options);

}  // namespace skyweave
