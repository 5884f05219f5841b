#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the sanitizer build (ASan + UBSan) and
# the fuzzers (clang, libFuzzer), and runs every test with ctest: the debug preset's, then the
# fuzz preset's seconds-long fuzzer runs (docs/security.md). Both run even if the first fails; the
# exit status is the first failure's. Long experiments, benchmarks and the 10-minute fuzzer runs
# (scripts/fuzz.sh) have their own commands.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
scripts/build.sh debug
scripts/build.sh fuzz
# Fast DDS leaves its type-object singletons to the OS at exit; see tests/lsan.supp.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
ctest --preset debug -j "$(nproc)" "$@" || status=$?
ctest --preset fuzz "$@" || { rc=$?; ((status)) || status=$rc; }
exit "$status"
