// docs/configuration.md's key tables against the schema (`skyweave config keys`): every key of the
// one is in the other, with the same default and unit, so the documentation cannot drift.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/io/config.h"

namespace skyweave {
namespace {

struct DocRow {
  std::string default_value, unit;
};

// The rows "| `key` | type | default | unit | allowed | meaning |" of the document's tables.
std::map<std::string, DocRow> documented_keys(const std::string& file) {
  std::ifstream in(file);
  std::map<std::string, DocRow> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream cells_in(line.substr(1));
    for (std::string cell; std::getline(cells_in, cell, '|');) {
      const auto start = cell.find_first_not_of(' ');
      const auto end = cell.find_last_not_of(' ');
      cells.push_back(start == std::string::npos ? "" : cell.substr(start, end - start + 1));
    }
    if (cells.size() < 6) continue;
    const std::string key = cells[0].substr(1, cells[0].size() - 2);  // without the backticks
    rows[key] = {cells[2], cells[3]};
  }
  return rows;
}

TEST(ConfigDoc, EveryKeyIsDocumentedWithTheSchemasDefaultAndUnit) {
  const auto documented =
      documented_keys(std::string(SKYWEAVE_SOURCE_DIR) + "/docs/configuration.md");
  ASSERT_GT(documented.size(), 50u) << "the key tables were not found";
  std::size_t schema_keys = 0;
  for (const ConfigKeyDoc& k : config_key_docs()) {
    ++schema_keys;
    const auto row = documented.find(k.key);
    if (row == documented.end()) {
      ADD_FAILURE() << k.key << " is not in docs/configuration.md";
      continue;
    }
    EXPECT_EQ(row->second.default_value, k.default_value)
        << k.key << ": the default in docs/configuration.md";
    EXPECT_EQ(row->second.unit, k.unit) << k.key << ": the unit in docs/configuration.md";
  }
  // And no row for a key the schema does not have.
  EXPECT_EQ(documented.size(), schema_keys);
}

TEST(ConfigDoc, TheKeyCountInTheTextIsTheSchemas) {
  std::ifstream in(std::string(SKYWEAVE_SOURCE_DIR) + "/docs/configuration.md");
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string doc = text.str();
  ASSERT_TRUE(std::regex_search(doc, m, std::regex(R"(every key of the schema \((\d+)\))")));
  EXPECT_EQ(std::stoul(m[1]), config_key_docs().size());
}

}  // namespace
}  // namespace skyweave
