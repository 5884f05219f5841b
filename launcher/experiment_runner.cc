#include "launcher/experiment_runner.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "common/io/run_state.h"
#include "common/protocol/episode_schedule.h"
#include "launcher/supervisor.h"

namespace skyweave {

Config resolve_run_config(const ExperimentSpec& spec, const ExperimentRun& run) {
  std::vector<std::string> sets = run.sets;
  if (run.algo) sets.push_back("learn.algo=" + *run.algo);
  if (run.eval_every) sets.push_back("learn.eval_every=" + std::to_string(*run.eval_every));
  if (run.eval_episodes)
    sets.push_back("learn.eval_episodes=" + std::to_string(*run.eval_episodes));
  sets.push_back("seed=" + std::to_string(run.seed));
  try {
    if (run.config.empty()) return parse_config("{}", "<defaults>", sets);
    return load_config(run.config, sets);
  } catch (const ConfigError& e) {
    throw ConfigError(spec.source + ": run " + run.id + ": " + e.what());
  }
}

double sim_slots_per_second(Algo algo) {
  // Measured on the 2-core development VM (another build running beside it, load about 1.7):
  // `skyweave sim --config configs/paper.yaml --algo A --episodes 30 --eval-every 5` (N = 3,
  // 200-slot episodes, default learn.*), (30 + 6) x 200 slots over the sim's wall time. Two
  // bo_maddpg sims at a time each ran as fast as one alone (752 vs 738 slots/s over 10 episodes),
  // so `list` divides by min(cores, runs). `none` (hover) from 10 episodes: 0.04 s in all.
  switch (algo) {
    case Algo::kNone:
      return 50000.0;
    case Algo::kBo:
      return 2400.0;  // 2377 measured
    case Algo::kLayered:
      return 750.0;  // 765
    case Algo::kJoint:
      return 750.0;  // 767
    case Algo::kBoMaddpg:
      return 650.0;  // 671
  }
  return 650.0;
}

double estimated_run_seconds(const Config& config, int episodes, RunCommand command) {
  const EpisodeSchedule schedule(episodes, config.learn);
  const double slots = static_cast<double>(schedule.total()) * config.scenario.episode_slots;
  const double sim = slots / sim_slots_per_second(config.learn.algo);
  if (command == RunCommand::kSim) return sim;  // sim's realtime clock is virtual
  // Measured on the same VM: a bo_maddpg swarm (N = 3, lockstep) steps at 0.62 of the sim's pace;
  // N + 3 processes discover each other in 3-6 s.
  const double startup = 3.0 + 0.1 * config.scenario.uavs.count;
  const double paced =
      config.clock.mode == ClockMode::kRealtime ? slots * config.clock.slot_ms / 1000.0 : 0.0;
  return startup + std::max(sim / 0.62, paced);
}

namespace {

std::optional<nlohmann::json> read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::string minutes_seconds(double s) {
  const long t = std::max(0L, static_cast<long>(s + 0.5));
  return fmt::format("{:02d}:{:02d}", t / 60, t % 60);
}

}  // namespace

std::string run_state_text(const std::filesystem::path& dir) {
  try {
    const RunStateRecord state = read_run_state(dir);
    if (state.status != RunStatus::kUnmarked) return describe_run_state(dir, state);
  } catch (const std::runtime_error& e) {
    return dir.string() + " is not finished (" + e.what() + ")";
  }
  return dir.string() + " is not finished (no summary.json of all its episodes)";
}

RunState run_state(const std::filesystem::path& dir, int episodes) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return RunState::kAbsent;
  RunStatus status = RunStatus::kUnmarked;
  try {
    status = read_run_state(dir).status;
  } catch (const std::runtime_error&) {
    return RunState::kPartial;  // a state.json that is no run state: nothing to trust
  }
  if (status == RunStatus::kRunning) return RunState::kRunning;
  // Unmarked: a directory of a build before state.json, judged by its summary alone.
  if (status != RunStatus::kComplete && status != RunStatus::kUnmarked) return RunState::kPartial;
  const auto summary = read_json(dir / "summary.json");
  const auto run = read_json(dir / "run.json");
  if (!summary || !run || !summary->is_object() || !run->is_object()) return RunState::kPartial;
  if (summary->contains("error")) return RunState::kPartial;
  const auto count = [](const nlohmann::json& j) {
    const auto it = j.find("episodes");
    return it != j.end() && it->is_number_integer() ? it->get<int>() : -1;
  };
  if (count(*summary) != count(*run) || count(*run) < 1) return RunState::kPartial;
  return count(*run) == episodes ? RunState::kFinished : RunState::kFinishedOtherLength;
}

ExperimentOutcome run_experiment(const std::string& name, const std::vector<ExperimentRun>& runs,
                                 const std::vector<double>& estimates,
                                 const RunnerOptions& options) {
  const int total = static_cast<int>(runs.size());
  for (const auto& run : runs) {
    const RunState state = run_state(run.out, run.episodes);
    if (state == RunState::kRunning) {
      throw std::invalid_argument("experiment error: " + run_state_text(run.out) +
                                  ": another process runs it (wait for it or give another --out)");
    }
    if (state == RunState::kFinishedOtherLength) {
      throw std::invalid_argument("experiment error: " + run.out.string() +
                                  " holds a finished run of another number of episodes than " +
                                  std::to_string(run.episodes) +
                                  " (--quick and the full version need different --out)");
    }
  }
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunState state = run_state(runs[i].out, runs[i].episodes);
    if (state == RunState::kFinished) continue;
    if (state == RunState::kPartial) {
      spdlog::info("{}: {}: removing it to redo it", name, run_state_text(runs[i].out));
      std::filesystem::remove_all(runs[i].out);
    }
    todo.push_back(i);
  }
  int done = total - static_cast<int>(todo.size());
  double estimate = 0;
  for (std::size_t i : todo) estimate += estimates[i];
  estimate /= std::max(1, std::min(options.jobs, static_cast<int>(todo.size())));
  spdlog::info("{}: {} runs, {} finished already, {} to run, {} at a time, estimated {}", name,
               total, done, todo.size(), options.jobs, minutes_seconds(estimate));

  struct Running {
    std::size_t index;
    std::unique_ptr<Supervisor> child;
    std::chrono::steady_clock::time_point start;
  };
  std::vector<Running> running;
  InterruptFlag interrupt;
  std::size_t next = 0;
  int failed = 0;
  // Seconds the runs finished here took, and what the table estimated for them.
  double took_sum = 0, estimated_sum = 0;
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  // The estimates scaled by how fast the finished runs went, what the running ones have done
  // taken off, spread over the jobs.
  const auto eta = [&] {
    const double pace = estimated_sum > 0 ? took_sum / estimated_sum : 1.0;
    double work = 0;
    int left = 0;
    for (const auto& r : running) {
      work += std::max(0.0, pace * estimates[r.index] - seconds_since(r.start));
      ++left;
    }
    for (std::size_t k = next; k < todo.size(); ++k, ++left) work += pace * estimates[todo[k]];
    return left > 0 ? work / std::min(options.jobs, left) : 0.0;
  };

  while (next < todo.size() || !running.empty()) {
    if (interrupt.requested()) {
      for (auto& r : running) r.child->stop_all();
      spdlog::error("{}: interrupted by {}: {} of {} runs finished; run again to resume", name,
                    signal_name(interrupt.signal_number()), done, total);
      return ExperimentOutcome::kInterrupted;
    }
    while (next < todo.size() && static_cast<int>(running.size()) < options.jobs) {
      const ExperimentRun& run = runs[todo[next]];
      const std::filesystem::path log_dir = run.out.parent_path() / "logs";
      std::filesystem::create_directories(log_dir);
      const std::string log = (log_dir / (run.id + ".log")).string();
      std::filesystem::remove(log);
      std::vector<std::string> argv{options.program};
      for (auto& a : run_arguments(run)) argv.push_back(a);
      auto child = std::make_unique<Supervisor>(std::vector<ChildSpec>{{run.id, argv, {}, log}});
      child->start();
      running.push_back({todo[next], std::move(child), std::chrono::steady_clock::now()});
      ++next;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (auto it = running.begin(); it != running.end();) {
      const auto failure = it->child->poll();
      if (!failure && !it->child->all_exited_ok()) {
        ++it;
        continue;
      }
      const ExperimentRun& run = runs[it->index];
      const double took = seconds_since(it->start);
      took_sum += took;
      estimated_sum += estimates[it->index];
      if (failure || run_state(run.out, run.episodes) != RunState::kFinished) {
        ++failed;
        spdlog::error("{}: {} failed ({}); see {}/logs/{}.log", name, run.id,
                      failure ? *failure : "no finished summary.json",
                      run.out.parent_path().string(), run.id);
      } else {
        ++done;
      }
      it = running.erase(it);
      spdlog::info("{}: {}/{} runs done, {} failed: {} took {:.1f} s, ETA {}", name, done, total,
                   failed, run.id, took, minutes_seconds(eta()));
    }
  }
  return failed == 0 && done == total ? ExperimentOutcome::kAllFinished
                                      : ExperimentOutcome::kSomeFailed;
}

}  // namespace skyweave
