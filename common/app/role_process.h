// The command line and main loop shared by the role executables (skyweave-env, skyweave-uav,
// skyweave-bs): `--config FILE --run-id R [--set K=V]... [--dds-profile FILE]` plus the role's own
// options, then the role over Fast DDS until the run ends. With `--journal FILE` the role survives
// its process: started again on the same file, it replays it and continues where it died. Exit
// codes: 0 the run ended, 1 a runtime failure (stall, discovery timeout, DDS error), 2 a bad
// command line or configuration. SIGTERM or SIGINT ends the run in order, leaving no shared memory
// behind, and the process then dies of that signal; of SIGALRM if that took over 3 s
// (common/app/termination.h). Logs on stderr through spdlog at SPDLOG_LEVEL: what the process is
// (role, run, domain, build), when the run's processes were all ready, and how the run ended.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/transport/port.h"

namespace skyweave {

struct RoleProcessArgs {
  std::string config_path;
  std::string run_id;
  std::vector<std::string> sets;
  std::string dds_profile;
  double discovery_timeout_s = 60.0;
  // Journal of every event the role handled (journaled_role.h); an existing one is replayed.
  std::string journal;
  // The shared-memory segment the role needs, KiB, when dds.shm_segment_kb is 0 (auto); 0 = Fast
  // DDS's own. Set by the role's make_role.
  int shm_segment_kb = 0;
};

// Adds the shared options to `app`.
void add_role_process_options(CLI::App& app, RoleProcessArgs& args);

// Parses argv, loads the configuration, builds the role with `make_role` and runs it over DDS.
// `make_role` may throw std::invalid_argument for a bad role option (exit 2).
int run_role_process(int argc, char** argv, CLI::App& app, RoleProcessArgs& args,
                     const std::function<std::unique_ptr<Role>(const Config&)>& make_role);

}  // namespace skyweave
