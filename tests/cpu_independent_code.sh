#!/usr/bin/env bash
# Nothing a run's results come from may round differently on another CPU that runs the same
# binary. Two ways it could, both checked in the archive of every layer of layers.txt except the
# launcher, its statistics of experiments (stats) and the fuzzers (fuzz, no library):
#  - a call to the C library's elementary functions (exp, log, pow, sin, ...): glibc picks their
#    code by the CPU when a program loads (common/math/elementary.h says why);
#  - an approximate instruction (rcpps, rsqrtps and their AVX-512 forms): the CPU makers'
#    approximations differ in their bits (Eigen's fast float sqrt uses one).
#   tests/cpu_independent_code.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source=${1:?usage: tests/cpu_independent_code.sh SOURCE_DIR BUILD_DIR}
build=${2:?usage: tests/cpu_independent_code.sh SOURCE_DIR BUILD_DIR}
names='exp|exp2|exp10|expm1|log|log2|log10|log1p|logb|pow|sin|cos|tan|sincos|asin|acos|atan'
names+='|atan2|sinh|cosh|tanh|asinh|acosh|atanh|erf|erfc|lgamma|tgamma|hypot|cbrt'
calls="^(__)?($names)[fl]?(_finite)?(@.*)?\$"
approximate='\bv?(rcp|rsqrt)(14|28)?(ps|ss|pd|sd)\b'
layers=$(awk '/^[a-z]/ && $1 !~ /^(launcher|stats|msg|fuzz)$/ { print $1 }' \
           "$source/layers.txt")
archives=()
for layer in $layers; do
  a=$(find "$build" -name "libskyweave_$layer.a" | head -n 1)
  # Role mains are programs, not archives; every other layer must have been built.
  [[ -n $a || $layer == *_main ]] || { echo "cpu_independent_code: no libskyweave_$layer.a under $build" >&2; exit 1; }
  [[ -n $a ]] && archives+=("$a")
done
status=0
for a in "${archives[@]}"; do
  found=$(nm -u "$a" 2>/dev/null | awk '$1 == "U" { print $2 }' | grep -E "$calls" | sort -u || true)
  if [[ -n $found ]]; then
    echo "cpu_independent_code: $(basename "$a") calls the C library's $(echo $found | tr ' ' ','):" \
         "use common/math/elementary.h" >&2
    status=1
  fi
  found=$(objdump -d --no-show-raw-insn "$a" | grep -oE "$approximate" | sort -u || true)
  if [[ -n $found ]]; then
    echo "cpu_independent_code: $(basename "$a") has approximate instructions" \
         "$(echo $found | tr ' ' ','): find the Eigen function that emits them" >&2
    status=1
  fi
done
[[ $status -ne 0 ]] ||
  echo "cpu_independent_code: ${#archives[@]} archives, no C library elementary function, no approximate instruction"
exit $status
