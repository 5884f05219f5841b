// Fig. 9 of the paper: (a) the data remaining in the system (at the GUs and in the UAVs' buffers)
// along the last evaluation episode, per formation strategy, at the workload nearest the paper's
// 10 Mbit per GU; (b) the workload completion slot against the GUs' workload. Each run's strategy
// and workload are read from its config.yaml, so variants may be named freely.
//
// Tests C2's completion part (EDA-NF completes sooner than each other strategy, at every workload,
// Mann-Whitney on the completion slot with an episode that did not complete counted as T + 1; and
// the gap grows with the workload: the per-seed gap at the largest workload against the smallest,
// the seeds being paired: same seed, same GU layout and starts) and C3 (non-coop's remaining data
// is the lowest early, at T/4, and the highest late, at 3T/4: a fast start and a fat tail).
#include <algorithm>
#include <cmath>
#include <map>

#include "launcher/figures/figures.h"
#include "launcher/figures/learning_metrics.h"

namespace skyweave {
namespace {

struct Outcome {
  std::uint64_t seed;
  double completion;  // slot at which all data was delivered; T + 1 if never
  bool completed;
  std::vector<double> remaining;  // per slot, bits
};

const char* const kStrategies[] = {"eda_nf", "non_coop", "buffer", "dynamic_nf"};

std::vector<double> field(const std::vector<Outcome>& o, double Outcome::*member) {
  std::vector<double> out;
  for (const Outcome& x : o) out.push_back(x.*member);
  return out;
}

}  // namespace

FigureOutput fig9_completion(const FigureInput& in) {
  FigureOutput out;
  // strategy -> workload per GU (bits) -> outcomes by seed
  std::map<std::string, std::map<double, std::vector<Outcome>>> by;
  int slots = 0;
  for (const FinishedRun& run : in.runs) {
    const Config config = run_config(run.dir);
    const Scenario& sc = config.scenario;
    const EpisodeTrace trace = final_episode(run.dir);
    Outcome o{
        run.seed, static_cast<double>(sc.episode_slots + 1), false,
        remaining_per_slot(trace, static_cast<double>(sc.total_workload_bits()), sc.episode_slots)};
    if (const auto done = completion_slot(o.remaining)) {
      o.completion = *done, o.completed = true;
    }
    slots = sc.episode_slots;
    const double per_gu = sc.gus.empty() ? 0.0 : static_cast<double>(sc.gus[0].data_bits);
    by[config.scenario.formation.strategy][per_gu].push_back(std::move(o));
  }

  TableWriter completion(
      {"strategy", "workload_bits_per_gu", "n", "completed", "mean", "low", "high"});
  for (const auto& [strategy, workloads] : by) {
    for (const auto& [w, outcomes] : workloads) {
      const stats::Interval i = stats::t_interval(field(outcomes, &Outcome::completion));
      long long done = 0;
      for (const Outcome& o : outcomes) done += o.completed;
      completion.add(
          {strategy, cell(w), cell(i.n), cell(done), cell(i.mean), cell(i.low), cell(i.high)});
    }
  }
  completion.write(in.tables / "fig9_completion.csv");

  // (a) at the workload nearest 10 Mbit per GU.
  double reference = 0;
  for (const auto& [strategy, workloads] : by) {
    for (const auto& [w, outcomes] : workloads) {
      if (reference == 0 || std::abs(w - 10e6) < std::abs(reference - 10e6)) reference = w;
    }
  }
  TableWriter remaining = band_table("slot");
  for (const auto& [strategy, workloads] : by) {
    if (!workloads.contains(reference)) continue;
    std::vector<std::vector<Point>> series;
    for (const Outcome& o : workloads.at(reference)) series.push_back(as_points(o.remaining));
    add_band(remaining, strategy, series);
  }
  remaining.write(in.tables / "fig9_remaining.csv");
  out.tables = {"fig9_completion.csv", "fig9_remaining.csv"};
  out.notes.push_back("Fig. 9a at " + cell(reference / 1e6) + " Mbit per GU; T = " + cell(slots) +
                      " slots; an episode that did not complete counts as T + 1.");

  if (!by.contains("eda_nf")) return out;
  const auto& eda = by.at("eda_nf");
  for (const std::string rival : {kStrategies[1], kStrategies[2], kStrategies[3]}) {
    if (!by.contains(rival)) continue;
    for (const auto& [w, outcomes] : eda) {
      if (!by.at(rival).contains(w)) continue;
      Comparison c{"C2 (completion)",
                   "completion_slot@" + cell(w / 1e6) + "Mbit",
                   Better::kLower,
                   "eda_nf",
                   rival,
                   field(outcomes, &Outcome::completion),
                   field(by.at(rival).at(w), &Outcome::completion),
                   PrimaryTest::kMannWhitney};
      out.claims.push_back(compare(std::move(c)));
    }
    // The gap rival - eda_nf per seed, at the largest and the smallest workload.
    if (eda.size() < 2) continue;
    auto gaps = [&](double w) {
      std::map<std::uint64_t, double> eda_at;
      for (const Outcome& o : eda.at(w)) eda_at[o.seed] = o.completion;
      std::vector<double> g;
      if (!by.at(rival).contains(w)) return g;
      for (const Outcome& o : by.at(rival).at(w)) {
        if (eda_at.contains(o.seed)) g.push_back(o.completion - eda_at[o.seed]);
      }
      return g;
    };
    const double lo = eda.begin()->first, hi = eda.rbegin()->first;
    out.claims.push_back(compare({"C2 (gap grows with the workload)",
                                  "completion_slot(" + rival + ") - completion_slot(eda_nf)",
                                  Better::kHigher, "gap@" + cell(hi / 1e6) + "Mbit",
                                  "gap@" + cell(lo / 1e6) + "Mbit", gaps(hi), gaps(lo)}));
  }

  if (!by.contains("non_coop") || !by.at("non_coop").contains(reference)) return out;
  auto at_slot = [&](const std::string& s, int t) {
    std::vector<double> v;
    for (const Outcome& o : by.at(s).at(reference)) v.push_back(o.remaining[t]);
    return v;
  };
  const int early = slots / 4, late = 3 * slots / 4;
  for (const std::string rival : {kStrategies[0], kStrategies[2], kStrategies[3]}) {
    if (!by.contains(rival) || !by.at(rival).contains(reference)) continue;
    out.claims.push_back(
        compare({"C3", "remaining_bits@slot" + cell(early), Better::kLower, "non_coop", rival,
                 at_slot("non_coop", early), at_slot(rival, early)}));
    out.claims.push_back(
        compare({"C3", "remaining_bits@slot" + cell(late), Better::kHigher, "non_coop", rival,
                 at_slot("non_coop", late), at_slot(rival, late)}));
  }
  return out;
}

}  // namespace skyweave
