// Fig. 7 of the paper: the UAVs' costs c_i(t) (eq. 13) and load-balance coefficients b_i(t)
// (eq. 12) over the last evaluation episode, as the BS's formation strategy computed them, for
// each variant's first finished seed. The per-seed table gives what the paper reads off the
// figure: whether the costs fall (mean c over the first and the last quarter of the episode) and
// how far apart the UAVs' costs stay (the mean over slots of max_i c_i - min_i c_i).
#include <algorithm>
#include <limits>

#include "launcher/figures/figures.h"
#include "launcher/figures/run_data.h"

namespace skyweave {

FigureOutput fig7_costs(const FigureInput& in) {
  FigureOutput out;
  TableWriter series({"variant", "seed", "uav", "slot", "cost_c", "balance_b"});
  TableWriter metrics({"variant", "seed", "cost_first_quarter", "cost_last_quarter",
                       "cost_spread_mean", "balance_spread_mean"});
  for (const std::string& v : in.variants) {
    const auto runs = in.of(v);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const EpisodeTrace trace = final_episode(runs[k].dir);
      const double inf = std::numeric_limits<double>::infinity();
      std::vector<double> c_min(trace.slots, inf), c_max(trace.slots, -inf);
      std::vector<double> b_min(trace.slots, inf), b_max(trace.slots, -inf);
      double first = 0, last = 0;
      int n_first = 0, n_last = 0;
      for (const UavSlot& s : trace.rows) {
        c_min[s.slot] = std::min(c_min[s.slot], s.cost_c);
        c_max[s.slot] = std::max(c_max[s.slot], s.cost_c);
        b_min[s.slot] = std::min(b_min[s.slot], s.balance_b);
        b_max[s.slot] = std::max(b_max[s.slot], s.balance_b);
        if (4 * s.slot < trace.slots) first += s.cost_c, ++n_first;
        if (4 * s.slot >= 3 * trace.slots) last += s.cost_c, ++n_last;
        if (k == 0) {
          series.add({v, cell(static_cast<long long>(runs[k].seed)), cell(s.uav), cell(s.slot),
                      cell(s.cost_c), cell(s.balance_b)});
        }
      }
      double c_spread = 0, b_spread = 0;
      for (int t = 0; t < trace.slots; ++t) {
        c_spread += c_max[t] - c_min[t];
        b_spread += b_max[t] - b_min[t];
      }
      metrics.add({v, cell(static_cast<long long>(runs[k].seed)), cell(first / n_first),
                   cell(last / n_last), cell(c_spread / trace.slots),
                   cell(b_spread / trace.slots)});
    }
  }
  series.write(in.tables / "fig7_costs.csv");
  metrics.write(in.tables / "fig7_metrics.csv");
  out.tables = {"fig7_costs.csv", "fig7_metrics.csv"};
  return out;
}

}  // namespace skyweave
