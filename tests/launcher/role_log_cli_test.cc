// The role programs' logs (docs/commands.md): spdlog lines at SPDLOG_LEVEL saying which role of
// which run on which domain, and errors whatever the level. A role alone never sees its peers, so
// it stops with a discovery error after --discovery-timeout.
#include <gtest/gtest.h>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

using testing::kPaper;
namespace fs = std::filesystem;

struct Output {
  int exit_code = -1;
  std::string text;
};

// skyweave-env with `args`, under the environment changes `environment` (an `env` prefix).
Output run_env(const std::string& environment, const std::string& args) {
  const std::string env = (fs::path(SKYWEAVE_BINARY).parent_path() / "skyweave-env").string();
  const std::string cmd = environment + " " + env + " " + args + " 2>&1";
  Output out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.text.append(buf, n);
  const int status = ::pclose(pipe);
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

Output run_env_alone(const std::string& environment) {
  return run_env(environment, "--config " + kPaper +
                                  " --run-id role-log --discovery-timeout 1 --set dds.domain=231");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RoleLogCli, TheStartLineNamesRoleRunAndDomain) {
  const Output r = run_env_alone("env -u SPDLOG_LEVEL");
  EXPECT_EQ(r.exit_code, 1) << r.text;
  // The paper's 3 UAVs; dds.discovery as the file says (auto: a role alone resolves nothing).
  EXPECT_TRUE(contains(r.text, "[info] env: run role-log, 3 UAVs, DDS domain 231, discovery auto"))
      << r.text;
  EXPECT_TRUE(contains(r.text, "[info] env: skyweave-env " SKYWEAVE_EXPECTED_VERSION " (commit "))
      << r.text;
  EXPECT_TRUE(contains(r.text, "skyweave-env (env): error: discovery")) << r.text;
}

TEST(RoleLogCli, SpdlogLevelSilencesInfoButNotErrors) {
  const Output r = run_env_alone("env SPDLOG_LEVEL=warn");
  EXPECT_EQ(r.exit_code, 1) << r.text;
  EXPECT_FALSE(contains(r.text, "[info]")) << r.text;
  EXPECT_TRUE(contains(r.text, "skyweave-env (env): error: discovery")) << r.text;
}

TEST(RoleLogCli, RoleProgramsHaveTheVersionToo) {
  const Output r = run_env("env", "--version");
  EXPECT_EQ(r.exit_code, 0) << r.text;
  EXPECT_EQ(r.text.rfind(std::string("skyweave-env ") + SKYWEAVE_EXPECTED_VERSION + "\n", 0), 0u)
      << r.text;
}

}  // namespace
}  // namespace skyweave
