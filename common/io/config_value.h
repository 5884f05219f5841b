// One configuration value as it entered (a YAML node, where it came from) and the strict readers
// that turn it into a number, a string or a point. Every reader throws ConfigError in the one
// format of common/io/config.h, so a message always names the file, the line and the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/model/geometry.h"

namespace skyweave {

// Where a value was written: FILE:LINE of the scenario file, `--set`:INDEX of an override, or the
// schema default (no line, so a message about a default says so instead of pointing at a line).
struct Origin {
  std::string file;
  int line = 0;  // 1-based; 0 for a default
  bool is_default = false;

  std::string where() const;
};

// A key's value before interpretation. `node` is never null (a null value means "use the default"
// and is dropped before reading).
struct ConfigValue {
  std::string key;
  YAML::Node node;
  Origin origin;
};

// Throws ConfigError("config error: WHERE: KEY: WHAT (allowed: ALLOWED)").
[[noreturn]] void config_fail(const Origin& origin, const std::string& key, const std::string& what,
                              const std::string& allowed);

// The allowed interval of a number. Open/closed ends matter for messages ("> 0" vs ">= 0").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range any() { return {}; }
  static Range positive() { return {.lo = 0.0, .lo_open = true}; }
  static Range non_negative() { return {.lo = 0.0}; }
  static Range closed(double lo, double hi) { return {.lo = lo, .hi = hi}; }

  bool contains(double v) const;
  // "> 0", ">= 0", "[1, 1024]", "any number".
  std::string describe() const;
  // For type errors: "a number > 0", "an integer in [1, 1024]".
  std::string describe_as(const std::string& noun) const;
};

// Shortest text that reads back to exactly the same double ("0.1", "1000000", "1e-07").
std::string format_number(double v);
// "(x, y)" with format_number.
std::string format_point(Vec2 p);

// How a node reads in a message: the scalar text, or "a map" / "a list".
std::string describe_node(const YAML::Node& node);

// The origin of an element of a list value: its own line in a file, the override's index for --set.
Origin element_origin(const ConfigValue& parent, const YAML::Node& element);
ConfigValue element_value(const ConfigValue& parent, std::size_t index);

// Strict scalar readers: a quoted scalar is a string, never a number; numbers must be finite.
double read_number(const ConfigValue& v, const Range& range);
// A number with an integral value (accepts `40e6`), as int64.
std::int64_t read_integer(const ConfigValue& v, const Range& range);
// A non-negative integer literal in the full uint64 range (the seed).
std::uint64_t read_unsigned(const ConfigValue& v);
std::string read_string(const ConfigValue& v, const std::string& allowed);
// `[x, y]`, each a finite number.
Vec2 read_point(const ConfigValue& v, const std::string& allowed);
// A list; the type error names `allowed`.
void require_list(const ConfigValue& v, const std::string& allowed);

}  // namespace skyweave
