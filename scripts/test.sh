#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the sanitizer build (ASan + UBSan) and
# runs every test with ctest. Long experiments and benchmarks have their own commands.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
scripts/build.sh debug
# Fast DDS leaves its type-object singletons to the OS at exit; see tests/lsan.supp.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
ctest --preset debug -j "$(nproc)" "$@"
