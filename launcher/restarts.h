// `skyweave swarm --restart on-failure`: whether a role process that died is started again
// (docs/protocol.md "Crash survival"). Each child journals what it handled (--journal); a child
// started again replays its journal and goes on. One that dies `limit` times in a row at the same
// position of its journal (the wire episode and slot of the last message it had) is not making
// progress: the run stops, naming it, the position and the last cause.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/app/journaled_role.h"
#include "common/io/summary.h"
#include "launcher/supervisor.h"

namespace skyweave {

class Restarts {
 public:
  // `journals`: the journal file of each child, by child name.
  Restarts(std::map<std::string, std::filesystem::path> journals, int limit);

  // Supervisor::FailureHandler: nullopt = start `child` again.
  std::optional<std::string> on_failure(const ChildSpec& child, const std::string& cause);

  // For summary.json, in order.
  const std::vector<Restart>& restarts() const { return restarts_; }

 private:
  struct Streak {
    std::optional<JournalPosition> at;
    int deaths = 0;
  };
  std::map<std::string, std::filesystem::path> journals_;
  int limit_;
  std::map<std::string, Streak> streaks_;
  std::vector<Restart> restarts_;
};

}  // namespace skyweave
