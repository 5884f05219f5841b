// A UAV's policy versions: it acts with the weights of the version its slot needs, whatever
// versions came and went before (each loaded into the same networks), and a sample that does not
// fit leaves the version in use as it was.
#include "uav_agent/policy_versions.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "common/learn/serialize.h"

namespace skyweave {
namespace {

using learn::Mlp;
using learn::Output;

learn::MaddpgConfig shapes() {
  learn::MaddpgConfig m;
  m.agents = 2;
  m.obs_dim = 3;
  m.act_dim = 2;
  m.actor_hidden = {4};
  m.critic_hidden = {5};
  return m;
}

// A network of these sizes whose parameter k is seed + k / 100: each version its own weights.
Mlp network(const std::vector<int>& sizes, Output output, float seed) {
  Mlp mlp(sizes, output);
  for (Eigen::Index k = 0; k < mlp.num_params(); ++k) {
    mlp.params()[k] = seed + static_cast<float>(k) * 0.01F;
  }
  return mlp;
}

msg::Policy policy(std::uint64_t tag, float seed, std::vector<int> critic_sizes = {}) {
  const learn::MaddpgConfig m = shapes();
  if (critic_sizes.empty()) critic_sizes = m.critic_sizes();
  msg::Policy p;
  p.uav(1);
  p.slot(tag);
  p.actor() = learn::mlp_to_floats(network(m.actor_sizes(), Output::kTanh, seed));
  p.critic() = learn::mlp_to_floats(network(critic_sizes, Output::kLinear, seed));
  return p;
}

const std::vector<float> kObs{0.2F, -0.4F, 0.9F};

// What the actor and the critic of version `seed` say, computed by networks of their own.
Eigen::VectorXf actor_says(float seed) {
  Mlp actor = network(shapes().actor_sizes(), Output::kTanh, seed);
  Mlp::Workspace ws = actor.make_workspace(1);
  return actor.forward(Eigen::Map<const Eigen::VectorXf>(kObs.data(), 3), ws).col(0);
}
float critic_says(float seed, const Eigen::VectorXf& input) {
  Mlp critic = network(shapes().critic_sizes(), Output::kLinear, seed);
  Mlp::Workspace ws = critic.make_workspace(1);
  return critic.forward(input, ws)(0, 0);
}

// A UAV with version 0 (seed 0.1) in use.
class PolicyVersionsInUse : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(versions.offer(policy(0, 0.1F), 100));
    ASSERT_TRUE(versions.load(0, rejects));
  }
  PolicyVersions versions{shapes(), true};
  RejectCounter rejects;
  const Eigen::VectorXf joint = Eigen::VectorXf::LinSpaced(10, -1.0F, 1.0F);
};

TEST_F(PolicyVersionsInUse, ActsWithTheWeightsOfTheVersionItsSlotNeeds) {
  EXPECT_EQ(versions.copy().act(kObs), actor_says(0.1F));
  // Two more held at once, each put in use when its slot comes.
  ASSERT_FALSE(versions.offer(policy(10, 0.5F), 100));
  ASSERT_FALSE(versions.offer(policy(20, -0.3F), 100));
  ASSERT_TRUE(versions.load(10, rejects));
  EXPECT_EQ(versions.tag(), 10U);
  EXPECT_EQ(versions.copy().act(kObs), actor_says(0.5F));
  EXPECT_EQ(versions.copy().score(joint), critic_says(0.5F, joint));
  ASSERT_TRUE(versions.load(20, rejects));
  EXPECT_EQ(versions.copy().act(kObs), actor_says(-0.3F));
  EXPECT_EQ(versions.copy().score(joint), critic_says(-0.3F, joint));
  // One more after those were used, and one not there yet.
  ASSERT_FALSE(versions.offer(policy(30, 0.7F), 100));
  EXPECT_FALSE(versions.load(40, rejects));
  ASSERT_TRUE(versions.load(30, rejects));
  EXPECT_EQ(versions.copy().act(kObs), actor_says(0.7F));
  EXPECT_EQ(rejects.total(), 0U);
}

TEST_F(PolicyVersionsInUse, APolicyWhoseCriticDoesNotFitLeavesTheVersionInUse) {
  // Its actor fits, its critic (10 -> 6 -> 1) does not: neither is taken.
  ASSERT_FALSE(versions.offer(policy(10, 0.5F, {10, 6, 1}), 100));
  EXPECT_FALSE(versions.load(10, rejects));
  EXPECT_EQ(rejects.counts().at("bad_policy"), 1U);
  EXPECT_EQ(versions.tag(), 0U);
  EXPECT_EQ(versions.copy().act(kObs), actor_says(0.1F));
  EXPECT_EQ(versions.copy().score(joint), critic_says(0.1F, joint));
}

}  // namespace
}  // namespace skyweave
