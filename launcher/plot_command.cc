#include "launcher/plot_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>

#include "common/io/run_state.h"
#include "launcher/python.h"

namespace skyweave {

std::string plot_script() {
  const char* overridden = std::getenv("SKYWEAVE_PLOT_SCRIPT");
  return overridden && *overridden ? overridden : SKYWEAVE_PLOT_SCRIPT;
}

int run_plot(const std::string& dir) {
  // A run that is still going or was killed has files that end where it is or stopped: drawn,
  // its curves would pass for a finished run's.
  try {
    const RunStateRecord state = read_run_state(dir);
    if (state.status == RunStatus::kRunning || state.status == RunStatus::kInterrupted) {
      std::cerr << "skyweave plot: error: " << describe_run_state(dir, state)
                << ": not a finished run; plot it once it has ended (an interrupted training run: "
                   "skyweave sim|swarm --resume "
                << dir << ")\n";
      return 2;
    }
  } catch (const std::runtime_error& e) {
    std::cerr << "skyweave plot: error: " << e.what() << "\n";
    return 2;
  }
  const std::string script = plot_script();
  if (::access(script.c_str(), R_OK) != 0) {
    std::cerr << "skyweave plot: error: cannot read the plot script " << script << ": "
              << std::strerror(errno) << " (set SKYWEAVE_PLOT_SCRIPT to scripts/plot.py)\n";
    return 1;
  }
  return run_python("skyweave plot", {script, dir});
}

void add_plot(CLI::App& app, Commands& commands) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "draw the figures of a run directory into DIR/plots/ (matplotlib)");
  cmd->add_option("DIR", *dir, "run directory (episodes.csv, slots.csv, config.yaml)")->required();
  commands.add(cmd, [dir] { return run_plot(*dir); });
}

}  // namespace skyweave
