// UavRole in learning runs (N = 2, this UAV = 1), driven message by message through a fake port.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/learn/mlp.h"
#include "common/learn/serialize.h"
#include "tests/transport/recording_port.h"
#include "uav_agent/uav_role.h"

namespace skyweave {
namespace {

constexpr int kObs = 11;     // 9 + 2 (N - 1)
constexpr int kCritic = 26;  // 2 (11 + 2): [o_1; o_2; a_1; a_2]
constexpr int kMyAx = 22, kPeerAx = 24;

using FakePort = testing::RecordingPort;

Config config(const std::string& algo, const std::string& extra = "") {
  // One hidden unit per network, no exploration noise: the actions are known in closed form.
  return parse_config("uavs:\n  count: 2\nlearn:\n  algo: " + algo +
                          "\n  actor_hidden: [1]\n  critic_hidden: [1]\n  sync_every: 3\n"
                          "  noise_sigma: 0\n  epsilon: 0\n" +
                          extra,
                      "uav_learning_test.yaml");
}
const std::string kRealtime = "clock:\n  mode: realtime\n";

// features[0] = 0.4 + 0.1 slot drives the actor; the rest are filler.
std::vector<float> features(std::uint32_t slot) {
  std::vector<float> f(kObs);
  for (int k = 0; k < kObs; ++k) f[k] = 0.01F * static_cast<float>(k);
  f[0] = 0.4F + 0.1F * static_cast<float>(slot);
  return f;
}

msg::Observation observation(std::uint32_t episode, std::uint32_t slot, bool done = false,
                             double reward = 0.0) {
  msg::Observation o;
  o.run_id() = "r";
  o.episode(episode);
  o.slot(slot);
  o.uav(1);
  o.x(100.0);
  o.y(-50.0);
  o.battery_j(250'000.0);
  o.sensed_bits(500'000);
  o.alive(true);
  o.reward(reward);
  o.done(done);
  o.features() = features(slot);
  return o;
}

// Actor {11, 1, 2}: h = relu(o[0]), a = tanh(0.5 h, -h + 0.25).
learn::Mlp actor() {
  learn::Mlp a({kObs, 1, 2}, learn::Output::kTanh);
  a.params().setZero();
  a.weight(0)(0, 0) = 1.0F;
  a.weight(1)(0, 0) = 0.5F;
  a.weight(1)(1, 0) = -1.0F;
  a.bias(1)(1) = 0.25F;
  return a;
}

// Critic {26, 1, 1}: Q = sign (a_1x + 0.5 a_2x + 2) (the ReLU argument is >= 0.5 on [-1, 1]^2).
learn::Mlp critic(float sign) {
  learn::Mlp c({kCritic, 1, 1}, learn::Output::kLinear);
  c.params().setZero();
  c.weight(0)(0, kMyAx) = 1.0F;
  c.weight(0)(0, kPeerAx) = 0.5F;
  c.bias(0)(0) = 2.0F;
  c.weight(1)(0, 0) = sign;
  return c;
}

msg::Policy policy(std::uint64_t tag, const std::string& run = "r", float critic_sign = 1.0F) {
  msg::Policy p;
  p.run_id() = run;
  p.uav(1);
  p.version(tag);
  p.slot(tag);
  p.actor() = learn::mlp_to_floats(actor());
  p.critic() = learn::mlp_to_floats(critic(critic_sign));
  return p;
}

// The same with the actor's first output weight negated: a_x = -tanh(0.5 h).
msg::Policy flipped_policy(std::uint64_t tag) {
  msg::Policy p = policy(tag);
  learn::Mlp a = actor();
  a.weight(1)(0, 0) = -0.5F;
  p.actor() = learn::mlp_to_floats(a);
  return p;
}

msg::Proposal peer_proposal(std::uint32_t slot) {
  msg::Proposal p;
  p.run_id() = "r";
  p.episode(0);
  p.slot(slot);
  p.uav(2);
  p.actor_ax(0.3F);
  p.actor_ay(-0.2F);
  p.bo_ax(0.1F);
  p.bo_ay(0.1F);
  p.obs() = std::vector<float>(kObs, 0.5F);
  return p;
}

// At slot s: h = 0.4 + 0.1 s, a = (tanh(0.5 h), tanh(0.25 - h)).
float ax_at(std::uint32_t s) { return std::tanh(0.5F * (0.4F + 0.1F * static_cast<float>(s))); }
float ay_at(std::uint32_t s) { return std::tanh(0.25F - (0.4F + 0.1F * static_cast<float>(s))); }

TEST(UavLearning, LayeredActsOnlyWithThePolicyOfTheSyncPoint) {
  const Config c = config("layered");
  UavRole uav(c, "r", 1, "hover", 2);
  FakePort port;
  uav.on_message(observation(0, 0), port);
  EXPECT_EQ(port.all<msg::Status>().size(), 1U);
  EXPECT_TRUE(port.all<msg::UavAction>().empty());
  uav.on_message(policy(0, "other"), port);  // another run's: rejected, not used
  EXPECT_TRUE(port.all<msg::UavAction>().empty());
  uav.on_message(policy(0), port);
  auto actions = port.all<msg::UavAction>();
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_EQ(actions[0].slot(), 0U);
  EXPECT_EQ(actions[0].uav(), 1);
  EXPECT_EQ(actions[0].source(), msg::ActionSource::ACTOR);
  EXPECT_EQ(actions[0].hop(), -1);
  EXPECT_NEAR(actions[0].ax(), std::tanh(0.2), 1e-6);    // tanh(0.5 * 0.4)
  EXPECT_NEAR(actions[0].ay(), std::tanh(-0.15), 1e-6);  // tanh(0.25 - 0.4)

  // Slot 1 needs sync_point(1, 0, 3) = 0: acts at once, and reports slot 0's transition.
  port.sent.clear();
  uav.on_message(observation(0, 1, false, 0.7), port);
  auto experiences = port.all<msg::Experience>();
  ASSERT_EQ(experiences.size(), 1U);
  const msg::Experience& e = experiences[0];
  EXPECT_EQ(e.episode(), 0U);
  EXPECT_EQ(e.slot(), 0U);
  EXPECT_EQ(e.uav(), 1);
  EXPECT_EQ(e.obs(), features(0));
  EXPECT_EQ(e.next_obs(), features(1));
  ASSERT_EQ(e.action().size(), 2U);
  EXPECT_EQ(e.action()[0], static_cast<float>(actions[0].ax()));  // the executed action
  EXPECT_EQ(e.action()[1], static_cast<float>(actions[0].ay()));
  EXPECT_FLOAT_EQ(e.reward(), 0.7F);
  EXPECT_FALSE(e.done());
  actions = port.all<msg::UavAction>();
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_NEAR(actions[0].ax(), ax_at(1), 1e-6);
  EXPECT_NEAR(actions[0].ay(), ay_at(1), 1e-6);

  // Slot 3 needs sync_point(3, 0, 3) = 3: slot 2's transition goes out, the action waits.
  uav.on_message(observation(0, 2), port);
  port.sent.clear();
  uav.on_message(observation(0, 3), port);
  EXPECT_EQ(port.all<msg::Experience>().size(), 1U);
  EXPECT_EQ(port.all<msg::Experience>()[0].slot(), 2U);
  EXPECT_TRUE(port.all<msg::UavAction>().empty());
  uav.on_message(policy(3), port);
  ASSERT_EQ(port.all<msg::UavAction>().size(), 1U);
  EXPECT_EQ(port.all<msg::UavAction>()[0].slot(), 3U);

  // Terminal observation: only the last transition, done.
  port.sent.clear();
  uav.on_message(observation(0, 4, true, -0.3), port);
  ASSERT_EQ(port.sent.size(), 1U);
  experiences = port.all<msg::Experience>();
  ASSERT_EQ(experiences.size(), 1U);
  EXPECT_EQ(experiences[0].slot(), 3U);
  EXPECT_TRUE(experiences[0].done());
  EXPECT_FLOAT_EQ(experiences[0].reward(), -0.3F);
  EXPECT_EQ(experiences[0].next_obs(), features(4));

  // Episode 1 starts at g = 4 (transitions 0..3): it needs the policy tagged 4, not 3's.
  port.sent.clear();
  uav.on_message(observation(1, 0), port);
  EXPECT_TRUE(port.all<msg::UavAction>().empty());
  uav.on_message(policy(4), port);
  EXPECT_EQ(port.all<msg::UavAction>().size(), 1U);

  // End of run, overtaking the terminal observation: the last transition goes out first, then
  // the final metrics, which count the wrong-run policy.
  port.sent.clear();
  msg::SlotStart end;
  end.run_id() = "r";
  end.run_end(true);
  uav.on_message(end, port);
  EXPECT_TRUE(port.sent.empty());
  EXPECT_FALSE(uav.finished());
  uav.on_message(observation(1, 1, true), port);
  ASSERT_EQ(port.sent.size(), 2U);
  ASSERT_TRUE(std::holds_alternative<msg::Experience>(port.sent[0]));
  EXPECT_EQ(std::get<msg::Experience>(port.sent[0]).episode(), 1U);
  const auto metrics = port.all<msg::Metrics>();
  ASSERT_EQ(metrics.size(), 1U);
  EXPECT_EQ(metrics[0].kind(), msg::MetricsKind::FINAL);
  std::uint64_t wrong_run = 0;
  for (const msg::Counter& counter : metrics[0].counters()) {
    if (counter.name() == "rejected.wrong_run") wrong_run = counter.value();
  }
  EXPECT_EQ(wrong_run, 1U);
  EXPECT_TRUE(uav.finished());
}

// BO-MADDPG at slot 0 with a critic Q = sign (a_1x + 0.5 a_2x + 2): the UAV proposes, waits for
// UAV 2's proposal, then executes the candidate with the higher Q.
void check_arbitration(float sign, msg::ActionSource* source) {
  SCOPED_TRACE(sign);
  const Config c = config("bo_maddpg");
  UavRole uav(c, "r", 1, "hover", 1);
  FakePort port;
  uav.on_message(observation(0, 0), port);
  EXPECT_TRUE(port.all<msg::Proposal>().empty());  // no actor before the policy
  uav.on_message(policy(0, "r", sign), port);
  const auto proposals = port.all<msg::Proposal>();
  ASSERT_EQ(proposals.size(), 1U);
  const msg::Proposal mine = proposals[0];
  EXPECT_NEAR(mine.actor_ax(), std::tanh(0.2), 1e-6);
  EXPECT_NEAR(mine.actor_ay(), std::tanh(-0.15), 1e-6);
  EXPECT_EQ(mine.obs(), features(0));
  EXPECT_TRUE(port.all<msg::UavAction>().empty());  // UAV 2's proposal is missing
  const msg::Proposal peer = peer_proposal(0);
  uav.on_message(peer, port);
  const auto actions = port.all<msg::UavAction>();
  ASSERT_EQ(actions.size(), 1U);
  const msg::UavAction& a = actions[0];

  // Closed form, with the peer's proposed actor a_2x = 0.3.
  const float q_actor = sign * (mine.actor_ax() + 0.15F + 2.0F);
  const float q_bo = sign * (mine.bo_ax() + 0.15F + 2.0F);
  EXPECT_NEAR(a.q_actor(), q_actor, 1e-5);
  EXPECT_NEAR(a.q_bo(), q_bo, 1e-5);
  // The same by a forward pass over the joint input [o_1; o_2; a_1; a_2].
  const learn::Mlp q = critic(sign);
  learn::Mlp::Workspace ws = q.make_workspace(1);
  Eigen::VectorXf x(kCritic);
  x.head(kObs) = Eigen::Map<const Eigen::VectorXf>(mine.obs().data(), kObs);
  x.segment(kObs, kObs) = Eigen::Map<const Eigen::VectorXf>(peer.obs().data(), kObs);
  x.tail(4) << mine.actor_ax(), mine.actor_ay(), peer.actor_ax(), peer.actor_ay();
  EXPECT_FLOAT_EQ(a.q_actor(), q.forward(x, ws)(0, 0));
  x(kMyAx) = mine.bo_ax();
  x(kMyAx + 1) = mine.bo_ay();
  EXPECT_FLOAT_EQ(a.q_bo(), q.forward(x, ws)(0, 0));

  EXPECT_NE(mine.bo_ax(), mine.actor_ax());
  const bool bo_wins = q_bo > q_actor;
  EXPECT_EQ(a.source(), bo_wins ? msg::ActionSource::BO : msg::ActionSource::ACTOR);
  const float ax = bo_wins ? mine.bo_ax() : mine.actor_ax();
  const float ay = bo_wins ? mine.bo_ay() : mine.actor_ay();
  EXPECT_EQ(static_cast<float>(a.ax()), ax);
  EXPECT_EQ(static_cast<float>(a.ay()), ay);

  // The transition carries the executed candidate.
  port.sent.clear();
  uav.on_message(observation(0, 1, true, 1.25), port);
  const auto experiences = port.all<msg::Experience>();
  ASSERT_EQ(experiences.size(), 1U);
  EXPECT_EQ(experiences[0].action(), (std::vector<float>{ax, ay}));
  EXPECT_FLOAT_EQ(experiences[0].reward(), 1.25F);
  EXPECT_TRUE(port.all<msg::UavAction>().empty());
  *source = a.source();
}

TEST(UavLearning, BoMaddpgPicksTheHigherQ) {
  // The BO candidate is the same in both runs (same seed): one critic prefers the larger a_1x,
  // the other the smaller, so one run executes each candidate.
  msg::ActionSource larger = msg::ActionSource::SCRIPT, smaller = msg::ActionSource::SCRIPT;
  check_arbitration(1.0F, &larger);
  check_arbitration(-1.0F, &smaller);
  EXPECT_NE(larger, smaller);
  EXPECT_NE(larger, msg::ActionSource::SCRIPT);
  EXPECT_NE(smaller, msg::ActionSource::SCRIPT);
}

TEST(UavLearning, BoMaddpgPeerProposalMayComeFirst) {
  const Config c = config("bo_maddpg");
  UavRole uav(c, "r", 1, "hover", 1);
  FakePort port;
  uav.on_message(observation(0, 0), port);
  uav.on_message(peer_proposal(0), port);
  EXPECT_TRUE(port.all<msg::UavAction>().empty());
  uav.on_message(policy(0), port);
  EXPECT_EQ(port.all<msg::Proposal>().size(), 1U);
  EXPECT_EQ(port.all<msg::UavAction>().size(), 1U);
}

// A UAV's reader of proposals hears its own writer too; it wants only its peers' (and a malformed
// id, so that it is rejected and counted), so its own never reaches the role's thread.
TEST(UavLearning, AUavWantsItsPeersProposalsNotItsOwn) {
  const Config c = config("bo_maddpg");
  const UavRole uav(c, "r", 1, "hover", 1);
  msg::Proposal p = peer_proposal(0);
  EXPECT_TRUE(uav.wants(Message(p)));
  p.uav(1);
  EXPECT_FALSE(uav.wants(Message(p)));
  p.uav(3);  // N = 2: no such UAV
  EXPECT_TRUE(uav.wants(Message(p)));
}

TEST(UavLearning, PolicyOfTheWrongShapeIsNotLoaded) {
  const Config c = config("layered");
  UavRole uav(c, "r", 1, "hover", 1);
  FakePort port;
  uav.on_message(observation(0, 0), port);
  msg::Policy wrong = policy(0);
  wrong.actor() = learn::mlp_to_floats(learn::Mlp({kObs, 2, 2}, learn::Output::kTanh));
  uav.on_message(wrong, port);
  EXPECT_TRUE(port.all<msg::UavAction>().empty());
  uav.on_message(policy(0), port);  // the right one, same tag: now it acts
  EXPECT_EQ(port.all<msg::UavAction>().size(), 1U);
}

TEST(UavLearning, RealtimeActsAtOnceWithTheNewestPolicyItHolds) {
  const Config c = config("layered", kRealtime);
  UavRole uav(c, "r", 1, "hover", 1);
  FakePort port;
  uav.on_message(observation(0, 0), port);
  EXPECT_TRUE(port.all<msg::UavAction>().empty());  // the first policy is still out
  uav.on_message(policy(0), port);
  ASSERT_EQ(port.all<msg::UavAction>().size(), 1U);
  uav.on_message(observation(0, 1), port);
  uav.on_message(observation(0, 2), port);
  // Slot 3's sync point is 3 (lockstep waits for that policy): realtime acts with tag 0.
  port.sent.clear();
  uav.on_message(observation(0, 3), port);
  auto actions = port.all<msg::UavAction>();
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_NEAR(actions[0].ax(), ax_at(3), 1e-6);
  EXPECT_EQ(port.all<msg::Experience>().at(0).missed(), false);
  uav.on_message(flipped_policy(6), port);  // beyond the 3 slots reported so far: refused
  uav.on_message(policy(3), port);
  uav.on_message(flipped_policy(3), port);  // same tag again: a duplicate, not used
  port.sent.clear();
  uav.on_message(observation(0, 4), port);
  actions = port.all<msg::UavAction>();
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_NEAR(actions[0].ax(), ax_at(4), 1e-6);
  port.sent.clear();
  uav.on_message(flipped_policy(4), port);  // newer than tag 3: used from the next slot on
  uav.on_message(observation(0, 5), port);
  actions = port.all<msg::UavAction>();
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_NEAR(actions[0].ax(), -ax_at(5), 1e-6);
}

TEST(UavLearning, RealtimeSlotOvertakenBeforeActingGoesToTheBsAsMissed) {
  const Config c = config("bo_maddpg", kRealtime);
  UavRole uav(c, "r", 1, "hover", 1);
  FakePort port;
  uav.on_message(policy(0), port);
  uav.on_message(observation(0, 0), port);
  EXPECT_EQ(port.all<msg::Proposal>().size(), 1U);
  EXPECT_TRUE(port.all<msg::UavAction>().empty());  // the peer's proposal is out
  uav.on_message(observation(0, 1), port);          // the env went on without slot 0's action
  auto experiences = port.all<msg::Experience>();
  ASSERT_EQ(experiences.size(), 1U);
  EXPECT_EQ(experiences[0].slot(), 0U);
  EXPECT_TRUE(experiences[0].missed());
  EXPECT_EQ(experiences[0].action(), (std::vector<float>{0.0F, 0.0F}));
  EXPECT_EQ(experiences[0].obs(), features(0));
  EXPECT_EQ(experiences[0].next_obs(), features(1));
  uav.on_message(peer_proposal(0), port);  // too late for slot 0
  EXPECT_TRUE(port.all<msg::UavAction>().empty());
  uav.on_message(peer_proposal(1), port);
  const auto actions = port.all<msg::UavAction>();
  ASSERT_EQ(actions.size(), 1U);
  EXPECT_EQ(actions[0].slot(), 1U);
  // The env did not apply it after all (it came after the deadline): that slot is missed too.
  port.sent.clear();
  msg::Observation late = observation(0, 2);
  late.missed(true);
  uav.on_message(late, port);
  experiences = port.all<msg::Experience>();
  ASSERT_EQ(experiences.size(), 1U);
  EXPECT_EQ(experiences[0].slot(), 1U);
  EXPECT_TRUE(experiences[0].missed());
}

}  // namespace
}  // namespace skyweave
