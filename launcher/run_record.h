// run.json (docs/outputs.md): what, besides config.yaml, determines a run's result and how the
// run was made: its episodes (what --resume needs), the command and its arguments, the scripted
// policy, the run id, the DDS domain and discovery its processes used, the XML profiles, the
// build (version, git commit, compiler, target) and the host's CPU. A resumed run keeps the
// record of how it was started and adds one entry per resume, since each may be another build.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/io/config.h"
#include "common/io/run_directory.h"

namespace skyweave {

// What the processes of a run over DDS used.
struct RunDds {
  int domain = 0;
  std::string discovery;     // simple or hubs as `swarm` picked it; the config's in `collect`
  std::string profile_file;  // --dds-profile (absolute); empty: none
};

struct RunRecord {
  std::string command;  // sim, swarm, collect
  std::string run_id;
  int episodes = 1;           // training episodes of the run
  std::string policy;         // the scripted policy (it applies with learn.algo none only)
  std::optional<RunDds> dds;  // none in sim
};

// The record as run.json holds it; the algorithm, transport and discovery server from `config`.
nlohmann::ordered_json run_record_json(const Config& config, const RunRecord& record);

// Writes DIR/run.json for a new run.
void write_run_file(const RunDirectory& run, const Config& config, const RunRecord& record);

// A resumed run: run.json's `episodes` becomes the run's length (a later resume continues to it)
// and `resumed` gains this continuation, made from `train_episodes` done on.
void record_resume(const RunDirectory& run, const Config& config, const RunRecord& record,
                   int train_episodes);

// A new run's run.json, or with `resumed_from` (the training episodes done) a resume's entry.
void record_run(const RunDirectory& run, const Config& config, const RunRecord& record,
                std::optional<int> resumed_from);

// The host's CPU model (/proc/cpuinfo "model name"); "unknown" when the file names none.
std::string cpu_model();

}  // namespace skyweave
