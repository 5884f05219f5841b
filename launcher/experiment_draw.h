// `skyweave experiment draw`: an experiment's figures from whatever of its runs are finished in
// OUT. For each figure of the file's `figures:` list the analysis (launcher/figures) writes its
// tables to OUT/NAME/tables/; the claims they test go to OUT/NAME/tables/claims.csv; OUT/NAME/
// report.md lists the figures, the runs they rest on, notes and the verdicts; then
// scripts/experiment_draw.py draws OUT/NAME/figures/FIGURE.png from the tables alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "launcher/experiment_spec.h"

namespace skyweave {

struct DrawOptions {
  bool pictures = true;  // false: tables and report only, no Python
};

// Returns 0 when every table (and picture) was written, 1 otherwise (the message on stderr).
// An experiment without figures or without a finished run draws nothing and returns 0.
int draw_experiment(const ExperimentSpec& spec, const std::vector<ExperimentRun>& runs,
                    const std::filesystem::path& out, const DrawOptions& options = {});

// The drawing script: SKYWEAVE_DRAW_SCRIPT from the environment, else the source tree's.
std::string draw_script();

}  // namespace skyweave
