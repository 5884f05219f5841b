// `skyweave plot DIR`: the figures of a run directory (docs/outputs.md, `plots/`), drawn by
// scripts/plot.py (Python 3 + matplotlib) into DIR/plots/: learning_curve.png, trajectories.png,
// buffers.png and remaining_bits.csv. The script is found at SKYWEAVE_PLOT_SCRIPT in the
// environment, else at the source tree's scripts/plot.py (compiled in); the interpreter is
// launcher/python.h's.
#pragma once

#include <string>

#include "launcher/command.h"

namespace skyweave {

// The script run_plot would use (the interpreter: launcher/python.h).
std::string plot_script();

// Runs `PYTHON SCRIPT DIR`, its stdout and stderr those of this process, and returns its exit
// code: 0 done, 1 matplotlib missing (or the script or interpreter cannot be run), 2 a bad run
// directory; also, without running the script, one whose state.json (common/io/run_state.h) says
// running or interrupted.
int run_plot(const std::string& dir);

// `skyweave plot DIR` on `app`; its exit code is run_plot's.
void add_plot(CLI::App& app, Commands& commands);

}  // namespace skyweave
