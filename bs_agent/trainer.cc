#include "bs_agent/trainer.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/learn/checkpoint.h"
#include "common/learn/serialize.h"
#include "common/util/streams.h"

namespace skyweave {
namespace {

// Every agent's networks, Xavier-initialized from the run's init stream (learning.h).
learn::Maddpg initial_networks(const learn::MaddpgConfig& shapes, std::uint64_t seed) {
  Rng rng = streams::network_init(seed);
  return learn::Maddpg(shapes, rng);
}

}  // namespace

Trainer::Trainer(const Config& config, int episodes)
    : config_(config),
      schedule_(episodes, config.learn),
      shapes_(maddpg_config(config)),
      maddpg_(initial_networks(shapes_, config.scenario.seed)),
      replay_(shapes_.replay_shape(), shapes_.replay_capacity),
      batch_(replay_.make_batch(shapes_.batch)),
      replay_rng_(streams::replay(config.scenario.seed)),
      next_(next_training_slot()),
      obs_(shapes_.agents * shapes_.obs_dim),
      act_(shapes_.agents * shapes_.act_dim),
      reward_(shapes_.agents),
      next_obs_(shapes_.agents * shapes_.obs_dim) {}

SlotId Trainer::next_training_slot() const {
  return {static_cast<std::uint32_t>(schedule_.wire_of_train(train_episodes_)), 0};
}

std::optional<std::string> Trainer::accept(const msg::Experience& e) {
  const int n = shapes_.agents;
  if (e.uav() < 1 || e.uav() > n) return "unknown_uav";
  const SlotId id{e.episode(), e.slot()};
  if (id < next_) return "stale_slot";
  if (config_.clock.mode == ClockMode::kRealtime) {
    // Any later slot of a training episode of this run.
    const int wire = static_cast<int>(id.episode);
    if (wire >= schedule_.total() || schedule_.at(wire).eval ||
        id.slot >= static_cast<std::uint32_t>(config_.scenario.episode_slots)) {
      return "future_slot";
    }
  } else {
    // A UAV cannot pass a sync point before the BS has joined every slot up to it.
    if (id.episode != next_.episode) return "future_slot";
    if (id.slot - next_.slot >= static_cast<std::uint32_t>(config_.learn.sync_every)) {
      return "future_slot";
    }
  }
  auto& slot = window_[id];
  slot.resize(n);
  if (slot[e.uav() - 1]) return "duplicate";
  slot[e.uav() - 1] = e;
  return std::nullopt;
}

bool Trainer::ready() const {
  if (window_.empty() || window_.begin()->first != next_) return false;
  for (const auto& part : window_.begin()->second) {
    if (!part) return false;
  }
  return true;
}

Trainer::Step Trainer::step() {
  const int n = shapes_.agents, od = shapes_.obs_dim, ad = shapes_.act_dim;
  bool done = false, missed = false;
  const auto& parts = window_.begin()->second;
  for (int i = 0; i < n; ++i) {
    const msg::Experience& e = *parts[static_cast<std::size_t>(i)];
    obs_.segment(i * od, od) = Eigen::Map<const Eigen::VectorXf>(e.obs().data(), od);
    act_.segment(i * ad, ad) = Eigen::Map<const Eigen::VectorXf>(e.action().data(), ad);
    reward_(i) = e.reward();
    next_obs_.segment(i * od, od) = Eigen::Map<const Eigen::VectorXf>(e.next_obs().data(), od);
    done = done || e.done();
    missed = missed || e.missed();
  }
  window_.erase(window_.begin());
  if (missed) {
    ++skipped_;
  } else {
    replay_.add(obs_, act_, reward_, next_obs_, done);
  }
  if (!missed && replay_.size() >= shapes_.warmup_transitions()) {
    replay_.sample(replay_rng_, batch_);
    maddpg_.update(batch_);
    ++updates_;
  }
  ++train_slot_;
  Step result;
  if (done) {
    ++train_episodes_;
    // Lockstep: no report may be ahead of an episode's end (a UAV acts in the next episode only
    // with the policy of this sync); realtime keeps the next episode's.
    if (config_.clock.mode != ClockMode::kRealtime) window_.clear();
    next_ = next_training_slot();
    // Slots after the end (an episode the env ended early) never get their turn.
    window_.erase(window_.begin(), window_.lower_bound(next_));
    result.episode_end = true;
  } else {
    ++next_.slot;
  }
  result.sync = done || train_slot_ % static_cast<std::uint64_t>(config_.learn.sync_every) == 0;
  if (result.sync) ++version_;
  return result;
}

msg::Policy Trainer::policy(int uav, const std::string& run_id) const {
  msg::Policy p;
  p.run_id() = run_id;
  p.uav(static_cast<std::uint16_t>(uav));
  p.version(version_);
  p.slot(train_slot_);
  const learn::MaddpgAgent& a = maddpg_.agent(uav - 1);
  p.actor() = learn::mlp_to_floats(a.actor);
  if (uavs_arbitrate(config_)) p.critic() = learn::mlp_to_floats(a.critic);
  return p;
}

std::vector<std::uint8_t> Trainer::checkpoint() const {
  learn::ByteWriter w;
  w.put_u64(train_slot_);
  w.put_u64(version_);
  w.put_u64(updates_);
  w.put_u32(static_cast<std::uint32_t>(train_episodes_));
  std::vector<std::uint8_t> bytes = w.bytes();
  const Rng rngs[] = {replay_rng_};
  const std::vector<std::uint8_t> nets = learn::encode_checkpoint(maddpg_, replay_, rngs);
  bytes.insert(bytes.end(), nets.begin(), nets.end());
  return bytes;
}

namespace {

// The checkpoint payload's head: train_slot, version, updates (u64), train_episodes (u32).
constexpr std::size_t kCounters = 8 + 8 + 8 + 4;

struct Counters {
  std::uint64_t train_slot, version, updates;
  int train_episodes;
};

Counters read_counters(std::span<const std::uint8_t> payload, const std::string& what) {
  if (payload.size() < kCounters) throw std::runtime_error(what + ": truncated counters");
  learn::ByteReader r(payload.first(kCounters), what);
  Counters c{};
  c.train_slot = r.get_u64();
  c.version = r.get_u64();
  c.updates = r.get_u64();
  // Stored as u32, used as int: a count beyond int would turn negative (and train_episodes - 1
  // overflow in start_after).
  const std::uint32_t train_episodes = r.get_u32();
  if (train_episodes > static_cast<std::uint32_t>(std::numeric_limits<int>::max())) {
    r.fail("training episode count " + std::to_string(train_episodes) + " beyond int");
  }
  c.train_episodes = static_cast<int>(train_episodes);
  return c;
}

// The episode after the last trained one: the evaluations due after it, if any, come first.
StartPoint start_after(int train_episodes, std::uint64_t train_slot, const EpisodeSchedule& s) {
  return {train_episodes == 0 ? 0 : s.wire_of_train(train_episodes - 1) + 1, train_slot,
          train_episodes};
}

}  // namespace

StartPoint Trainer::start() const { return start_after(train_episodes_, train_slot_, schedule_); }

StartPoint Trainer::start_of(std::span<const std::uint8_t> payload, const EpisodeSchedule& schedule,
                             const std::string& what) {
  const Counters c = read_counters(payload, what);
  return start_after(c.train_episodes, c.train_slot, schedule);
}

void Trainer::restore(std::span<const std::uint8_t> payload, const std::string& what) {
  const Counters c = read_counters(payload, what);
  train_slot_ = c.train_slot;
  version_ = c.version;
  updates_ = c.updates;
  train_episodes_ = c.train_episodes;
  Rng rngs[] = {replay_rng_};
  learn::decode_checkpoint(payload.subspan(kCounters), what, maddpg_, replay_, rngs);
  replay_rng_ = rngs[0];
  window_.clear();
  next_ = next_training_slot();
}

std::vector<std::uint8_t> Trainer::save_state() const {
  if (!idle()) throw std::logic_error("trainer: a snapshot while reports wait for their slot");
  learn::ByteWriter w;
  w.put_u32(next_.episode);
  w.put_u32(next_.slot);
  w.put_u64(skipped_);
  std::vector<std::uint8_t> bytes = w.bytes();
  const std::vector<std::uint8_t> payload = checkpoint();
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  return bytes;
}

void Trainer::restore_state(std::span<const std::uint8_t> state, const std::string& what) {
  constexpr std::size_t kHead = 4 + 4 + 8;
  if (state.size() < kHead) throw std::runtime_error(what + ": truncated trainer state");
  learn::ByteReader r(state.first(kHead), what);
  const SlotId next{r.get_u32(), r.get_u32()};
  const std::uint64_t skipped = r.get_u64();
  restore(state.subspan(kHead), what);
  next_ = next;
  skipped_ = skipped;
}

}  // namespace skyweave
