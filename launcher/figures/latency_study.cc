// What report latency does, over real processes and in sim's virtual clock: the runs' status and
// experience reports held back latency.u2b_ms by the transport (docs/protocol.md, "Latency
// emulation"), in realtime. For the learning runs (BO-MADDPG) the final evaluation reward and its
// curve, for the scripted ones (EDA-NF on fixed tours) the completion slot of the episode, both
// against the latency, for each run entry of the experiment (the variant's name before its grid
// part: `eda_nf` of `eda_nf-300`). Each run's latency and algorithm are read from its config.yaml,
// its command from its summary.json (`mode`). An entry ENTRY_sim is ENTRY's counterpart in sim.
//
// Not a claim of the paper: the tests (tables/latency_tests.csv) ask whether a latency changes a
// metric against no latency, and whether the real swarm differs from sim at the same latency.
#include <limits>
#include <map>

#include "launcher/figures/figures.h"
#include "launcher/figures/learning_metrics.h"
#include "launcher/figures/run_summary.h"

namespace skyweave {
namespace {

struct Outcome {
  double value = 0;       // final reward, or completion slot (T + 1 if not completed)
  bool completed = true;  // scripted runs: whether the episode completed
  std::vector<Point> curve;
  RunMeasures measures;
};

using Key = std::pair<std::string, double>;  // (run entry, u2b_ms)

// The run entry a variant comes from: its name before the grid's parts.
std::string entry_of(const std::string& variant) { return variant.substr(0, variant.find('-')); }

std::string command_of(const std::vector<Outcome>& o) {
  return o.empty() ? std::string() : o.front().measures.mode;
}

double mean_of(const std::vector<Outcome>& o, std::optional<double> RunMeasures::*field) {
  double sum = 0;
  int n = 0;
  for (const Outcome& x : o) {
    if (const auto v = x.measures.*field) sum += *v, ++n;
  }
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> values(const std::vector<Outcome>& o) {
  std::vector<double> v;
  for (const Outcome& x : o) v.push_back(x.value);
  return v;
}

void add_test(TableWriter& t, const std::string& metric, const Key& key,
              const std::string& question, const ComparisonResult& r) {
  t.add({metric, key.first, cell(key.second), question, cell(r.ia.n), cell(r.ib.n), cell(r.ia.mean),
         cell(r.ib.mean), cell(r.welch.p_value), cell(r.mann_whitney.p_value)});
}

}  // namespace

FigureOutput latency_study(const FigureInput& in) {
  FigureOutput out;
  std::map<Key, std::vector<Outcome>> reward, completion;
  int slots = 0;
  for (const FinishedRun& run : in.runs) {
    const Config config = run_config(run.dir);
    Outcome o;
    o.measures = run_measures(run.dir);
    const Key key{entry_of(run.variant), config.latency.u2b_ms};
    if (config.learn.learns()) {
      o.curve = evaluation_rewards(run.dir);
      o.value = final_reward(o.curve);
      reward[key].push_back(std::move(o));
      continue;
    }
    const Scenario& sc = config.scenario;
    slots = sc.episode_slots;
    const auto remaining = remaining_per_slot(
        final_episode(run.dir), static_cast<double>(sc.total_workload_bits()), sc.episode_slots);
    const auto done = completion_slot(remaining);
    o.completed = done.has_value();
    o.value = done ? *done : sc.episode_slots + 1;
    completion[key].push_back(std::move(o));
  }

  TableWriter r({"entry", "command", "u2b_ms", "n", "mean", "low", "high", "policy_lag_slots_p50",
                 "report_age_slots_p50", "formations_on_stale_reports", "slot_latency_ms_p50"});
  TableWriter curves = band_table("episode");
  for (const auto& [key, outcomes] : reward) {
    const stats::Interval i = stats::t_interval(values(outcomes));
    double stale = 0;
    for (const Outcome& o : outcomes) stale += o.measures.formations_on_stale_reports;
    r.add({key.first, command_of(outcomes), cell(key.second), cell(i.n), cell(i.mean), cell(i.low),
           cell(i.high), cell(mean_of(outcomes, &RunMeasures::policy_lag_slots_p50)),
           cell(mean_of(outcomes, &RunMeasures::report_age_slots_p50)),
           cell(stale / static_cast<double>(outcomes.size())),
           cell(mean_of(outcomes, &RunMeasures::slot_latency_us_p50) / 1e3)});
    std::vector<std::vector<Point>> series;
    for (const Outcome& o : outcomes) series.push_back(o.curve);
    add_band(curves, key.first + " (" + command_of(outcomes) + ") u2b " + cell(key.second) + " ms",
             series);
  }
  r.write(in.tables / "latency_reward.csv");
  curves.write(in.tables / "latency_curves.csv");

  TableWriter c({"entry", "command", "u2b_ms", "n", "completed", "mean", "low", "high",
                 "report_age_slots_p50", "formations_on_stale_reports"});
  for (const auto& [key, outcomes] : completion) {
    const stats::Interval i = stats::t_interval(values(outcomes));
    long long done = 0;
    double stale = 0;
    for (const Outcome& o : outcomes)
      done += o.completed, stale += o.measures.formations_on_stale_reports;
    c.add({key.first, command_of(outcomes), cell(key.second), cell(i.n), cell(done), cell(i.mean),
           cell(i.low), cell(i.high), cell(mean_of(outcomes, &RunMeasures::report_age_slots_p50)),
           cell(stale / static_cast<double>(outcomes.size()))});
  }
  c.write(in.tables / "latency_completion.csv");

  // Each latency against none (same entry), and an entry against its ENTRY_sim (same latency).
  TableWriter tests({"metric", "entry", "u2b_ms", "question", "n_a", "n_b", "mean_a", "mean_b",
                     "welch_p", "mann_whitney_p"});
  const auto test_all = [&](const std::map<Key, std::vector<Outcome>>& by, const char* metric,
                            Better better, PrimaryTest primary) {
    for (const auto& [key, outcomes] : by) {
      const Key none{key.first, 0.0}, sim{key.first + "_sim", key.second};
      if (key.second != 0.0 && by.contains(none)) {
        add_test(tests, metric, key, "0 ms vs this latency",
                 compare({"latency", metric, better, "0 ms", cell(key.second) + " ms",
                          values(by.at(none)), values(outcomes), primary}));
      }
      if (by.contains(sim)) {
        add_test(tests, metric, key, command_of(outcomes) + " vs " + sim.first,
                 compare({"swarm vs sim", metric, better, key.first, sim.first, values(outcomes),
                          values(by.at(sim)), primary}));
      }
    }
  };
  test_all(reward, "final_reward", Better::kHigher, PrimaryTest::kWelch);
  test_all(completion, "completion_slot", Better::kLower, PrimaryTest::kMannWhitney);
  tests.write(in.tables / "latency_tests.csv");
  out.tables = {"latency_reward.csv", "latency_curves.csv", "latency_completion.csv",
                "latency_tests.csv"};
  if (slots > 0) {
    out.notes.push_back(
        "Completion: an episode that did not complete counts as T + 1 = " + cell(slots + 1) + ".");
  }
  return out;
}

}  // namespace skyweave
