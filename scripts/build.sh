#!/usr/bin/env bash
# Configures and builds one preset incrementally:
#   scripts/build.sh release|release-native|debug|fuzz [TARGET...]
# Without targets everything (programs, tests, benchmarks); with them only those and what they
# need, e.g. scripts/build.sh release skyweave (the launcher and the role programs it starts).
set -euo pipefail
preset=${1:?usage: scripts/build.sh release|release-native|debug|fuzz [TARGET...]}
shift
cd "$(dirname "$0")/.."
# Configured every time (a second or two): the preset's variables (e.g. SKYWEAVE_MARCH) are
# applied to a build tree made before they changed.
cmake --preset "$preset" >/dev/null
targets=()
[[ $# -gt 0 ]] && targets=(--target "$@")
cmake --build --preset "$preset" -j "$(nproc)" "${targets[@]}"
