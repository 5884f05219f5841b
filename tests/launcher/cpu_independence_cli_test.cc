// A run's results are a function of its config and seed, not of the CPU: glibc chooses the code
// of exp, log, pow, sin, ... when a program loads, by the CPU's features, and
// GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,... makes it choose as on a CPU without them. A
// short training run must give the same bytes either way.
// Emulating another CPU altogether is scripts/cpu_portability.sh (qemu, too slow for the suite).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/launcher/cli_util.h"

namespace skyweave::testing {
namespace {

namespace fs = std::filesystem;

TEST(CpuIndependence, TrainingRunIsTheSameWithTheCLibraryOfACpuWithoutAvxOrFma) {
  const fs::path dir = scratch("cpu-independence");
  // Small (40-slot episodes, 16-unit layers, batch 32: seconds under the sanitizers) but every
  // stage: BO, MADDPG updates from episode 1 on, evaluations. It differed with glibc's functions.
  const std::string args =
      "sim --algo bo_maddpg --episodes 3 --eval-every 1 --seed 5 --set episode.slots=40 "
      "--set learn.batch=32 --set learn.actor_hidden=[16,16] --set learn.critic_hidden=[16,16] "
      "--out ";
  const CommandResult own = run_skyweave(args + (dir / "own").string());
  ASSERT_EQ(own.exit_code, 0) << own.output;
  const CommandResult other = run_skyweave(
      args + (dir / "masked").string(),
      "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX512F,-AVX2,-AVX,-FMA,-FMA4,-SSE4_2,-SSE4_1 ");
  ASSERT_EQ(other.exit_code, 0) << other.output;
  for (const char* f : {"episodes.csv", "slots.csv", "eval.csv", "eval_slots.csv", "decisions.csv",
                        "checkpoints/checkpoint.bin"}) {
    const std::string a = read_file(dir / "own" / f);
    ASSERT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == read_file(dir / "masked" / f)) << f << " differs";
  }
}

}  // namespace
}  // namespace skyweave::testing
