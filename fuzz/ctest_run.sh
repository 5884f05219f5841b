#!/usr/bin/env bash
# One fuzzer in the test suite (fuzz/CMakeLists.txt): replays every input of regressions/TARGET/
# (each once crashed it), then fuzzes from corpus/TARGET/ for FUZZ_TEST_SECONDS (default 8) with
# a fixed generator seed. What it finds goes to WORK, never into the committed corpus.
#   fuzz/ctest_run.sh FUZZER FUZZ_DIR WORK TARGET
set -euo pipefail
fuzzer=$1 fuzz_dir=$2 work=$3 target=$4
rm -rf "$work"
mkdir -p "$work/corpus" "$work/crashes"
regressions=$fuzz_dir/regressions/$target
if compgen -G "$regressions/*" >/dev/null; then
  echo "replaying $(ls "$regressions" | wc -l) regression inputs of $target"
  "$fuzzer" -runs=1 -timeout=10 "$regressions"/*
fi
"$fuzzer" -seed=1 -max_total_time="${FUZZ_TEST_SECONDS:-8}" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$work/crashes/" -print_final_stats=1 "$work/corpus" "$fuzz_dir/corpus/$target"
