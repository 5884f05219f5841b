// Fuzzes the config loader (common/io/config.h): parse_config on arbitrary YAML text and `--set`
// overrides must accept it or throw ConfigError, never anything else; and a config it accepts
// must load again from what to_yaml writes of it (the resolved config of every run directory).
// Input: the YAML text, then optionally NUL and NUL-separated overrides ("KEY=VALUE").
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "common/io/config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using skyweave::ConfigError;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::size_t end = input.find('\0');
  const std::string yaml(input.substr(0, end));
  std::vector<std::string> overrides;
  while (end != std::string_view::npos) {
    const std::size_t next = input.find('\0', end + 1);
    overrides.emplace_back(
        input.substr(end + 1, next == std::string_view::npos ? next : next - end - 1));
    end = next;
  }
  std::string written;
  try {
    written = skyweave::to_yaml(skyweave::parse_config(yaml, "fuzz.yaml", overrides));
  } catch (const ConfigError&) {
    return 0;
  }
  try {
    skyweave::parse_config(written, "fuzz.yaml (written back)");
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "an accepted config does not load again from to_yaml: %s\n%s\n", e.what(),
                 written.c_str());
    std::abort();
  }
  return 0;
}
