// What the distribution moves and what a UAV computes, per slot, against the swarm's size: for
// each algorithm and N (read from each run's config.yaml) the messages and bytes written per
// stepped slot on every topic (summary.json's `topics` over the slots of slots.csv and
// eval_slots.csv), the centralized training's share (experience up, policies down), and the UAV's
// local decision cost (`planner_us`: for `bo` the BO estimate alone, for `bo_maddpg` the estimate,
// the actor and two critic scores). Means over seeds; swarm runs only (sim moves nothing).
#include <map>
#include <stdexcept>

#include "common/stats/summary.h"
#include "launcher/figures/figures.h"
#include "launcher/figures/run_data.h"
#include "launcher/figures/run_summary.h"

namespace skyweave {
namespace {

struct Measured {
  std::map<std::string, TopicTraffic> per_slot;  // by topic
  double planner_p50 = 0, planner_p99 = 0, cpu_us_per_slot = 0;
};

}  // namespace

FigureOutput swarm_overhead(const FigureInput& in) {
  FigureOutput out;
  std::map<std::pair<std::string, int>, std::vector<Measured>> by;  // (algo, N)
  for (const FinishedRun& run : in.runs) {
    const Config config = run_config(run.dir);
    const RunMeasures m = run_measures(run.dir);
    if (m.mode != "swarm") continue;
    const int n = config.scenario.uavs.count;
    const double slots = stepped_slots(run.dir, n);
    if (slots <= 0) continue;
    Measured x;
    for (const auto& [topic, t] : m.topics) {
      x.per_slot[topic] = {t.messages / slots, t.bytes / slots};
    }
    x.planner_p50 = m.planner_us_p50.value_or(0);
    x.planner_p99 = m.planner_us_p99.value_or(0);
    x.cpu_us_per_slot = m.cpu_us_per_slot.value_or(0);
    by[{algo_name(config.learn.algo), n}].push_back(std::move(x));
  }
  if (by.empty()) throw std::runtime_error("no finished swarm run");

  TableWriter topics({"algo", "uavs", "topic", "n", "messages_per_slot", "bytes_per_slot"});
  TableWriter summary({"algo", "uavs", "n", "bytes_per_slot", "training_bytes_per_slot",
                       "proposal_bytes_per_slot", "planner_us_p50", "planner_us_p99",
                       "cpu_us_per_slot"});
  for (const auto& [key, runs] : by) {
    std::map<std::string, std::vector<double>> messages, bytes;
    std::vector<double> total, training, proposals, p50, p99, cpu;
    for (const Measured& x : runs) {
      double all = 0;
      for (const auto& [topic, t] : x.per_slot) {
        messages[topic].push_back(t.messages);
        bytes[topic].push_back(t.bytes);
        all += t.bytes;
      }
      const auto bytes_of = [&](const char* topic) {
        const auto it = x.per_slot.find(topic);
        return it == x.per_slot.end() ? 0.0 : it->second.bytes;
      };
      total.push_back(all);
      training.push_back(bytes_of("skyweave/experience") + bytes_of("skyweave/policy"));
      proposals.push_back(bytes_of("skyweave/proposal"));
      p50.push_back(x.planner_p50);
      p99.push_back(x.planner_p99);
      cpu.push_back(x.cpu_us_per_slot);
    }
    const auto n = static_cast<long long>(runs.size());
    for (const auto& [topic, m] : messages) {
      // A topic a seed did not write counts as 0 for it.
      std::vector<double> mm = m, bb = bytes[topic];
      mm.resize(runs.size(), 0.0), bb.resize(runs.size(), 0.0);
      topics.add({key.first, cell(key.second), topic, cell(n), cell(stats::mean(mm)),
                  cell(stats::mean(bb))});
    }
    summary.add({key.first, cell(key.second), cell(n), cell(stats::mean(total)),
                 cell(stats::mean(training)), cell(stats::mean(proposals)), cell(stats::mean(p50)),
                 cell(stats::mean(p99)), cell(stats::mean(cpu))});
  }
  topics.write(in.tables / "overhead_topics.csv");
  summary.write(in.tables / "overhead.csv");
  out.tables = {"overhead_topics.csv", "overhead.csv"};
  out.notes.push_back(
      "Per stepped slot (training and evaluation), written bytes summed over the processes; "
      "planner_us: wall time of a UAV's decision, p50 and p99 over its actions, mean over seeds.");
  return out;
}

}  // namespace skyweave
