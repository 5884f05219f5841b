// A figure of an experiment (`figures:` in experiments/NAME.yaml): the analysis that turns the
// experiment's finished runs into the tables a figure is drawn from (OUT/NAME/tables/*.csv) and
// into the claims those tables test. Drawing is scripts/experiment_draw.py's, from the tables
// alone; the numbers, intervals and tests are all computed here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "launcher/figures/claims.h"

namespace skyweave {

// A finished run of the experiment (its run directory is complete).
struct FinishedRun {
  std::string variant;
  std::uint64_t seed = 1;
  std::filesystem::path dir;
};

struct FigureInput {
  std::string experiment;
  std::vector<std::string> variants;  // in the experiment file's order
  std::vector<FinishedRun> runs;      // finished runs only, seed by seed
  std::filesystem::path tables;       // where the figure writes its tables

  // The finished runs of one variant, by seed.
  std::vector<FinishedRun> of(const std::string& variant) const;
};

struct FigureOutput {
  std::vector<std::string> tables;       // file names written into FigureInput::tables
  std::vector<ComparisonResult> claims;  // the claims the figure tests, possibly none
  std::vector<std::string> notes;        // lines for the experiment's report.md
};

}  // namespace skyweave
