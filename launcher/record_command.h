// `skyweave record`: joins a run as a recorder (common/transport/dds/recorder.h) and writes every
// sample of its topics to a JSON lines file, one object per sample (docs/commands.md, "skyweave
// record"). Started next to `skyweave swarm --set dds.extra_readers=1`, it sees every sample from
// the first slot on.
#pragma once

#include <string>
#include <vector>

#include "launcher/command.h"

namespace skyweave {

struct RecordOptions {
  std::string run_dir;  // a swarm's run directory: run id, domain, discovery from it
  std::string config;   // or the run's configuration and id (roles started by hand)
  std::string run_id;
  std::vector<std::string> sets;
  std::string out;  // the JSON lines file; must not exist
  std::string dds_profile;
  double discovery_timeout_s = 60.0;
};

// Returns when every process of the run sent its final metrics and its writers went away (or 5 s
// after the last final metrics). Throws std::invalid_argument for a bad command line,
// std::runtime_error when the run cannot be joined or ends early (the samples taken until then
// are in the file).
void run_record(const RecordOptions& options);

void add_record(CLI::App& app, Commands& commands);

}  // namespace skyweave
