// `skyweave`: the launcher. Subcommands: sim (one process, no DDS), swarm (one process per role
// over Fast DDS), collect, record, bench, bo, config, plot, experiment; each declared in its own
// file (command.h). Exit codes: 0 done, 1 runtime failure, 2 bad command line or configuration
// (nothing written).
#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <stdexcept>

#include "common/io/config.h"
#include "common/version/version.h"
#include "launcher/bench_command.h"
#include "launcher/bo_command.h"
#include "launcher/collect_run.h"
#include "launcher/command.h"
#include "launcher/config_command.h"
#include "launcher/experiment_command.h"
#include "launcher/journal_command.h"
#include "launcher/plot_command.h"
#include "launcher/record_command.h"
#include "launcher/sim_run.h"
#include "launcher/swarm_run.h"

int main(int argc, char** argv) {
  using namespace skyweave;
  // Logs and progress on stderr: stdout carries results (JSON lines of `bench`, YAML of `config`).
  spdlog::set_default_logger(spdlog::stderr_color_mt("skyweave"));
  spdlog::cfg::load_env_levels();  // SPDLOG_LEVEL=warn, say
  CLI::App app{"skyweave: multi-UAV data collection with BO-enhanced MADDPG over DDS"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text("skyweave"),
                       "print the version, git commit, compiler and target and exit");
  // --help shows every default; subcommands take this from their parent when they are added.
  app.option_defaults()->always_capture_default();

  Commands commands;
  add_sim(app, commands);
  add_swarm(app, commands);
  add_collect(app, commands);
  add_record(app, commands);
  add_journal(app, commands);
  add_bench(app, commands);
  add_bo(app, commands);
  add_config(app, commands);
  add_plot(app, commands);
  add_experiment(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    return commands.run_given();
  } catch (const ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
