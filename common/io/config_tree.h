// From YAML text and `--set KEY=VALUE` overrides to one value per dotted key, checked against the
// schema's key names only (unknown keys, sections that are not maps, duplicates). The values
// themselves are read and checked later by the schema entries, so an override goes through
// exactly the checks a key in the file goes through.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/io/config_value.h"

namespace skyweave {

// By dotted key. A null node stands for a key written without a value: it takes the default.
using ConfigTree = std::map<std::string, ConfigValue>;

// Throws ConfigError on a YAML syntax error, on a text without any YAML document (empty or only
// comments: "config error: FILE: empty configuration"), on more than one document, on a top level
// that is not a map and on any key that is not in the schema.
ConfigTree read_config_tree(const std::string& yaml_text, const std::string& source_name);

// Override i (1-based) is reported as `--set:i`. A VALUE is YAML (`[0, 0]`, `random`); an empty
// VALUE resets the key to its default.
void apply_config_overrides(ConfigTree& tree, const std::vector<std::string>& overrides);

}  // namespace skyweave
