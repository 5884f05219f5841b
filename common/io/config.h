// The run configuration: a YAML scenario file (docs/model.md keys) plus `--set KEY=VALUE`
// overrides, validated key by key against one schema (common/io/config_schema.cc). Every bad input
// is a ConfigError whose message reads
//   config error: FILE:LINE: KEY: what is wrong (allowed: ...)
// and the launcher exits 2 on it before it writes anything.
#pragma once

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/model/geometry.h"
#include "common/model/scenario.h"

namespace skyweave {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ClockMode { kLockstep, kRealtime };

struct ClockConfig {
  ClockMode mode = ClockMode::kLockstep;
  double slot_ms = 100.0;  // realtime slot length
  double stall_s = 30.0;   // lockstep watchdog
  // realtime: a UAV whose actions stopped this long is lost (docs/protocol.md "Clocks").
  double lost_ms = 1000.0;
};

struct LatencyConfig {
  double u2b_ms = 0.0;
  double u2u_ms = 0.0;
  double jitter_ms = 0.0;
  // Whether the DDS adapter delays the reports at all.
  bool emulated() const { return u2b_ms != 0.0 || u2u_ms != 0.0 || jitter_ms != 0.0; }
};

struct DdsConfig {
  int domain = 0;
  std::string transport = "default";  // default | shm | udp
  // Reliability timing: how often a writer announces what it sent (a reader then asks again for
  // what it lost), and how long a writer waits before it answers such a request.
  // heartbeat_ms 0 = auto (heartbeat_period_ms).
  double heartbeat_ms = 0.0;
  double nack_delay_ms = 0.0;
  // How long a writer ignores a reader's request for a sample it has just sent; 0 = auto
  // (nack_suppression_period_ms).
  double nack_suppression_ms = 0.0;
  // The shared-memory segment of each participant, KiB, where its outgoing samples wait for their
  // readers; 0 = auto: Fast DDS's 512 KiB, except a training run's BS, whose segment holds two of
  // its policy broadcasts (a full segment drops a sample until the next heartbeat).
  int shm_segment_kb = 0;
  // The receive buffer the kernel gives each UDP socket of a participant, KiB; 0 = auto: the most
  // it grants a socket that asks (net.core.rmem_max). A full buffer drops what arrives, and a
  // dropped sample waits for the writer's next heartbeat: at N = 64 the BS and the env, each
  // hearing from every UAV at once, overflowed the system's 208 KiB default.
  int udp_receive_buffer_kb = 0;
  std::string discovery_server;  // HOST:PORT, empty = simple discovery
  // simple: every participant announces itself by multicast and finds every other (any hosts);
  // hubs: one host, no multicast; each process announces itself only to the participants it
  // exchanges samples with, on fixed ports (common/transport/topology.h discovery_peers);
  // auto: hubs for the processes `skyweave swarm` starts (one host), simple otherwise.
  std::string discovery = "auto";
  // How participants learn of each other's endpoints once they found each other: simple (Fast
  // DDS's SEDP: every reader and writer announced and acknowledged, O(N) messages per hub) or
  // static (each process derives every peer's endpoints from the run's topology; nothing
  // announced: docs/protocol.md "Static endpoint discovery"). static needs dds.discovery hubs and
  // leaves out recorders, extra readers and DDS Security; auto: static where `skyweave swarm`
  // runs hub discovery and none of those is asked for, simple otherwise.
  std::string endpoint_discovery = "auto";
  // Participants that are not the run's own processes (a recorder, another vendor's subscriber)
  // whose readers every writer of the run must have matched before the first slot
  // (docs/protocol.md, "Extra readers"); 0 = wait for the run's own processes only.
  int extra_readers = 0;
  // DDS Security (docs/protocol.md "Security"): a folder of `scripts/make-certs.sh` (the CA, each
  // role's certificate, key and signed permissions, the signed governance); empty = off.
  std::string security_dir;

  // The heartbeat period of a swarm of `uavs` UAVs: heartbeat_ms, or for 0 (auto) 100 ms up to 16
  // UAVs and 100 ms x N / 16 above. A writer whose last sample is not yet acknowledged sends a
  // heartbeat each period and its reader answers it: a cost per second in each of the ~3N
  // writers, while a lockstep slot lasts longer the more UAVs there are, so a fixed period would
  // take a share of each slot that grows with N (docs/performance.md "Hundreds of UAV
  // processes"). The price: a lost sample waits up to one period.
  double heartbeat_period_ms(int uavs) const {
    return heartbeat_ms > 0 ? heartbeat_ms : 100.0 * std::max(1.0, uavs / 16.0);
  }
  // The NACK suppression of a swarm of `uavs` UAVs: nack_suppression_ms, or for 0 (auto) a
  // quarter of the heartbeat period. Each sample a writer sends restarts a timer per reader that
  // ends the suppression, and a timer that had run out wakes the writer's timer thread: with
  // Fast DDS's 0 that is a wake-up per sample and reader (half of a UAV's wake-ups). The price: a
  // request that comes within it is ignored and the sample waits for the next heartbeat, so on
  // average a loss is repaired some suppression later (docs/performance.md "What made it
  // faster").
  double nack_suppression_period_ms(int uavs) const {
    return nack_suppression_ms > 0 ? nack_suppression_ms : heartbeat_period_ms(uavs) / 4.0;
  }
  // This configuration with the auto periods resolved for a swarm of `uavs` UAVs (set ones stay).
  DdsConfig of_swarm(int uavs) const {
    DdsConfig resolved = *this;
    resolved.nack_suppression_ms = nack_suppression_period_ms(uavs);
    resolved.heartbeat_ms = heartbeat_period_ms(uavs);
    return resolved;
  }
};

// What the UAVs run and what the BS learns (`learn.algo`, or `--algo`; docs/learning.md).
enum class Algo { kNone, kBo, kLayered, kJoint, kBoMaddpg };

// learn.*: MADDPG's hyperparameters (docs/model.md) and the training schedule.
struct LearnConfig {
  Algo algo = Algo::kNone;
  double actor_lr = 1e-3;
  double critic_lr = 1e-4;
  double gamma = 0.95;
  double tau = 0.01;
  int batch = 256;
  std::int64_t replay_capacity = 1'000'000;
  std::vector<int> actor_hidden{64, 64};
  std::vector<int> critic_hidden{64, 64};
  std::int64_t warmup = 0;  // transitions before the first update; 0 = one batch
  double noise_sigma = 0.1;
  double epsilon = 0.1;
  double actor_reg = 0.0;     // actor pre-activation penalty weight; 0 = none (paper: silent)
  int sync_every = 10;        // slots between policy broadcasts
  int checkpoint_every = 10;  // training episodes between checkpoints; 0 = none
  int eval_every = 0;         // training episodes between evaluations; 0 = none
  int eval_episodes = 1;      // noise-free episodes per evaluation
  int threads = 1;            // the BS's update threads (one agent per thread)

  bool learns() const {
    return algo == Algo::kLayered || algo == Algo::kJoint || algo == Algo::kBoMaddpg;
  }
};

// bo.*: the BO action estimator (docs/learning.md).
struct BoConfig {
  int window = 20;
  double length_scale = 1.0;  // normalized units
  double noise = 1e-2;        // observation noise variance, Mbit^2
  std::string optimizer = "bobyqa";
  int max_evaluations = 50;  // per start
  int random_starts = 2;
  double xtol = 1e-7;
  double xi = 0.0;
};

struct Config {
  Scenario scenario;
  // policy.waypoints: one list of points per UAV (UAV i uses list i-1; a UAV without a list
  // hovers).
  std::vector<std::vector<Vec2>> waypoints;
  ClockConfig clock;
  LatencyConfig latency;
  DdsConfig dds;
  LearnConfig learn;
  BoConfig bo;
};

// "none", "bo", "layered", "joint", "bo_maddpg".
const char* algo_name(Algo algo);

// Loads FILE, applies the overrides in order ("KEY=VALUE", VALUE parsed as YAML, e.g.
// `uavs.count=5`, `bs.position=[0,0]`), validates everything and resolves the scene (random GU
// layout and start positions drawn from `seed`). Throws ConfigError.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from YAML text (tests); `source_name` stands for FILE in messages.
Config parse_config(const std::string& yaml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides = {});

// The fully resolved configuration as YAML (defaults filled in, GU positions and UAV starts
// explicit), so that loading it again gives the same Config.
std::string to_yaml(const Config& config);

// One line per key of the schema, for `skyweave config keys` and the README table.
struct ConfigKeyDoc {
  std::string key;
  std::string default_value;
  std::string unit;
  std::string description;
  std::string type;     // "number", "integer", "string", "[x, y]", ...
  std::string allowed;  // as in error messages: "> 0", "[1, 1024]", "eda_nf, non_coop, ..."
};
const std::vector<ConfigKeyDoc>& config_key_docs();

}  // namespace skyweave
