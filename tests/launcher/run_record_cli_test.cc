// `skyweave --version` end to end: the build says what it is, checked against what the test knows
// on its own (git, the compiler's macros, the CMake options).
#include <gtest/gtest.h>

#include <regex>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::run_skyweave;

// The compiler as CMake names it, from the macros of the compiler that built this test (the
// same one that built skyweave).
std::string this_compiler() {
#if defined(__clang__)
  return "Clang " + std::to_string(__clang_major__) + "." + std::to_string(__clang_minor__) + "." +
         std::to_string(__clang_patchlevel__);
#elif defined(__GNUC__)
  return "GNU " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
         std::to_string(__GNUC_PATCHLEVEL__);
#else
  return "";
#endif
}

TEST(RunRecordCli, VersionNamesTheCommitCompilerAndTarget) {
  const auto r = run_skyweave("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind(std::string("skyweave ") + SKYWEAVE_EXPECTED_VERSION + "\n", 0), 0u)
      << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("commit: (\\S+)\n"))) << r.output;
  const std::string head = testing::source_head();
  if (!head.empty()) {
    EXPECT_EQ(head.rfind(testing::described_hash(m[1]), 0), 0u) << r.output;
  }
  if (!this_compiler().empty()) {
    EXPECT_NE(r.output.find("compiler: " + this_compiler() + "\n"), std::string::npos) << r.output;
  }
  const std::string march = SKYWEAVE_EXPECTED_MARCH;
  EXPECT_NE(
      r.output.find(march.empty() ? "target: the compiler's default" : "target: -march=" + march),
      std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace skyweave
