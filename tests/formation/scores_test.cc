// eq. (12) load balance and eq. (13) cost on hand-worked cases.
#include "common/formation/scores.h"

#include <gtest/gtest.h>

#include "tests/formation/formation_test_util.h"

namespace skyweave {
namespace {

using formation_test::closed_form_rate_bps;
using formation_test::distance_to_bs_m;
using formation_test::scene;
using formation_test::uav;

TEST(Scores, LoadBalanceAndCostOnThreeUavs) {
  // UAV 1 right above the BS, UAV 2 1 km south of it, UAV 3 at the origin.
  const Scenario s = scene(3, 3);
  const std::vector<UavStatus> st = {
      uav(1, {1000, 1000}, 10'000'000, 400.0, 0),
      uav(2, {1000, 0}, 20'000'000, 600.0, 5'000'000),
      uav(3, {0, 0}, 0, 800.0, 3'000'000),
  };
  // d_10 = 75 m (only the 100 - 25 m height), snr = 2.83898e7 / 75^2 = 5047.1,
  //   o_10 = 1e6 log2(5048.1) = 12.3015 Mbit/s, D_1 / o_10 = 0.81291 s.
  // d_20 = sqrt(1000^2 + 75^2) = 1002.81 m, snr = 28.231, o_20 = 4.86943 Mbit/s, 4.10726 s.
  // D_3 = 0: 0 s (o_30 = 3.92173 Mbit/s at 1416.2 m does not matter).
  const double t1 = 10e6 / closed_form_rate_bps(distance_to_bs_m({1000, 1000}));
  const double t2 = 20e6 / closed_form_rate_bps(distance_to_bs_m({1000, 0}));
  EXPECT_NEAR(t1, 0.81291, 1e-5);
  EXPECT_NEAR(t2, 4.10726, 1e-5);
  // b_1 = 0.81291 - (4.10726 + 0) / 2 = -1.24072; b_2 = 4.10726 - (0.81291 + 0) / 2 = 3.70081;
  // b_3 = 0 - (0.81291 + 4.10726) / 2 = -2.46008.
  const std::vector<double> b = load_balance_coefficients(s, st);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b[0], t1 - t2 / 2, 1e-9);
  EXPECT_NEAR(b[1], t2 - t1 / 2, 1e-9);
  EXPECT_NEAR(b[2], -(t1 + t2) / 2, 1e-9);
  EXPECT_NEAR(b[0], -1.24072, 1e-5);
  EXPECT_NEAR(b[1], 3.70081, 1e-5);
  EXPECT_NEAR(b[2], -2.46008, 1e-5);
  // c_i = e_hat_i + lambda D_i + covered GU bits, lambda = 1:
  // c_1 = 400 + 1e7 + 0 = 10'000'400; c_2 = 600 + 2e7 + 5e6 = 25'000'600; c_3 = 800 + 0 + 3e6.
  const std::vector<double> c = formation_costs(s, st);
  EXPECT_DOUBLE_EQ(c[0], 10'000'400.0);
  EXPECT_DOUBLE_EQ(c[1], 25'000'600.0);
  EXPECT_DOUBLE_EQ(c[2], 3'000'800.0);
}

TEST(Scores, LambdaWeighsTheBufferOnly) {
  Scenario s = scene(1, 3);
  s.formation.lambda = 0.5;
  // c = 100 + 0.5 * 4e6 + 1e6 = 3'000'100.
  EXPECT_DOUBLE_EQ(formation_costs(s, {uav(1, {0, 0}, 4'000'000, 100.0, 1'000'000)})[0],
                   3'000'100.0);
}

TEST(Scores, SingleUavHasNoOthersToCompareWith) {
  // N = 1: the mean over j != i is empty, taken as 0, so b_1 = D_1 / o_10 = 1e7 / 4.86943e6.
  const Scenario s = scene(1, 3);
  const auto b = load_balance_coefficients(s, {uav(1, {1000, 0}, 10'000'000)});
  EXPECT_NEAR(b[0], 10e6 / closed_form_rate_bps(distance_to_bs_m({1000, 0})), 1e-9);
  EXPECT_NEAR(b[0], 2.05363, 1e-5);
}

TEST(Scores, DeadUavContributesNoDelay) {
  // UAV 2 is dead with 30 Mbit stuck in its buffer: it counts like D = 0 in everyone's mean.
  const Scenario s = scene(2, 3);
  const auto b = load_balance_coefficients(
      s, {uav(1, {1000, 0}, 10'000'000), uav(2, {0, 0}, 30'000'000, 0.0, 0, false)});
  const double t1 = 10e6 / closed_form_rate_bps(distance_to_bs_m({1000, 0}));
  EXPECT_NEAR(b[0], t1, 1e-9);
  EXPECT_NEAR(b[1], -t1, 1e-9);
}

}  // namespace
}  // namespace skyweave
