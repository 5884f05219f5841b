#include "common/io/config_value.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/io/config.h"

namespace skyweave {
namespace {

// yaml-cpp tags a quoted scalar "!" and a plain one "?"; `"5"` is then text, not a number, so a
// typo like `v_max_mps: "20 "` cannot slip through as 20.
bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

// The scalar as a finite double, or false. Rejects trailing garbage, `.inf` and `nan`.
bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  out = std::strtod(begin, &end);
  return end == begin + text.size() && std::isfinite(out);
}

}  // namespace

std::string Origin::where() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line);
}

void config_fail(const Origin& origin, const std::string& key, const std::string& what,
                 const std::string& allowed) {
  throw ConfigError("config error: " + origin.where() + ": " + key + ": " + what +
                    " (allowed: " + allowed + ")");
}

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return "any number";
}

std::string Range::describe_as(const std::string& noun) const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) return noun + " in " + describe();
  if (has_lo || has_hi) return noun + " " + describe();
  return noun;
}

std::string format_number(double v) {
  // Integral values print without an exponent (1000000, not 1e+06) as long as every digit is
  // exact; anything else takes the shortest text that reads back bit for bit.
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

std::string format_point(Vec2 p) {
  // Appends rather than `"(" + ...`: GCC 12 at -O3 reports a false -Wrestrict on the latter.
  std::string out = "(";
  out += format_number(p.x);
  out += ", ";
  out += format_number(p.y);
  out += ')';
  return out;
}

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return is_quoted(node) ? "\"" + node.Scalar() + "\"" : node.Scalar();
    default:
      return "nothing";
  }
}

Origin element_origin(const ConfigValue& parent, const YAML::Node& element) {
  // An override is one command-line argument: its elements have no lines of their own.
  if (parent.origin.is_default || parent.origin.file == "--set") return parent.origin;
  const int line = element.Mark().line;
  return line >= 0 ? Origin{parent.origin.file, line + 1} : parent.origin;
}

ConfigValue element_value(const ConfigValue& parent, std::size_t index) {
  const YAML::Node element = parent.node[index];
  return {parent.key + "[" + std::to_string(index) + "]", element, element_origin(parent, element)};
}

double read_number(const ConfigValue& v, const Range& range) {
  double out = 0.0;
  if (!v.node.IsScalar() || is_quoted(v.node) || !parse_double(v.node.Scalar(), out)) {
    config_fail(v.origin, v.key, describe_node(v.node) + " is not a number",
                range.describe_as("a number"));
  }
  if (!range.contains(out)) {
    config_fail(v.origin, v.key, v.node.Scalar() + " is out of range", range.describe());
  }
  return out;
}

std::int64_t read_integer(const ConfigValue& v, const Range& range) {
  double out = 0.0;
  // 2^63 as a double bounds what fits into int64 without overflow in the cast below.
  constexpr double kLimit = 9223372036854775808.0;
  if (!v.node.IsScalar() || is_quoted(v.node) || !parse_double(v.node.Scalar(), out) ||
      out != std::floor(out)) {
    config_fail(v.origin, v.key, describe_node(v.node) + " is not an integer",
                range.describe_as("an integer"));
  }
  if (std::fabs(out) >= kLimit) {
    config_fail(v.origin, v.key, v.node.Scalar() + " does not fit a 64-bit integer",
                range.describe_as("an integer"));
  }
  if (!range.contains(out)) {
    config_fail(v.origin, v.key, v.node.Scalar() + " is out of range", range.describe());
  }
  return static_cast<std::int64_t>(out);
}

std::uint64_t read_unsigned(const ConfigValue& v) {
  const std::string allowed = "an integer in [0, 18446744073709551615]";
  const std::string text = v.node.IsScalar() ? v.node.Scalar() : "";
  std::uint64_t out = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), out);
  if (!v.node.IsScalar() || is_quoted(v.node) || text.empty() || result.ec != std::errc() ||
      result.ptr != text.data() + text.size()) {
    config_fail(v.origin, v.key, describe_node(v.node) + " is not a non-negative integer", allowed);
  }
  return out;
}

std::string read_string(const ConfigValue& v, const std::string& allowed) {
  if (!v.node.IsScalar()) {
    config_fail(v.origin, v.key, describe_node(v.node) + " is not a string", allowed);
  }
  return v.node.Scalar();
}

void require_list(const ConfigValue& v, const std::string& allowed) {
  if (!v.node.IsSequence()) {
    config_fail(v.origin, v.key, describe_node(v.node) + " is not a list", allowed);
  }
}

Vec2 read_point(const ConfigValue& v, const std::string& allowed) {
  require_list(v, allowed);
  if (v.node.size() != 2) {
    config_fail(v.origin, v.key,
                "a list of " + std::to_string(v.node.size()) + " values is not an [x, y] pair",
                allowed);
  }
  const Vec2 p{read_number(element_value(v, 0), Range::any()),
               read_number(element_value(v, 1), Range::any())};
  return p;
}

}  // namespace skyweave
