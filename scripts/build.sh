#!/usr/bin/env bash
# Configures (once) and builds one preset incrementally: scripts/build.sh release|debug [TARGET...]
# Without targets everything (programs, tests, benchmarks); with them only those and what they
# need, e.g. scripts/build.sh release skyweave (the launcher and the role programs it starts).
set -euo pipefail
preset=${1:?usage: scripts/build.sh release|debug [TARGET...]}
shift
cd "$(dirname "$0")/.."
[[ -f build/$preset/CMakeCache.txt ]] || cmake --preset "$preset" >/dev/null
targets=()
[[ $# -gt 0 ]] && targets=(--target "$@")
cmake --build --preset "$preset" -j "$(nproc)" "${targets[@]}"
