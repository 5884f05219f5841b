// Fig. 8 of the paper: trajectory learning with each formation strategy (variants named after
// formation.strategy: eda_nf, non_coop, buffer, dynamic_nf). (a) the evaluation reward against the
// training episodes, (b) the UAVs' largest buffer along the last evaluation episode, mean and
// 95 % t band over seeds. Tests C2's learning part: EDA-NF reaches the best final reward.
#include <algorithm>
#include <map>

#include "launcher/figures/figures.h"
#include "launcher/figures/learning_metrics.h"

namespace skyweave {

FigureOutput fig8_strategies(const FigureInput& in) {
  FigureOutput out;
  TableWriter reward = band_table("episode"), buffer = band_table("slot");
  TableWriter metrics(
      {"variant", "seed", "final_reward", "convergence_episode", "peak_buffer_bits"});
  std::map<std::string, std::vector<double>> finals;
  for (const std::string& v : in.variants) {
    std::vector<std::vector<Point>> evals, buffers;
    for (const FinishedRun& run : in.of(v)) {
      const auto e = evaluation_rewards(run.dir);
      std::vector<double> b = final_episode(run.dir).max_buffer_per_slot();
      const double peak = b.empty() ? 0.0 : *std::max_element(b.begin(), b.end());
      b.resize(run_config(run.dir).scenario.episode_slots, 0.0);  // empty after completion
      evals.push_back(e);
      buffers.push_back(as_points(b));
      finals[v].push_back(final_reward(e));
      metrics.add({v, cell(static_cast<long long>(run.seed)), cell(finals[v].back()),
                   cell(convergence_episode(e)), cell(peak)});
    }
    add_band(reward, v, evals);
    add_band(buffer, v, buffers);
  }
  reward.write(in.tables / "fig8_reward.csv");
  buffer.write(in.tables / "fig8_max_buffer.csv");
  metrics.write(in.tables / "fig8_metrics.csv");
  out.tables = {"fig8_reward.csv", "fig8_max_buffer.csv", "fig8_metrics.csv"};
  if (finals.contains("eda_nf")) {
    for (const std::string rival : {"non_coop", "buffer", "dynamic_nf"}) {
      if (!finals.contains(rival)) continue;
      out.claims.push_back(compare({"C2 (learning reward)", "final_reward", Better::kHigher,
                                    "eda_nf", rival, finals["eda_nf"], finals[rival]}));
    }
  }
  return out;
}

}  // namespace skyweave
