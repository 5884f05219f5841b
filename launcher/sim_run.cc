#include "launcher/sim_run.h"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <vector>

#include "bs_agent/formation_service.h"
#include "common/io/csv.h"
#include "common/io/run_directory.h"
#include "common/io/summary.h"
#include "environment/environment.h"
#include "launcher/progress.h"
#include "uav_agent/scripted_policy.h"

namespace skyweave {

void run_sim(const Config& config, const SimOptions& options) {
  const Scenario& s = config.scenario;
  const int n = s.uavs.count;
  std::vector<std::unique_ptr<ScriptedPolicy>> policies;
  for (int id = 1; id <= n; ++id) {
    const auto& points =
        id <= static_cast<int>(config.waypoints.size()) ? config.waypoints[id - 1] : std::vector<Vec2>{};
    policies.push_back(make_scripted_policy(options.policy, s, id, points));
    if (!policies.back()) throw std::invalid_argument("unknown policy '" + options.policy + "'");
  }
  Environment env(s);
  FormationService bs(s);

  RunDirectory run(options.out_dir);
  run.write_file("config.yaml", to_yaml(config));
  auto episodes_csv = run.open_append("episodes.csv");
  auto slots_csv = run.open_append("slots.csv");
  episodes_csv.append(episodes_csv_header(n));
  slots_csv.append(slots_csv_header());

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  Progress progress(options.episodes);
  std::vector<EpisodeStats> episodes;
  std::vector<double> slot_us;
  std::vector<Action> actions(n);
  const std::vector<const char*> action_src(n, "script");
  long long slots = 0;
  std::string rows;
  for (int e = 0; e < options.episodes; ++e) {
    env.reset();
    bs.reset();
    for (auto& p : policies) p->reset();
    EpisodeStats stats = begin_episode(e, n);
    rows.clear();
    while (!env.episode_over()) {
      const auto t0 = Clock::now();
      const FormationDecision& decision = bs.decide(env.status_reports());
      env.apply_formation(decision.formation);
      for (int id = 1; id <= n; ++id) actions[id - 1] = policies[id - 1]->act(env.state().uav(id).position);
      env.step(actions);
      slot_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      // The first formation of an episode sets Phi up; changes are counted after it.
      record_slot(env.state(), decision.changed && env.state().slot > 1, stats);
      append_slot_rows(e, env.state(), decision.scores, action_src, rows);
      ++slots;
    }
    finish_episode(env.state(), stats);
    slots_csv.append(rows);
    std::string row;
    append_episode_row(stats, row);
    episodes_csv.append(row);
    episodes.push_back(stats);
    progress.episode_done(e + 1, slots, stats.reward_total());
  }

  RunSummary summary;
  summary.mode = "sim";
  summary.clock = config.clock.mode == ClockMode::kLockstep ? "lockstep" : "realtime";
  summary.uavs = n;
  summary.episodes = options.episodes;
  summary.seed = s.seed;
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  summary.slots = slots;
  summary.slot_latency_us = percentiles(std::move(slot_us));
  summary.rss_mb_max = peak_rss_mb();
  run.write_file("summary.json", summary_json(summary, episodes));
}

}  // namespace skyweave
