#include "common/io/config_tree.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <sstream>

#include "common/io/config.h"
#include "common/io/config_schema.h"

namespace skyweave {
namespace {

std::string parent_of(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string join_prefix(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

// A section is a dotted prefix of some key, or a reserved (still empty) section.
bool is_section(const std::string& name) {
  const auto& reserved = config_reserved_sections();
  if (std::find(reserved.begin(), reserved.end(), name) != reserved.end()) return true;
  const std::string prefix = name + ".";
  return std::any_of(config_schema().begin(), config_schema().end(),
                     [&](const SchemaEntry& e) { return e.key.rfind(prefix, 0) == 0; });
}

// The names allowed directly under `section` ("" = the top level), in schema order.
std::string children_of(const std::string& section) {
  std::vector<std::string> names;
  const std::string prefix = section.empty() ? "" : section + ".";
  auto add = [&](const std::string& key) {
    if (key.rfind(prefix, 0) != 0) return;
    const std::string rest = key.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const auto& entry : config_schema()) add(entry.key);
  for (const auto& reserved : config_reserved_sections()) add(reserved);
  if (names.empty()) return "no keys yet";
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

// The deepest section that is a prefix of `key`, for the allowed list of an unknown key.
std::string known_parent(const std::string& key) {
  std::string parent = parent_of(key);
  while (!parent.empty() && !is_section(parent)) parent = parent_of(parent);
  return parent;
}

[[noreturn]] void fail_unknown(const Origin& origin, const std::string& key) {
  config_fail(origin, key, "unknown key", children_of(known_parent(key)));
}

void walk(const YAML::Node& map, const std::string& prefix, const std::string& file,
          ConfigTree& tree) {
  // By value: yaml-cpp's iterator hands out a temporary pair, so `it->first` would dangle.
  for (const auto pair : map) {
    const YAML::Node& name_node = pair.first;
    const YAML::Node& value = pair.second;
    // The key's own line: a value-less key (`bs.height:`) has a null value with no useful mark.
    const Origin origin{file, name_node.Mark().line + 1};
    if (!name_node.IsScalar()) {
      config_fail(origin, prefix.empty() ? "(top level)" : prefix,
                  describe_node(name_node) + " is not a key name", children_of(prefix));
    }
    const std::string key = join_prefix(prefix, name_node.Scalar());
    if (find_schema_entry(key) != nullptr) {
      if (tree.count(key) != 0) {
        config_fail(origin, key,
                    "given twice (first on line " + std::to_string(tree.at(key).origin.line) + ")",
                    "each key once");
      }
      tree[key] = ConfigValue{key, value, origin};
    } else if (is_section(key)) {
      if (value.IsNull()) continue;
      if (!value.IsMap()) {
        config_fail(origin, key, describe_node(value) + " is not a map",
                    "a map of " + children_of(key));
      }
      walk(value, key, file, tree);
    } else {
      fail_unknown(origin, key);
    }
  }
}

// Where each of the first `limit` documents of `yaml_text` starts; the events themselves go
// nowhere.
class DocumentStarts final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  std::vector<YAML::Mark> starts;
};

std::vector<YAML::Mark> document_starts(const std::string& yaml_text,
                                        const std::string& source_name, std::size_t limit) {
  std::istringstream in(yaml_text);
  YAML::Parser parser(in);
  DocumentStarts handler;
  try {
    while (handler.starts.size() < limit && parser.HandleNextDocument(handler)) {
    }
  } catch (const YAML::Exception& e) {
    throw ConfigError("config error: " + Origin{source_name, e.mark.line + 1}.where() +
                      ": YAML syntax error: " + e.msg);
  }
  return handler.starts;
}

}  // namespace

ConfigTree read_config_tree(const std::string& yaml_text, const std::string& source_name) {
  // yaml-cpp 0.7 (Debian 12) never returns from LoadAll on a text where no node can start (a ','
  // at the top level): the parser reports an empty document again and again without moving on,
  // and LoadAll keeps them all until memory runs out. So the documents are counted first, up to
  // two, and a second one that starts where the first did is the syntax error it stands for.
  const std::vector<YAML::Mark> starts = document_starts(yaml_text, source_name, 2);
  if (starts.empty()) throw ConfigError("config error: " + source_name + ": empty configuration");
  if (starts.size() > 1 && starts[1].pos == starts[0].pos) {
    throw ConfigError("config error: " + Origin{source_name, starts[0].line + 1}.where() +
                      ": YAML syntax error: no node can start here");
  }
  if (starts.size() > 1) {
    throw ConfigError("config error: " + Origin{source_name, starts[1].line + 1}.where() +
                      ": more than one YAML document (allowed: one map of sections)");
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("config error: " + Origin{source_name, e.mark.line + 1}.where() +
                      ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    throw ConfigError("config error: " + Origin{source_name, root.Mark().line + 1}.where() +
                      ": the top level is " + describe_node(root) +
                      ", not a map (allowed: a map of " + children_of("") + ")");
  }
  ConfigTree tree;
  walk(root, "", source_name, tree);
  return tree;
}

void apply_config_overrides(ConfigTree& tree, const std::vector<std::string>& overrides) {
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    const std::string& text = overrides[i];
    const Origin origin{"--set", static_cast<int>(i) + 1};
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      config_fail(origin, text, eq == 0 ? "no key before '='" : "no '=' in the override",
                  "KEY=VALUE");
    }
    const std::string key = text.substr(0, eq);
    const SchemaEntry* entry = find_schema_entry(key);
    if (entry == nullptr) {
      if (is_section(key)) config_fail(origin, key, "is a section, not a key", children_of(key));
      fail_unknown(origin, key);
    }
    YAML::Node value;
    try {
      value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      config_fail(origin, key, "YAML syntax error in the value: " + e.msg, entry->allowed);
    }
    tree[key] = ConfigValue{key, value, origin};
  }
}

}  // namespace skyweave
