// Running the real `skyweave` binary from tests: exit code, stderr, and files of the run directory.
#pragma once

#include <sys/types.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace skyweave::testing {

// configs/paper.yaml of the source tree.
inline const std::string kPaper = std::string(SKYWEAVE_SOURCE_DIR) + "/configs/paper.yaml";

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// A shell command line, its stderr joined to its stdout.
inline CommandResult run_shell(const std::string& command) {
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `env` is prepended to the command line as the shell reads it: "NAME=VALUE ..." for the child.
inline CommandResult run_skyweave(const std::string& args, const std::string& env = "") {
  return run_shell(env + std::string(SKYWEAVE_BINARY) + " " + args);
}

// The commit the source tree is at (`git rev-parse HEAD`), empty when it is no git checkout: what
// a build of it must name, found without the build's own code.
inline std::string source_head() {
  const std::string cmd =
      "git -C '" + std::string(SKYWEAVE_SOURCE_DIR) + "' rev-parse HEAD 2>/dev/null";
  std::string out;
  if (FILE* pipe = ::popen(cmd.c_str(), "r")) {
    char buf[128];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
    if (::pclose(pipe) != 0) out.clear();
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// The abbreviated hash of a `git describe --always --dirty` text ("249610c-dirty",
// "v1.0-3-g249610c").
inline std::string described_hash(std::string described) {
  const std::string dirty = "-dirty";
  if (described.size() > dirty.size() &&
      described.compare(described.size() - dirty.size(), dirty.size(), dirty) == 0) {
    described.resize(described.size() - dirty.size());
  }
  const auto g = described.rfind("-g");
  return g == std::string::npos ? described : described.substr(g + 2);
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh directory under the test temp dir, named after the test.
inline std::filesystem::path scratch(const std::string& name) {
  auto dir = std::filesystem::path(::testing::TempDir()) / ("skyweave-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The pids of the live role programs (skyweave-env, -bs, -uav) whose command line, its arguments
// joined by spaces and ended by one, holds `needle`: "--run-id R ", "--journal FILE ".
inline std::vector<pid_t> role_processes_with(const std::string& needle) {
  std::vector<pid_t> pids;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read_file(entry.path() / "cmdline");
    const std::string program = cmdline.substr(0, cmdline.find('\0'));
    if (std::filesystem::path(program).filename().string().rfind("skyweave-", 0) != 0) continue;
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    if (cmdline.find(needle) != std::string::npos) pids.push_back(std::stoi(name));
  }
  return pids;
}

}  // namespace skyweave::testing
