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
  struct Args {
    std::string file;
    std::size_t tail = 0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "journal", "what a role's journal holds (DIR/journal/ROLE.journal), as one JSON line");
  cmd->add_option("FILE", a->file, "a journal file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--tail", a->tail, "also print the last K events, one per line");
  commands.add(cmd, [a] {
    const std::string& file = a->file;
    try {
      const JournalContents c = read_journal(file);
      nlohmann::ordered_json j{{"file", file},
                               {"events", c.records.size()},
                               {"bytes", c.valid_bytes},
                               {"torn_bytes", c.torn_bytes}};
      const auto at = journal_position(file);
      j["episode"] = at ? nlohmann::json(at->episode) : nlohmann::json(nullptr);
      j["slot"] = at ? nlohmann::json(at->slot) : nlohmann::json(nullptr);
      std::cout << j.dump() << std::endl;
      if (a->tail > 0) {
        const std::vector<std::string> events = describe_journal(file);
        const std::size_t from = events.size() > a->tail ? events.size() - a->tail : 0;
        for (std::size_t k = from; k < events.size(); ++k) std::cout << events[k] << "\n";
      }
      return 0;
    } catch (const std::runtime_error& e) {
      std::cerr << "skyweave journal: error: " << e.what() << "\n";
      return 1;
    }
  });
}

}  // namespace skyweave
