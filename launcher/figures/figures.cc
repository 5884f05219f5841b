#include "launcher/figures/figures.h"

#include <stdexcept>

namespace skyweave {

const std::vector<std::string>& figure_names() {
#define SKYWEAVE_FIGURE_NAME(name) #name,
  static const std::vector<std::string> names = {SKYWEAVE_FIGURES(SKYWEAVE_FIGURE_NAME)};
#undef SKYWEAVE_FIGURE_NAME
  return names;
}

FigureOutput analyse_figure(const std::string& name, const FigureInput& in) {
#define SKYWEAVE_RUN_FIGURE(fig) \
  if (name == #fig) return fig(in);
  SKYWEAVE_FIGURES(SKYWEAVE_RUN_FIGURE)
#undef SKYWEAVE_RUN_FIGURE
  std::string all;
  for (const auto& n : figure_names()) all += (all.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown figure " + name + " (figures: " + all + ")");
}

std::vector<FinishedRun> FigureInput::of(const std::string& variant) const {
  std::vector<FinishedRun> out;
  for (const FinishedRun& r : runs) {
    if (r.variant == variant) out.push_back(r);
  }
  return out;
}

}  // namespace skyweave
