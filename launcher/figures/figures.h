// The registry of figures: one X(name) line per figure, each defined in NAME.cc as
// `FigureOutput NAME(const FigureInput&)` and drawn by scripts/experiment_draw.py's function of the
// same name. Adding a figure = one file here, one line below, one function in the script.
#pragma once

#include <string>
#include <vector>

#include "launcher/figures/figure.h"
#include "launcher/figures/run_table.h"

#define SKYWEAVE_FIGURES(X) \
  X(fig3_trajectories)      \
  X(fig4_sensed)            \
  X(fig5_convergence)       \
  X(fig6_formation)         \
  X(fig7_costs)             \
  X(fig8_strategies)        \
  X(fig9_completion)        \
  X(regime_map)             \
  X(latency_study)          \
  X(swarm_overhead)

namespace skyweave {

#define SKYWEAVE_DECLARE_FIGURE(name) FigureOutput name(const FigureInput& in);
SKYWEAVE_FIGURES(SKYWEAVE_DECLARE_FIGURE)
#undef SKYWEAVE_DECLARE_FIGURE

const std::vector<std::string>& figure_names();

// Runs the figure's analysis. Throws std::invalid_argument for an unknown name.
FigureOutput analyse_figure(const std::string& name, const FigureInput& in);

}  // namespace skyweave
