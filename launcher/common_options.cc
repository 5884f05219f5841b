#include "launcher/common_options.h"

#include <CLI/CLI.hpp>
#include <ctime>

#include "uav_agent/planners/registry.h"

namespace skyweave {

void add_config_options(CLI::App& cmd, ConfigArgs& a, const std::string& config_help,
                        const std::string& set_help) {
  cmd.add_option("--config", a.path, config_help);
  // No default shown: none are given unless given (an empty list would print as "[]").
  cmd.add_option("--set", a.sets, set_help)->default_str("");
}

void add_run_options(CLI::App& cmd, RunArgs& a) {
  add_config_options(cmd, a.config, "scenario YAML (default: the paper's defaults)",
                     "override a config key, KEY=VALUE (repeatable)");
  cmd.add_option("--seed", a.seed, "seed (overrides the config's `seed`)");
  cmd.add_option("--uavs", a.uavs, "number of UAVs (overrides `uavs.count`)");
  cmd.add_option("--episodes", a.episodes, "episodes to run")->check(CLI::PositiveNumber);
  cmd.add_option("--out", a.out, "run directory to write (default: runs/<command>-<time>)");
  cmd.add_option("--algo", a.algo, "none, bo, layered, joint or bo_maddpg (overrides learn.algo)");
  cmd.add_option("--eval-every", a.eval_every,
                 "evaluate after every K training episodes (overrides learn.eval_every)");
  cmd.add_option("--eval-episodes", a.eval_episodes,
                 "noise-free episodes per evaluation (overrides learn.eval_episodes)");
  cmd.add_option("--resume", a.resume,
                 "continue the training run in DIR from its last checkpoint (its own config.yaml; "
                 "--episodes only to change the run's length)")
      ->excludes(cmd.get_option("--config"))
      ->excludes(cmd.get_option("--set"))
      ->excludes(cmd.get_option("--out"));
}

void add_policy_option(CLI::App& cmd, std::string& policy) {
  cmd.add_option("--policy", policy, "scripted trajectory policy")
      ->check(CLI::IsMember(scripted_policy_names()));
}

void add_discovery_timeout_option(CLI::App& cmd, double& seconds) {
  cmd.add_option("--discovery-timeout", seconds, "seconds to wait for every process to be ready");
}

void add_restart_option(CLI::App& cmd, bool& restart_on_failure, const std::string& help) {
  cmd.add_option_function<std::string>(
         "--restart",
         [&restart_on_failure](const std::string& v) { restart_on_failure = v == "on-failure"; },
         help)
      ->check(CLI::IsMember({"on-failure", "never"}))
      ->default_str("on-failure");
}

Config read_config(const ConfigArgs& a) {
  if (a.path.empty()) return parse_config("{}", "<defaults>", a.sets);
  return load_config(a.path, a.sets);
}

Config read_run_config(const CLI::App& cmd, const RunArgs& a, std::optional<ResumePlan>& plan) {
  if (!a.resume.empty()) {
    const bool episodes_given = cmd.count("--episodes") > 0;
    plan = plan_resume(a.resume, episodes_given ? std::optional<int>(a.episodes) : std::nullopt);
    return plan->config;
  }
  // Options are overrides of their config keys, so config.yaml records them.
  ConfigArgs c = a.config;
  if (a.seed) c.sets.push_back("seed=" + std::to_string(*a.seed));
  if (a.uavs) c.sets.push_back("uavs.count=" + std::to_string(*a.uavs));
  if (a.algo) c.sets.push_back("learn.algo=" + *a.algo);
  if (a.eval_every) c.sets.push_back("learn.eval_every=" + std::to_string(*a.eval_every));
  if (a.eval_episodes) c.sets.push_back("learn.eval_episodes=" + std::to_string(*a.eval_episodes));
  return read_config(c);
}

std::string default_out(const char* command) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string("runs/") + command + "-" + stamp;
}

}  // namespace skyweave
