#include "common/util/reservoir.h"

#include <gtest/gtest.h>

#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

namespace skyweave {
namespace {

TEST(Reservoir, KeepsEverythingUntilFull) {
  Reservoir r(5, 1);
  for (int i = 0; i < 3; ++i) r.add(i * 1.5);
  EXPECT_EQ(r.values(), (std::vector<double>{0.0, 1.5, 3.0}));
  EXPECT_EQ(r.seen(), 3U);
}

TEST(Reservoir, ThenAUniformSampleOfTheWholeStream) {
  // Stream 0..99999, 1000 kept: each value is kept with probability 1/100, so the kept ones are
  // distinct stream values, their mean is near 49999.5 (standard error 28868 / sqrt(1000) = 913)
  // and about 100 of them (binomial, sd 9.5) come from the last tenth of the stream.
  Reservoir r(1000, 7);
  for (int i = 0; i < 100000; ++i) r.add(i);
  ASSERT_EQ(r.values().size(), 1000U);
  EXPECT_EQ(r.seen(), 100000U);
  const std::set<double> distinct(r.values().begin(), r.values().end());
  EXPECT_EQ(distinct.size(), 1000U);
  EXPECT_GE(*distinct.begin(), 0.0);
  EXPECT_LE(*distinct.rbegin(), 99999.0);
  const double mean = std::accumulate(r.values().begin(), r.values().end(), 0.0) / 1000.0;
  EXPECT_NEAR(mean, 49999.5, 4 * 913.0);
  const auto late =
      std::count_if(r.values().begin(), r.values().end(), [](double v) { return v >= 90000; });
  EXPECT_GE(late, 100 - 4 * 10);
  EXPECT_LE(late, 100 + 4 * 10);
}

TEST(Reservoir, TheSameSeedKeepsTheSameValues) {
  Reservoir a(10, 3), b(10, 3), c(10, 4);
  for (int i = 0; i < 1000; ++i) {
    a.add(i);
    b.add(i);
    c.add(i);
  }
  EXPECT_EQ(a.values(), b.values());
  EXPECT_NE(a.values(), c.values());
}

TEST(Reservoir, ARestoredStateGoesOnAsIfItHadNeverStopped) {
  // A stream of 3000 into 100 kept: stopped after 40 (still keeping everything) and after 1700
  // (replacing), each state restored into a reservoir of another seed, which then takes the rest.
  for (const int stop : {40, 1700}) {
    SCOPED_TRACE(stop);
    Reservoir whole(100, 11), first(100, 11), second(100, 99);
    for (int i = 0; i < 3000; ++i) whole.add(i * 0.5);
    for (int i = 0; i < stop; ++i) first.add(i * 0.5);
    second.restore(first.state());
    EXPECT_EQ(second.values(), first.values());
    for (int i = stop; i < 3000; ++i) second.add(i * 0.5);
    EXPECT_EQ(second.values(), whole.values());
    EXPECT_EQ(second.seen(), 3000U);
  }
}

TEST(Reservoir, AStateThisCapacityCannotHaveIsRefused) {
  Reservoir r(3, 1);
  for (int i = 0; i < 5; ++i) r.add(i);
  Reservoir::State too_many = r.state();
  too_many.values.push_back(9);
  Reservoir::State too_few{{1.0, 2.0}, 5, r.state().rng};  // 5 seen keep 3
  Reservoir::State early{{1.0, 2.0}, 1, r.state().rng};    // 1 seen keeps 1
  Reservoir fresh(3, 1);
  for (const Reservoir::State& bad : {too_many, too_few, early}) {
    EXPECT_THROW(fresh.restore(bad), std::invalid_argument);
  }
  EXPECT_TRUE(fresh.values().empty());
  EXPECT_EQ(fresh.seen(), 0U);
}

}  // namespace
}  // namespace skyweave
