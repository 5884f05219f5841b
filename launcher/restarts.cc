#include "launcher/restarts.h"

#include <spdlog/spdlog.h>

#include <stdexcept>
#include <utility>

namespace skyweave {
namespace {

std::string position_text(const std::optional<JournalPosition>& at) {
  if (!at) return "before its first message";
  return "at episode " + std::to_string(at->episode) + ", slot " + std::to_string(at->slot);
}

}  // namespace

Restarts::Restarts(std::map<std::string, std::filesystem::path> journals, int limit)
    : journals_(std::move(journals)), limit_(limit) {}

std::optional<std::string> Restarts::on_failure(const ChildSpec& child, const std::string& cause) {
  std::optional<JournalPosition> at;
  const auto journal = journals_.find(child.name);
  if (journal == journals_.end()) return child.name + " " + cause;
  try {
    at = journal_position(journal->second);
  } catch (const std::runtime_error& e) {
    return child.name + " " + cause + ", and its journal cannot be read: " + e.what();
  }
  Streak& streak = streaks_[child.name];
  streak.deaths = streak.deaths > 0 && streak.at == at ? streak.deaths + 1 : 1;
  streak.at = at;
  if (streak.deaths > limit_) {
    return child.name + " died " + std::to_string(streak.deaths) + " times in a row " +
           position_text(at) + " (last: " + cause + "); not restarted again (--restart-limit " +
           std::to_string(limit_) + ")";
  }
  restarts_.push_back(Restart{child.name, at ? static_cast<int>(at->episode) : -1,
                              at ? static_cast<int>(at->slot) : -1, cause});
  spdlog::warn("swarm: {} {} {}; starting it again on its journal", child.name,
               cause.starts_with("killed") ? "was " + cause : cause, position_text(at));
  // The dead participant's shared-memory files stay while its peers have them mapped; its
  // successor takes a participant id of its own (DdsOptions::rejoin), so new ports. The run's
  // files are removed when it ends.
  return std::nullopt;
}

}  // namespace skyweave
