#include "common/learn/serialize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/learn/checkpoint.h"
#include "tests/learn/meet_task.h"

namespace skyweave::learn {
namespace {

using testing::MeetTrainer;
namespace fs = std::filesystem;

bool same_bits(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

fs::path temp_file(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("skyweave_learn_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(LearnSerialize, MlpRoundTripIsBitExact) {
  Rng rng(1);
  Mlp mlp({5, 7, 3}, Output::kTanh);
  mlp.init_xavier(rng);
  mlp.params()[3] = -0.0f;   // signed zero and odd values survive too
  mlp.params()[4] = 1e-40f;  // subnormal
  const std::vector<float> f = mlp_to_floats(mlp);
  // [format 1, 3 sizes, 5, 7, 3, tanh = 1, 7*5 + 7 + 3*7 + 3 = 66 params]
  ASSERT_EQ(f.size(), 6u + 66u);
  EXPECT_EQ(f[1], 3.0f);
  EXPECT_EQ(f[5], 1.0f);
  const Mlp back = mlp_from_floats(f);
  EXPECT_EQ(back.sizes(), mlp.sizes());
  EXPECT_EQ(back.output(), Output::kTanh);
  EXPECT_TRUE(same_bits(back.params(), mlp.params()));

  Mlp into({5, 7, 3}, Output::kTanh);
  load_mlp_floats(f, into);
  EXPECT_TRUE(same_bits(into.params(), mlp.params()));
}

TEST(LearnSerialize, RejectsWrongSizesAndLengths) {
  Mlp mlp({5, 7, 3}, Output::kTanh);
  std::vector<float> f = mlp_to_floats(mlp);
  // A network of other sizes or another output kind is left as it was.
  Mlp other({5, 8, 3}, Output::kTanh);
  other.params().setConstant(0.25F);
  EXPECT_THROW(check_mlp_floats(f, other), std::invalid_argument);
  EXPECT_THROW(load_mlp_floats(f, other), std::invalid_argument);
  EXPECT_TRUE((other.params().array() == 0.25F).all());
  Mlp linear({5, 7, 3}, Output::kLinear);
  linear.params().setConstant(0.5F);
  EXPECT_THROW(load_mlp_floats(f, linear), std::invalid_argument);
  EXPECT_TRUE((linear.params().array() == 0.5F).all());
  EXPECT_NO_THROW(check_mlp_floats(f, Mlp({5, 7, 3}, Output::kTanh)));
  f.pop_back();
  EXPECT_THROW(mlp_from_floats(f), std::invalid_argument);
  EXPECT_THROW(mlp_from_floats(std::vector<float>{2.0f, 2.0f}), std::invalid_argument);
}

// Policy samples and checkpoints carry the layer sizes as floats: a size that is no whole number
// in [1, 2^24] (1e32 does not even convert to int) is named, and sizes whose parameters the floats
// do not hold are rejected before the network is built (1e5 x 1e5 would be 10^10 floats).
TEST(LearnSerialize, RejectsLayerSizesOutOfRangeBeforeBuildingTheNetwork) {
  const auto error = [](std::vector<float> f) -> std::string {
    try {
      mlp_from_floats(f);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(error({1.0f, 2.0f, 1e32f, 3.0f, 0.0f}).find("layer size"), std::string::npos);
  EXPECT_NE(error({1.0f, 2.0f, 2.5f, 3.0f, 0.0f}).find("not a whole number in [1, 2^24]"),
            std::string::npos);
  EXPECT_NE(error({1.0f, -3.0f, 2.0f, 3.0f, 0.0f}).find("bad layer count"), std::string::npos);
  EXPECT_NE(error({1.0f, std::nanf(""), 2.0f, 3.0f, 0.0f}).find("bad layer count"),
            std::string::npos);
  // Header of 3 + 2 floats, then 3 parameters; 1e5 * 1e5 weights + 1e5 biases needed.
  EXPECT_EQ(error({1.0f, 2.0f, 1e5f, 1e5f, 0.0f, 0.0f, 0.0f, 0.0f}),
            "policy weights: 3 parameters, layer sizes need 10000100000");
}

void expect_same_state(MeetTrainer& a, MeetTrainer& b) {
  for (int i = 0; i < 2; ++i) {
    const MaddpgAgent &x = a.maddpg().agent(i), &y = b.maddpg().agent(i);
    EXPECT_TRUE(same_bits(x.actor.params(), y.actor.params()));
    EXPECT_TRUE(same_bits(x.critic.params(), y.critic.params()));
    EXPECT_TRUE(same_bits(x.target_actor.params(), y.target_actor.params()));
    EXPECT_TRUE(same_bits(x.target_critic.params(), y.target_critic.params()));
    EXPECT_TRUE(same_bits(x.actor_opt.m(), y.actor_opt.m()));
    EXPECT_TRUE(same_bits(x.critic_opt.v(), y.critic_opt.v()));
    EXPECT_EQ(x.critic_opt.t(), y.critic_opt.t());
  }
  EXPECT_EQ(a.replay().data(), b.replay().data());
  EXPECT_EQ(a.replay().head(), b.replay().head());
  EXPECT_EQ(a.env_rng().state(), b.env_rng().state());
  EXPECT_EQ(a.sample_rng().state(), b.sample_rng().state());
}

TEST(Checkpoint, RoundTripIsBitExactAndTrainingContinuesIdentically) {
  const fs::path path = temp_file("round_trip.ckpt");
  MeetTrainer a(21);
  for (int e = 0; e < 80; ++e) a.train_step();
  const Rng rngs_a[] = {a.env_rng(), a.sample_rng()};
  write_checkpoint(path, a.maddpg(), a.replay(), rngs_a);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));

  MeetTrainer b(99);  // other weights, empty replay, other generators
  Rng rngs_b[] = {b.env_rng(), b.sample_rng()};
  read_checkpoint(path, b.maddpg(), b.replay(), rngs_b);
  b.env_rng() = rngs_b[0];
  b.sample_rng() = rngs_b[1];
  expect_same_state(a, b);
  EXPECT_EQ(encode_checkpoint(a.maddpg(), a.replay(), rngs_a),
            encode_checkpoint(b.maddpg(), b.replay(), rngs_b));

  // A resumed run ends where the uninterrupted one does.
  for (int e = 0; e < 30; ++e) {
    a.train_step();
    b.train_step();
  }
  expect_same_state(a, b);
  fs::remove_all(path.parent_path());
}

std::string load_error(const fs::path& path) {
  MeetTrainer t(1);
  Rng rngs[] = {t.env_rng(), t.sample_rng()};
  try {
    read_checkpoint(path, t.maddpg(), t.replay(), rngs);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, TornShortOrCorruptFilesAreRejected) {
  const fs::path path = temp_file("torn.ckpt");
  MeetTrainer a(3);
  for (int e = 0; e < 70; ++e) a.train_step();
  const Rng rngs[] = {a.env_rng(), a.sample_rng()};
  write_checkpoint(path, a.maddpg(), a.replay(), rngs);
  const auto full = fs::file_size(path);

  fs::resize_file(path, full - 100);  // torn: the tail never reached the disk
  EXPECT_NE(load_error(path).find("truncated or torn"), std::string::npos) << load_error(path);
  fs::resize_file(path, 10);  // shorter than the header
  EXPECT_NE(load_error(path).find("shorter than the 32-byte header"), std::string::npos);

  write_checkpoint(path, a.maddpg(), a.replay(), rngs);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(full / 2));
    f.put('\x5a');
  }
  EXPECT_NE(load_error(path).find("checksum"), std::string::npos) << load_error(path);
  EXPECT_NE(load_error(path.string() + ".missing").find("cannot open"), std::string::npos);
  fs::remove_all(path.parent_path());
}

TEST(Checkpoint, ShapeMismatchIsNamed) {
  const fs::path path = temp_file("shape.ckpt");
  MeetTrainer a(3);
  const Rng rngs[] = {a.env_rng()};  // one generator where the reader expects two
  write_checkpoint(path, a.maddpg(), a.replay(), rngs);
  EXPECT_NE(load_error(path).find("generator count"), std::string::npos) << load_error(path);
  fs::remove_all(path.parent_path());
}

}  // namespace
}  // namespace skyweave::learn
