#include "uav_agent/planners/policy_copy.h"

#include <stdexcept>
#include <vector>

#include "common/learn/serialize.h"

namespace skyweave {
PolicyCopy::PolicyCopy(const learn::MaddpgConfig& shapes, bool with_critic)
    : actor_(shapes.actor_sizes(), learn::Output::kTanh) {
  if (with_critic) {
    critic_.emplace(shapes.critic_sizes(), learn::Output::kLinear);
    critic_ws_ = critic_->make_workspace(1);
  }
  actor_ws_ = actor_.make_workspace(1);
}

void PolicyCopy::load(const msg::Policy& p) {
  // Both checked before either is loaded: a sample whose critic does not fit must not leave a new
  // actor behind.
  learn::check_mlp_floats(p.actor(), actor_);
  if (critic_) {
    if (p.critic().empty())
      throw std::invalid_argument("policy without the critic BO-MADDPG needs");
    learn::check_mlp_floats(p.critic(), *critic_);
  }
  learn::load_mlp_floats(p.actor(), actor_);
  if (critic_) learn::load_mlp_floats(p.critic(), *critic_);
  tag_ = p.slot();
}

Eigen::VectorXf PolicyCopy::act(std::span<const float> obs) {
  const Eigen::Map<const Eigen::VectorXf> o(obs.data(), static_cast<Eigen::Index>(obs.size()));
  return actor_.forward(o, actor_ws_).col(0);
}

float PolicyCopy::score(const Eigen::VectorXf& joint_input) {
  if (!critic_) throw std::logic_error("PolicyCopy::score without a critic copy");
  return critic_->forward(joint_input, critic_ws_)(0, 0);
}

}  // namespace skyweave
