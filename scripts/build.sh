#!/usr/bin/env bash
# Configures (once) and builds one preset incrementally: scripts/build.sh release|debug
set -euo pipefail
preset=${1:?usage: scripts/build.sh release|debug}
cd "$(dirname "$0")/.."
[[ -f build/$preset/CMakeCache.txt ]] || cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
