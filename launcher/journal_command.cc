#include "launcher/journal_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/app/journaled_role.h"
#include "common/io/journal.h"

namespace skyweave {

void add_journal(CLI::App& app, Commands& commands) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "journal", "what a role's journal holds (DIR/journal/ROLE.journal), as one JSON line");
  cmd->add_option("FILE", *file, "a journal file")->required()->check(CLI::ExistingFile);
  commands.add(cmd, [file] {
    try {
      const JournalContents c = read_journal(*file);
      nlohmann::ordered_json j{{"file", *file},
                               {"events", c.records.size()},
                               {"bytes", c.valid_bytes},
                               {"torn_bytes", c.torn_bytes}};
      const auto at = journal_position(*file);
      j["episode"] = at ? nlohmann::json(at->episode) : nlohmann::json(nullptr);
      j["slot"] = at ? nlohmann::json(at->slot) : nlohmann::json(nullptr);
      std::cout << j.dump() << std::endl;
      return 0;
    } catch (const std::runtime_error& e) {
      std::cerr << "skyweave journal: error: " << e.what() << "\n";
      return 1;
    }
  });
}

}  // namespace skyweave
