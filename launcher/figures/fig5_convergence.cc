// Fig. 5 of the paper: the convergence of BO-MADDPG, Layered-MADDPG and Joint-MADDPG. (a) the
// evaluation reward against the training episodes, (b) the variance of the training reward over a
// sliding window; claim C1 (BO-MADDPG converges faster and higher, with a lower late variance)
// tested on the variants named bo_maddpg, layered and joint.
#include <algorithm>
#include <map>

#include "launcher/figures/figures.h"
#include "launcher/figures/learning_metrics.h"

namespace skyweave {

FigureOutput fig5_convergence(const FigureInput& in) {
  FigureOutput out;
  TableWriter reward = band_table("episode"), variance = band_table("episode");
  TableWriter metrics({"variant", "seed", "final_reward", "convergence_episode", "late_variance"});
  struct PerSeed {
    std::vector<double> final, convergence, late;
  };
  std::map<std::string, PerSeed> per_variant;
  for (const std::string& v : in.variants) {
    std::vector<std::vector<Point>> evals, windows;
    for (const FinishedRun& run : in.of(v)) {
      const auto e = evaluation_rewards(run.dir), t = training_rewards(run.dir);
      // A window of a tenth of the training (at least 3 episodes): Fig. 5b's smoothing.
      const int window = std::max(3, static_cast<int>(t.size()) / 10);
      evals.push_back(e);
      if (static_cast<int>(t.size()) >= window) windows.push_back(sliding_variance(t, window));
      PerSeed& p = per_variant[v];
      p.final.push_back(final_reward(e));
      p.convergence.push_back(convergence_episode(e));
      p.late.push_back(late_variance(t));
      metrics.add({v, cell(static_cast<long long>(run.seed)), cell(p.final.back()),
                   cell(p.convergence.back()), cell(p.late.back())});
    }
    add_band(reward, v, evals);
    add_band(variance, v, windows);
  }
  reward.write(in.tables / "fig5_reward.csv");
  variance.write(in.tables / "fig5_variance.csv");
  metrics.write(in.tables / "fig5_metrics.csv");
  out.tables = {"fig5_reward.csv", "fig5_variance.csv", "fig5_metrics.csv"};

  for (const std::string rival : {"layered", "joint"}) {
    if (!per_variant.contains("bo_maddpg") || !per_variant.contains(rival)) continue;
    const PerSeed &a = per_variant["bo_maddpg"], &b = per_variant[rival];
    out.claims.push_back(
        compare({"C1", "final_reward", Better::kHigher, "bo_maddpg", rival, a.final, b.final}));
    out.claims.push_back(compare({"C1", "convergence_episode", Better::kLower, "bo_maddpg", rival,
                                  a.convergence, b.convergence}));
    out.claims.push_back(
        compare({"C1", "late_variance", Better::kLower, "bo_maddpg", rival, a.late, b.late}));
  }
  return out;
}

}  // namespace skyweave
