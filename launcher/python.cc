#include "launcher/python.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

extern char** environ;

namespace skyweave {

std::string plot_python() {
  const char* overridden = std::getenv("SKYWEAVE_PYTHON");
  if (overridden && *overridden) return overridden;
  return ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
}

int run_python(const std::string& who, const std::vector<std::string>& script_args) {
  const std::string python = plot_python();
  if (script_args.empty() || ::access(script_args[0].c_str(), R_OK) != 0) {
    std::cerr << who << ": error: cannot read the script "
              << (script_args.empty() ? "" : script_args[0]) << ": " << std::strerror(errno)
              << "\n";
    return 1;
  }
  std::vector<std::string> args = {python};
  args.insert(args.end(), script_args.begin(), script_args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  pid_t pid = 0;
  const int error = ::posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (error != 0) {
    std::cerr << who << ": error: cannot run " << python << ": " << std::strerror(error)
              << " (apt install python3-matplotlib)\n";
    return 1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::cerr << who << ": error: waitpid: " << std::strerror(errno) << "\n";
      return 1;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  std::cerr << who << ": error: " << python << " was killed by signal " << WTERMSIG(status) << "\n";
  return 1;
}

}  // namespace skyweave
