// The floor `bench swarm` compares with when none is asked for: the in-process one up to 64 UAVs,
// none above; a floor that was asked for stays whatever N.
#include <gtest/gtest.h>

#include "launcher/bench_command.h"

namespace skyweave {
namespace {

TEST(BenchFloor, AutoIsTheInProcessFloorUpTo64UavsAndNoneAbove) {
  EXPECT_EQ(bench_floor("auto", 1), "process");
  EXPECT_EQ(bench_floor("auto", 64), "process");
  EXPECT_EQ(bench_floor("auto", 65), "none");
  EXPECT_EQ(bench_floor("auto", 256), "none");
  EXPECT_EQ(bench_floor("process", 256), "process");
  EXPECT_EQ(bench_floor("processes", 256), "processes");
  EXPECT_EQ(bench_floor("none", 3), "none");
}

}  // namespace
}  // namespace skyweave
