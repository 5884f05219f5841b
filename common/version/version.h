// What this build of skyweave is: its version, the git commit it was built from, the compiler and
// the code it generates for. Fixed when the programs are built (cmake/version.cmake runs at every
// build, so a new commit shows without reconfiguring); run.json records it (docs/outputs.md), and
// `skyweave --version` and the role programs' start lines print it.
#pragma once

#include <string>
#include <string_view>

namespace skyweave {

struct BuildInfo {
  std::string_view version;     // project(VERSION) of CMakeLists.txt, "0.1.0"
  std::string_view commit;      // `git describe --always --dirty` of the source tree, or "unknown"
  std::string_view compiler;    // CMAKE_CXX_COMPILER_ID and _VERSION, "GNU 12.2.0"
  std::string_view build_type;  // CMAKE_BUILD_TYPE, "Release"
  std::string_view march;       // the -march of the compile flags, "" without one (the default)
  std::string_view march_native;  // what -march=native meant on the build machine (GCC), or ""
  std::string_view cxx_flags;     // the compile flags of the build type and the options added
};

const BuildInfo& build_info();

// "skyweave-env 0.1.0 (commit 249610c-dirty), GNU 12.2.0, Release, -march=native (rocketlake)":
// one line for logs.
std::string build_summary(std::string_view program);

// What --version prints: the program and version, then the commit, compiler, build type, target
// and flags, one per line.
std::string version_text(std::string_view program);

}  // namespace skyweave
