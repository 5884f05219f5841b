// The options that the launcher's commands share, declared once; how they become a Config.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "launcher/resume.h"

namespace CLI {
class App;
}

namespace skyweave {

// --config and --set: every command that reads a configuration. The help texts are the command's.
struct ConfigArgs {
  std::string path;  // empty: the paper's defaults
  std::vector<std::string> sets;
};
void add_config_options(CLI::App& cmd, ConfigArgs& a, const std::string& config_help,
                        const std::string& set_help);

// The options of a run command (sim, swarm; docs/outputs.md: the run is repeatable from them).
struct RunArgs {
  ConfigArgs config;
  std::optional<std::uint64_t> seed;
  std::optional<int> uavs;
  int episodes = 1;
  std::string out;
  std::optional<std::string> algo;   // learn.algo
  std::optional<int> eval_every;     // learn.eval_every
  std::optional<int> eval_episodes;  // learn.eval_episodes
  std::string resume;                // a run directory to continue
};
void add_run_options(CLI::App& cmd, RunArgs& a);

// --policy: the scripted trajectory policy of sim, swarm and bench swarm.
void add_policy_option(CLI::App& cmd, std::string& policy);
// --discovery-timeout: the processes of swarm and collect.
void add_discovery_timeout_option(CLI::App& cmd, double& seconds);
// --restart on-failure|never (default on-failure) of swarm, bench swarm and bench train: whether
// a role process that dies is started again; `help` says what it means for the command.
void add_restart_option(CLI::App& cmd, bool& restart_on_failure, const std::string& help);

// The configuration: the defaults or a.path, with a.sets applied. Throws ConfigError.
Config read_config(const ConfigArgs& a);

// A run command's configuration and, for --resume, its plan. `cmd` is the command the options
// were declared on (whether --episodes was given). Throws ConfigError, std::invalid_argument.
Config read_run_config(const CLI::App& cmd, const RunArgs& a, std::optional<ResumePlan>& plan);

// runs/<command>-<local time>: the run directory when --out is not given.
std::string default_out(const char* command);

}  // namespace skyweave
