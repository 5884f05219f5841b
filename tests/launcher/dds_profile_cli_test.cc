// A Fast DDS XML profiles file that cannot be used stops the run at once with an error naming the
// file and where it was given; Fast DDS itself would only log it and go on with its defaults.
#include <gtest/gtest.h>
#include <stdlib.h>

#include "tests/launcher/cli_util.h"

namespace skyweave {
namespace {

namespace fs = std::filesystem;
using testing::kPaper;
using testing::run_skyweave;
using testing::scratch;
using testing::write_file;

std::string swarm(const fs::path& out, const std::string& extra) {
  return "swarm --config " + kPaper + " --episodes 1 --set episode.slots=5 --out " + out.string() +
         " " + extra;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(DdsProfileCli, AMissingProfileIsNamedBeforeAnyProcessStarts) {
  const fs::path dir = scratch("profile-missing");
  const std::string missing = (dir / "missing.xml").string();
  const auto r = run_skyweave(swarm(dir / "run", "--dds-profile " + missing));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "error: dds: cannot read the XML profiles file " + missing +
                                     " (--dds-profile): No such file or directory"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "run")) << "the run started";
}

TEST(DdsProfileCli, AFileThatIsNotXmlIsNamed) {
  const fs::path dir = scratch("profile-not-xml");
  write_file(dir / "notes.xml", "udp only, please\n");
  const auto r = run_skyweave(swarm(dir / "run", "--dds-profile " + (dir / "notes.xml").string()));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "error: dds: " + (dir / "notes.xml").string() +
                                     " (--dds-profile) is not a Fast DDS XML profiles file"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "run"));
}

TEST(DdsProfileCli, ABadFileInTheEnvironmentIsNamedWithTheVariable) {
  const fs::path dir = scratch("profile-env");
  const std::string missing = (dir / "missing.xml").string();
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", missing.c_str(), 1);
  const auto r = run_skyweave(swarm(dir / "run", ""));
  ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot read the XML profiles file " + missing +
                                     " (FASTRTPS_DEFAULT_PROFILES_FILE)"))
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "run"));
}

TEST(DdsProfileCli, ARoleProgramNamesTheFileToo) {
  const fs::path dir = scratch("profile-role");
  write_file(dir / "notes.xml", "<dds><profiles>\n");  // cut short: not well-formed
  const std::string env = fs::path(SKYWEAVE_BINARY).parent_path() / "skyweave-env";
  const std::string cmd = env + " --config " + kPaper + " --run-id r --discovery-timeout 2 " +
                          "--dds-profile " + (dir / "notes.xml").string() + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) output.append(buf, n);
  const int status = ::pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_TRUE(contains(output, "skyweave-env (env): error: dds: " + (dir / "notes.xml").string() +
                                   " (--dds-profile) is not a Fast DDS XML profiles file"))
      << output;
}

}  // namespace
}  // namespace skyweave
