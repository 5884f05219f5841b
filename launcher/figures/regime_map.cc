// When network formation pays: the completion slot of each formation strategy in each regime of a
// sweep (an experiment whose `grid` crosses formation.strategy with regime keys: BS distance,
// workload, N against K, ...). A run's strategy is read from its config.yaml and its regime is its
// variant name without the strategy's part, so the figure needs no knowledge of the grid's keys.
// Per regime: the mean completion slot (T + 1 when an episode did not complete) with its 95 % t
// interval, how many completed, the share of UAV-slots relayed (U2U), and EDA-NF against non-coop
// (the per-seed difference, the seeds paired: same seed, same layout and starts; Mann-Whitney).
#include <algorithm>
#include <map>

#include "launcher/figures/figures.h"
#include "launcher/figures/run_data.h"

namespace skyweave {
namespace {

struct Outcome {
  std::uint64_t seed = 0;
  double completion = 0, delivered_fraction = 0, u2u_fraction = 0;
  bool completed = false;
};

std::string regime_of(const std::string& variant, const std::string& strategy) {
  const std::string token = "-" + strategy;
  for (std::size_t p = variant.find(token); p != std::string::npos;
       p = variant.find(token, p + 1)) {
    const std::size_t end = p + token.size();
    if (end == variant.size() || variant[end] == '-') {
      return variant.substr(0, p) + variant.substr(end);
    }
  }
  return variant;
}

Outcome outcome(const FinishedRun& run, const Scenario& sc) {
  const EpisodeTrace trace = final_episode(run.dir);
  const double workload = static_cast<double>(sc.total_workload_bits());
  const auto remaining = remaining_per_slot(trace, workload, sc.episode_slots);
  Outcome o;
  o.seed = run.seed;
  o.completion = sc.episode_slots + 1;
  if (const auto done = completion_slot(remaining)) o.completion = *done, o.completed = true;
  o.delivered_fraction = workload > 0 ? 1.0 - remaining.back() / workload : 1.0;
  double u2u = 0;
  for (const UavSlot& s : trace.rows) u2u += s.next_hop != 0;
  o.u2u_fraction = trace.rows.empty() ? 0 : u2u / static_cast<double>(trace.rows.size());
  return o;
}

template <typename F>
std::vector<double> values(const std::vector<Outcome>& o, F f) {
  std::vector<double> out;
  for (const Outcome& x : o) out.push_back(f(x));
  return out;
}

}  // namespace

FigureOutput regime_map(const FigureInput& in) {
  // regime -> strategy -> outcomes; regimes in the order of the experiment's variants
  std::map<std::string, std::map<std::string, std::vector<Outcome>>> by;
  std::vector<std::string> regimes;
  for (const std::string& v : in.variants) {
    for (const FinishedRun& run : in.of(v)) {
      const Config config = run_config(run.dir);
      const std::string strategy = config.scenario.formation.strategy;
      const std::string regime = regime_of(v, strategy);
      if (!by.contains(regime)) regimes.push_back(regime);
      by[regime][strategy].push_back(outcome(run, config.scenario));
    }
  }
  TableWriter table({"regime", "strategy", "n", "completed", "mean", "low", "high",
                     "delivered_fraction", "u2u_fraction"});
  TableWriter versus({"regime", "best", "n_pairs", "gap_mean", "gap_low", "gap_high", "mw_p",
                      "eda_nf_u2u_fraction"});
  for (const std::string& regime : regimes) {
    std::string best;
    double best_mean = 0;
    for (const auto& [strategy, outcomes] : by[regime]) {
      const auto i =
          stats::t_interval(values(outcomes, [](const Outcome& o) { return o.completion; }));
      long long done = 0;
      for (const Outcome& o : outcomes) done += o.completed;
      table.add(
          {regime, strategy, cell(i.n), cell(done), cell(i.mean), cell(i.low), cell(i.high),
           cell(stats::mean(
               values(outcomes, [](const Outcome& o) { return o.delivered_fraction; }))),
           cell(stats::mean(values(outcomes, [](const Outcome& o) { return o.u2u_fraction; })))});
      if (best.empty() || i.mean < best_mean) {
        best = strategy, best_mean = i.mean;
      } else if (i.mean == best_mean) {
        best += "=" + strategy;
      }
    }
    const auto& s = by[regime];
    if (!s.contains("eda_nf") || !s.contains("non_coop")) continue;
    // Paired by seed: EDA-NF's completion slot minus non-coop's (< 0: EDA-NF finishes sooner).
    std::map<std::uint64_t, double> non_coop;
    for (const Outcome& o : s.at("non_coop")) non_coop[o.seed] = o.completion;
    std::vector<double> gap;
    for (const Outcome& o : s.at("eda_nf")) {
      if (non_coop.contains(o.seed)) gap.push_back(o.completion - non_coop[o.seed]);
    }
    const auto g = stats::t_interval(gap);
    const auto mw = stats::mann_whitney_u(
        values(s.at("eda_nf"), [](const Outcome& o) { return o.completion; }),
        values(s.at("non_coop"), [](const Outcome& o) { return o.completion; }));
    versus.add({regime, best, cell(g.n), cell(g.mean), cell(g.low), cell(g.high), cell(mw.p_value),
                cell(stats::mean(
                    values(s.at("eda_nf"), [](const Outcome& o) { return o.u2u_fraction; })))});
  }
  table.write(in.tables / "regime_completion.csv");
  versus.write(in.tables / "regime_eda_vs_non_coop.csv");
  FigureOutput out;
  out.tables = {"regime_completion.csv", "regime_eda_vs_non_coop.csv"};
  out.notes.push_back(
      "Completion slot: T + 1 when the episode did not complete. gap = EDA-NF's completion slot "
      "minus non-coop's, per seed (< 0: EDA-NF sooner).");
  return out;
}

}  // namespace skyweave
