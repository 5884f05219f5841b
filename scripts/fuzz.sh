#!/usr/bin/env bash
# Fuzzes the input readers (fuzz/, docs/security.md): builds the fuzz preset if needed (clang,
# libFuzzer, ASan + UBSan, line coverage) and runs each fuzzer for SECONDS from its working
# corpus build/fuzz/corpus/TARGET (the seeds of fuzz/corpus/TARGET, then what earlier runs found),
# one at a time. Prints per target the runs, exec/s, corpus size, libFuzzer's cov/ft and the line
# coverage of the target's reader files over the final corpus; exits 1 if a target crashed (the
# input is in build/fuzz/crashes/TARGET/: make it a regression, fuzz/regressions/TARGET/).
#   scripts/fuzz.sh [SECONDS] [TARGET...]   (default 600 s, every target: config sample checkpoint journal)
#   scripts/fuzz.sh --seeds                 rewrites the seed corpora fuzz/corpus/ from a real run
set -euo pipefail
cd "$(dirname "$0")/.."
all=(config sample checkpoint journal)
# The files each target is for: its line coverage is reported over these.
declare -A focus=(
  [config]="common/io/config.cc common/io/config_resolve.cc common/io/config_schema.cc
            common/io/config_schema_learn.cc common/io/config_tree.cc common/io/config_value.cc"
  [sample]="common/transport/dds/message_codec.cc common/protocol/validate.cc
            common/protocol/formation_msg.cc environment/env_role.cc bs_agent/bs_role.cc
            uav_agent/uav_role.cc"
  [checkpoint]="common/learn/checkpoint.cc common/learn/serialize.cc bs_agent/trainer.cc
                bs_agent/bs_role_state.cc"
  [journal]="common/io/journal.cc common/app/journaled_role.cc"
)

scripts/bootstrap.sh
scripts/build.sh fuzz >/dev/null
bin=build/fuzz/bin
# Fast DDS at exit: see tests/lsan.supp and docs/dependencies.md.
# A smaller quarantine than ASan's 256 MB: the fuzzers' heaps stay small between inputs.
export ASAN_OPTIONS="new_delete_type_mismatch=0:detect_leaks=1:quarantine_size_mb=64${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"

if [[ ${1:-} == --seeds ]]; then
  tmp=$(mktemp -d)
  LLVM_PROFILE_FILE=/dev/null "$bin/seed_corpus" . "$tmp"
  for t in "${all[@]}"; do
    rm -rf "fuzz/corpus/$t"
    mkdir -p fuzz/corpus
    mv "$tmp/$t" "fuzz/corpus/$t"
  done
  rm -rf "$tmp"
  exit 0
fi

seconds=600
if [[ ${1:-} =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=("${all[@]}")
failed=()
for t in "${targets[@]}"; do
  [[ -x $bin/${t}_fuzz ]] || { echo "fuzz: no target $t (${all[*]})" >&2; exit 2; }
  work=build/fuzz/corpus/$t crashes=build/fuzz/crashes/$t log=build/fuzz/logs/$t.log
  mkdir -p "$work" "$crashes" build/fuzz/logs build/fuzz/profiles
  cp -n "fuzz/corpus/$t"/* "$work"/
  echo "fuzz: $t for $seconds s (log $log)"
  status=0
  # A valid config of 10,000 GUs takes some 300 MB under ASan: the limits leave room for it. The
  # outer timeout: libFuzzer's report of an RSS overrun walks the whole heap first, for minutes.
  LLVM_PROFILE_FILE=/dev/null timeout -s KILL $((seconds + 300)) "$bin/${t}_fuzz" \
    -max_total_time="$seconds" -timeout=25 -rss_limit_mb=4096 -malloc_limit_mb=1024 \
    -artifact_prefix="$crashes/" -print_final_stats=1 "$work" >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  final=$(grep -E '^#[0-9]+[[:space:]]+(DONE|INITED|NEW|REDUCE|pulse)' "$log" | tail -n 1 || true)
  cov=$(sed -nE 's/.* cov: ([0-9]+) ft: ([0-9]+) .*/cov \1 ft \2/p' <<<"$final")
  echo "  runs ${runs:-?}, ${rate:-?} exec/s, corpus $(ls "$work" | wc -l) files, libFuzzer $cov"
  if [[ $status -ne 0 ]]; then
    failed+=("$t")
    echo "  CRASHED (exit $status): $(sed -n 's/.*Test unit written to //p' "$log")"
    grep -m 3 -E 'ERROR|runtime error|what\(\)' "$log" | sed 's/^/  /' || true
    continue
  fi
  # Line coverage of the reader files over the final corpus (one pass, no mutation).
  profile=build/fuzz/profiles/$t
  rm -f "$profile".profraw
  LLVM_PROFILE_FILE="$profile.profraw" "$bin/${t}_fuzz" -runs=0 "$work" >"$log.coverage" 2>&1
  llvm-profdata merge -sparse "$profile.profraw" -o "$profile.profdata"
  # Columns: file, regions (count, missed, %), functions (3), lines (3), branches (3).
  # shellcheck disable=SC2086
  llvm-cov report "$bin/${t}_fuzz" -instr-profile="$profile.profdata" ${focus[$t]} |
    awk 'NR > 1 && $1 !~ /^-/ && NF >= 13 {
           printf "  %-34s lines %7s (%d of %d), branches %7s\n", $1, $10, $8 - $9, $8, $13
         }'
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: crashed: ${failed[*]}" >&2
  exit 1
fi
