#include "common/version/version.h"

#include <unistd.h>

#include <cstdio>

namespace skyweave {
namespace {

// A binary built for a newer x86-64 level than the CPU has stops with SIGILL at its first such
// instruction, saying nothing. Before main (and before other constructors: priority 101) the CPU
// is checked against the level the compiler was told; every program links this file for its
// version, so every program checks.
// (__builtin_cpu_supports takes only a string literal, hence a macro.)
#if defined(__x86_64__) && defined(__AVX512F__)
#define SKYWEAVE_X86_LEVEL "x86-64-v4"
#elif defined(__x86_64__) && defined(__AVX2__)
#define SKYWEAVE_X86_LEVEL "x86-64-v3"
#elif defined(__x86_64__) && defined(__SSE4_2__)
#define SKYWEAVE_X86_LEVEL "x86-64-v2"
#endif
#ifdef SKYWEAVE_X86_LEVEL
__attribute__((constructor(101))) void require_the_build_target() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports(SKYWEAVE_X86_LEVEL)) return;
  std::fprintf(stderr,
               "skyweave: this build generates %s code and this CPU does not have it; build "
               "one for this CPU: scripts/build.sh release-native (docs/performance.md, \"Build "
               "targets\")\n",
               SKYWEAVE_X86_LEVEL);
  ::_exit(1);
}
#endif

std::string target(const BuildInfo& b) {
  if (b.march.empty()) return "the compiler's default";
  std::string text = "-march=" + std::string(b.march);
  if (!b.march_native.empty()) text += " (" + std::string(b.march_native) + ")";
  return text;
}

std::string build_type(const BuildInfo& b) {
  return b.build_type.empty() ? "none" : std::string(b.build_type);
}

}  // namespace

std::string build_summary(std::string_view program) {
  const BuildInfo& b = build_info();
  return std::string(program) + " " + std::string(b.version) + " (commit " + std::string(b.commit) +
         "), " + std::string(b.compiler) + ", " + build_type(b) + ", " + target(b);
}

std::string version_text(std::string_view program) {
  const BuildInfo& b = build_info();
  return std::string(program) + " " + std::string(b.version) +
         "\ncommit: " + std::string(b.commit) + "\ncompiler: " + std::string(b.compiler) +
         "\nbuild type: " + build_type(b) + "\ntarget: " + target(b) +
         "\nflags: " + std::string(b.cxx_flags);
}

}  // namespace skyweave
