// Running the Python 3 + matplotlib scripts that draw figures (`skyweave plot`, `skyweave
// experiment draw`). The interpreter is SKYWEAVE_PYTHON, else /usr/bin/python3 when it exists
// (Debian's python3-matplotlib serves it; a python3 of pyenv or a virtualenv earlier on PATH would
// not see it), else python3 on PATH.
#pragma once

#include <string>
#include <vector>

namespace skyweave {

std::string plot_python();

// Runs `PYTHON ARGS...` (ARGS[0] the script, which must be readable), its stdout and stderr those
// of this process, and returns its exit code; 1 when the script or the interpreter cannot be run
// or it was killed, with a message naming `who` on stderr. posix_spawnp, not system(): every
// argument reaches the script as it is, never through a shell.
int run_python(const std::string& who, const std::vector<std::string>& args);

}  // namespace skyweave
