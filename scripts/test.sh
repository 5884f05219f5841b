#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the sanitizer build (ASan + UBSan) and
# runs every test with ctest. Long experiments and benchmarks have their own commands.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
scripts/build.sh debug
ctest --preset debug -j "$(nproc)" "$@"
