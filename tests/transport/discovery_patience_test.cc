// DiscoveryPatience: the discovery timeout as a window that restarts on progress and grows with
// the run's size, with times and counts worked by hand.
#include "common/transport/discovery_patience.h"

#include <gtest/gtest.h>

#include <chrono>

namespace skyweave {
namespace {

using Clock = DiscoveryPatience::Clock;
using std::chrono::milliseconds;

TEST(DiscoveryPatience, TheWindowIsTheTimeoutUpTo64ParticipantsThenGrowsWithThem) {
  const auto t0 = Clock::now();
  EXPECT_DOUBLE_EQ(DiscoveryPatience(60, 5, t0, 0).window_s(), 60.0);   // N = 3
  EXPECT_DOUBLE_EQ(DiscoveryPatience(60, 64, t0, 0).window_s(), 60.0);  // 64 / 64 = 1
  EXPECT_DOUBLE_EQ(DiscoveryPatience(60, 128, t0, 0).window_s(), 120.0);
  // N = 256: env, bs, 256 UAVs and the launcher; 60 x 259 / 64 = 242.8125.
  EXPECT_DOUBLE_EQ(DiscoveryPatience(60, 259, t0, 0).window_s(), 242.8125);
}

TEST(DiscoveryPatience, ProgressStartsANewWindowAndAWindowWithoutItEndsTheWait) {
  const auto t0 = Clock::now();
  DiscoveryPatience p(2, 3, t0, 4);  // a 2 s window from t0, 4 endpoints matched then
  EXPECT_FALSE(p.due(t0 + milliseconds(1999)));
  EXPECT_FALSE(p.exhausted(t0 + milliseconds(1999), 4));  // not due yet: no verdict
  ASSERT_TRUE(p.due(t0 + milliseconds(2000)));
  // 7 at the end of the first window: progress, a new window until t0 + 4.5 s.
  EXPECT_FALSE(p.exhausted(t0 + milliseconds(2500), 7));
  EXPECT_FALSE(p.due(t0 + milliseconds(4499)));
  ASSERT_TRUE(p.due(t0 + milliseconds(4500)));
  // Still 7 at its end: a whole window without progress.
  EXPECT_TRUE(p.exhausted(t0 + milliseconds(4500), 7));
}

TEST(DiscoveryPatience, ARestartGivesAWholeWindowWithoutProgress) {
  const auto t0 = Clock::now();
  DiscoveryPatience p(1, 3, t0, 5);
  p.restart(t0 + milliseconds(1500), 5);  // same count: the window still starts again
  EXPECT_FALSE(p.due(t0 + milliseconds(2499)));
  EXPECT_TRUE(p.exhausted(t0 + milliseconds(2500), 5));
}

TEST(DiscoveryPatience, ACountThatFellIsAChangeToo) {
  // A peer that went away unmatches endpoints: the count changed, discovery is not stuck.
  const auto t0 = Clock::now();
  DiscoveryPatience p(1, 3, t0, 10);
  EXPECT_FALSE(p.exhausted(t0 + milliseconds(1000), 9));
  EXPECT_TRUE(p.exhausted(t0 + milliseconds(2000), 9));
}

}  // namespace
}  // namespace skyweave
