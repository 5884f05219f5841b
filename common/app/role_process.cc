#include "common/app/role_process.h"

#include <iostream>
#include <stdexcept>

#include "common/protocol/topic_use.h"
#include "common/transport/dds/dds_transport.h"
#include "common/transport/topology.h"

namespace skyweave {

void add_role_process_options(CLI::App& app, RoleProcessArgs& a) {
  // --help shows every default, of these options and of the role's own, added after them.
  app.option_defaults()->always_capture_default();
  app.add_option("--config", a.config_path,
                 "scenario YAML (the launcher passes the run's config.yaml)")
      ->required();
  app.add_option("--run-id", a.run_id, "run id; every sample of the run carries it")->required();
  // No default shown: an empty list would print as "[]".
  app.add_option("--set", a.sets, "override a config key, KEY=VALUE (repeatable)")
      ->default_str("");
  app.add_option("--dds-profile", a.dds_profile,
                 "Fast DDS XML profiles file (FASTRTPS_DEFAULT_PROFILES_FILE works too)");
  app.add_option("--discovery-timeout", a.discovery_timeout_s,
                 "seconds to wait for every process of the run to be ready");
}

int run_role_process(int argc, char** argv, CLI::App& app, RoleProcessArgs& a,
                     const std::function<std::unique_ptr<Role>(const Config&)>& make_role) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  const std::string who = app.get_name();
  std::unique_ptr<Role> role;
  Config config;
  try {
    config = load_config(a.config_path, a.sets);
    role = make_role(config);
  } catch (const ConfigError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // A bad role option or input file (an unreadable checkpoint to resume from).
    std::cerr << who << ": error: " << e.what() << "\n";
    return 2;
  }
  try {
    DdsOptions options;
    options.run_id = a.run_id;
    options.self = role->name();
    options.topology = swarm_topology(config.scenario.uavs.count, topic_use(config));
    options.dds = config.dds;
    options.profile_file = a.dds_profile;
    options.stall_s = config.clock.stall_s;
    options.discovery_timeout_s = a.discovery_timeout_s;
    run_role_over_dds(*role, options);
  } catch (const std::exception& e) {
    std::cerr << who << " (" << role->name() << "): error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace skyweave
