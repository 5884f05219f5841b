#include "launcher/training_floor.h"

#include "common/learn/maddpg.h"
#include "common/learn/mlp.h"
#include "common/protocol/learning.h"

namespace skyweave {

SlotFloorFlow training_flow(const Config& config, int uavs) {
  Config c = config;
  c.learn.algo = Algo::kBoMaddpg;
  c.scenario.uavs.count = uavs;
  const learn::MaddpgConfig m = maddpg_config(c);
  SlotFloorFlow flow;
  flow.training = true;
  flow.sync_every = c.learn.sync_every;
  flow.obs_dim = m.obs_dim;
  flow.act_dim = m.act_dim;
  flow.actor_floats =
      static_cast<int>(learn::Mlp(m.actor_sizes(), learn::Output::kTanh).num_params());
  flow.critic_floats =
      static_cast<int>(learn::Mlp(m.critic_sizes(), learn::Output::kLinear).num_params());
  return flow;
}

}  // namespace skyweave
