#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the sanitizer build (ASan + UBSan) and
# the fuzz build (clang, libFuzzer: fuzz/), and runs every test of both with ctest. Long
# experiments, benchmarks and long fuzzing runs (scripts/fuzz.sh) have their own commands.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
scripts/build.sh debug
scripts/build.sh fuzz
# Fast DDS leaves its type-object singletons to the OS at exit; see tests/lsan.supp.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
ctest --preset debug -j "$(nproc)" "$@" || status=$?
# Each fuzzer replays its regressions, then fuzzes its seeds for 8 s (fuzz/ctest_run.sh).
ctest --preset fuzz -j "$(nproc)" "$@" || status=$?
exit "$status"
