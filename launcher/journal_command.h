// `skyweave journal FILE`: what a role's journal (DIR/journal/ROLE.journal of a swarm run) holds,
// as one JSON line: events, bytes, the torn tail a restart would cut off, and the wire episode and
// slot of the last message (docs/commands.md). For a look at a crashed run, and for scripts that
// wait until a role has reached a slot.
#pragma once

#include "launcher/command.h"

namespace skyweave {

void add_journal(CLI::App& app, Commands& commands);

}  // namespace skyweave
