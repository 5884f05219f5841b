// Experience reports for the trainer's tests: a small layered run of 2 UAVs and reports whose
// values differ per (episode, slot, UAV).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/io/config.h"
#include "common/transport/message.h"

namespace skyweave {

// N = 2: obs_dim = 9 + 2 = 11, act_dim = 2. Small networks keep the updates cheap.
inline constexpr int kObs = 11;
inline Config config(const std::string& extra = "", int critic_width = 8) {
  return parse_config(
      "uavs:\n  count: 2\nlearn:\n  algo: layered\n  batch: 4\n  sync_every: 3\n"
      "  actor_hidden: [8]\n  critic_hidden: [" +
          std::to_string(critic_width) + "]\n" + extra,
      "trainer_test.yaml");
}

// UAV `uav`'s part of slot `slot`, with values that differ per (episode, slot, uav).
inline msg::Experience report(std::uint32_t episode, std::uint32_t slot, int uav,
                              bool done = false) {
  msg::Experience e;
  e.run_id() = "r";
  e.episode(episode);
  e.slot(slot);
  e.uav(static_cast<std::uint16_t>(uav));
  const float base = 0.37F * static_cast<float>(episode * 101 + slot * 7 + uav);
  std::vector<float> obs(kObs), next(kObs);
  for (int k = 0; k < kObs; ++k) {
    obs[k] = std::sin(base + 0.1F * k);
    next[k] = std::sin(base + 0.1F * k + 0.05F);
  }
  e.obs() = obs;
  e.next_obs() = next;
  e.action() = std::vector<float>{std::cos(base), std::sin(2.0F * base)};
  e.reward(std::cos(0.5F * base));
  e.done(done);
  return e;
}

}  // namespace skyweave
