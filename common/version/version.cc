#include "common/version/version.h"

namespace skyweave {
namespace {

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
