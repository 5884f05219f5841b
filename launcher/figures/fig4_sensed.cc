// Fig. 4 of the paper: the data sensed per slot (R_{i,s}(t) of eq. 5 summed over the UAVs) along
// the last evaluation episode, BO only vs Layered-MADDPG vs BO-MADDPG, case I (variants bo,
// layered, bo_maddpg: random starts) and case II (bo_same, layered_same, bo_maddpg_same: one
// start). Mean and 95 % t band over seeds, per slot and cumulated. The paper's reading ("BO-MADDPG
// collects the most sensing data" in either case) is tested on the episode's total.
#include <map>

#include "launcher/figures/figures.h"
#include "launcher/figures/learning_metrics.h"

namespace skyweave {

FigureOutput fig4_sensed(const FigureInput& in) {
  FigureOutput out;
  TableWriter per_slot = band_table("slot"), cumulative = band_table("slot");
  std::map<std::string, std::vector<double>> totals;
  for (const std::string& v : in.variants) {
    std::vector<std::vector<Point>> slots, sums;
    for (const FinishedRun& run : in.of(v)) {
      const Config config = run_config(run.dir);
      std::vector<double> sensed = final_episode(run.dir).sensed_per_slot();
      sensed.resize(config.scenario.episode_slots, 0.0);  // a completed episode senses nothing more
      std::vector<double> sum(sensed.size());
      double s = 0;
      for (std::size_t t = 0; t < sensed.size(); ++t) sum[t] = s += sensed[t];
      totals[v].push_back(s);
      slots.push_back(as_points(sensed));
      sums.push_back(as_points(sum));
    }
    add_band(per_slot, v, slots);
    add_band(cumulative, v, sums);
  }
  per_slot.write(in.tables / "fig4_sensed.csv");
  cumulative.write(in.tables / "fig4_cumulative.csv");
  out.tables = {"fig4_sensed.csv", "fig4_cumulative.csv"};
  for (const auto& [suffix, claim] :
       {std::pair<std::string, std::string>{"", "Fig4 case I"}, {"_same", "Fig4 case II"}}) {
    const std::string a = "bo_maddpg" + suffix;
    if (!totals.contains(a)) continue;
    for (const std::string rival : {"bo", "layered"}) {
      const std::string b = rival + suffix;
      if (!totals.contains(b)) continue;
      out.claims.push_back(
          compare({claim, "sensed_bits", Better::kHigher, a, b, totals[a], totals[b]}));
    }
  }
  return out;
}

}  // namespace skyweave
