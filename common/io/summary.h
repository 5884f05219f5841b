// summary.json of the run directory (docs/outputs.md). Figures only a distributed run can measure
// (topics, report ages) stay null in `skyweave sim`.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/model/episode_stats.h"

namespace skyweave {

struct Percentiles {
  double p50 = 0.0;
  double p99 = 0.0;
};

// p50 and p99 (nearest rank) of `values`; nullopt when empty.
std::optional<Percentiles> percentiles(std::vector<double> values);

// A role process the swarm's supervisor started again after it died (docs/protocol.md "Crash
// survival"): where its journal had got to and why it died.
struct Restart {
  std::string role;  // "uav 2"
  int episode = -1;  // the wire episode and slot of the last message it journaled; -1: none
  int slot = -1;
  std::string cause;  // "killed by signal 9 (SIGKILL)"
};

struct RunSummary {
  std::string mode;   // sim | swarm
  std::string clock;  // lockstep | realtime
  int uavs = 0;
  int episodes = 0;
  std::uint64_t seed = 0;
  double wall_s = 0.0;
  double stepping_s = 0.0;  // first slot to last, without start-up (0: not measured)
  long long slots = 0;
  std::optional<Percentiles> slot_latency_us;
  std::optional<Percentiles> report_age_ms;
  std::optional<Percentiles> report_age_slots;
  // Per topic name: one-way latency of its samples in µs, writer to reader (empty in `sim`).
  std::map<std::string, Percentiles> hop_latency_us;
  double rss_mb_max = 0.0;
  // The same per role ("env", "bs", "uav": the largest over the UAVs).
  std::map<std::string, double> rss_mb_by_role;
  // swarm: the UDP datagrams the host's kernel dropped for want of socket receive buffer while the
  // run went on, every socket of the host counted (null in `sim`, or where /proc/net/snmp is
  // unreadable).
  std::optional<std::uint64_t> udp_receive_buffer_errors;
  // Per topic name: messages and bytes written, summed over the processes (empty in `sim`).
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> topics;
  // Per process ("env", "bs", "uav 1", ...) and topic: the messages and bytes its readers received
  // from the run's own writers (empty in `sim`).
  std::map<std::string, std::map<std::string, std::pair<std::uint64_t, std::uint64_t>>> received;
  // Rejected samples by reason, summed over the processes.
  std::map<std::string, std::uint64_t> rejected;
  // Samples from participants that may not write them, per topic, over every process of the run
  // (also in `rejected` as foreign_writer).
  std::map<std::string, std::uint64_t> foreign_samples;
  std::uint64_t formations_on_stale_reports = 0;
  // Learning runs: the BS's MADDPG updates, the slots it left out of training (realtime: a UAV's
  // action not applied) and, per training action, how many training slots the UAV's policy lagged
  // behind (lockstep: less than learn.sync_every; null without learning).
  std::uint64_t maddpg_updates = 0;
  std::uint64_t transitions_skipped = 0;
  // Whether the BS trained on a thread of its own beside its formations (a swarm) or in the
  // events of the reports (sim); null without learning.
  std::optional<bool> training_thread;
  std::optional<Percentiles> policy_lag_slots;
  // Per UAV action, the wall time of its planner's decision (the BO estimate, actor and critic
  // scores of BO-MADDPG) in µs, over the UAVs (null in `sim`, whose clock is virtual).
  std::optional<Percentiles> planner_us;
  // CPU time of the role processes (env, bs, uavs; not the launcher) from the start of the run to
  // their final metrics, per slot: what the distribution costs the machine (null in `sim`).
  std::optional<double> cpu_us_per_slot;
  // Realtime: the UAV-slots the env marked lost (training and evaluation) and the most bits aboard
  // lost UAVs at any slot's end (docs/protocol.md "Clocks"); 0 in lockstep.
  std::uint64_t lost_uav_slots = 0;
  std::uint64_t stranded_bits_max = 0;
  // Every restart of a role process, in order (always empty in `sim`).
  std::vector<Restart> restarts;
  // Set when the run failed: the summary of what it finished, and why it stopped.
  std::optional<std::string> error;
};

// The JSON text; reward, completion and delivery figures come from the episodes:
// final_reward_mean = mean reward_total over the last tenth of the episodes (at least one),
// completion_slot_mean over the completed episodes (null if none),
// delivered_fraction = sum delivered / sum (delivered + remaining).
std::string summary_json(const RunSummary& run, const std::vector<EpisodeStats>& episodes);

// Peak resident set size of this process, in MiB.
double peak_rss_mb();
// CPU time (user + system, every thread) this process has used so far, in µs.
std::uint64_t process_cpu_us();

}  // namespace skyweave
