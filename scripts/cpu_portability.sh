#!/usr/bin/env bash
# Shows that a run's results do not depend on the CPU: the same release binary runs a short
# bo_maddpg training run (BO, MADDPG updates, evaluations) directly and under qemu's user-mode
# emulation of other x86-64 CPUs (Debian's qemu-user; Intel Haswell of 2013, AMD EPYC of 2017),
# and every CSV and the checkpoint must be byte-identical. Installs qemu-user if missing (as root)
# and builds the release preset.
#   scripts/cpu_portability.sh [--episodes N] [--paper-sizes] [--cpus "Haswell EPYC ..."]
# The run is 40-slot episodes with 16-unit layers and batch 32: qemu emulates AVX2 some 100x
# slower than the host runs it, and the paper's sizes (--paper-sizes) take tens of minutes there.
# Exit 0 when every run is identical, 1 otherwise (the files that differ are named).
set -euo pipefail
cd "$(dirname "$0")/.."
episodes=3
cpus="Haswell EPYC"
sizes=(--set episode.slots=40 --set learn.batch=32 --set "learn.actor_hidden=[16,16]"
       --set "learn.critic_hidden=[16,16]")
while [[ $# -gt 0 ]]; do
  case $1 in
    --episodes) episodes=${2:?--episodes needs a value}; shift 2 ;;
    --cpus) cpus=${2:?--cpus needs a value}; shift 2 ;;
    --paper-sizes) sizes=(); shift ;;
    *) echo "usage: scripts/cpu_portability.sh [--episodes N] [--paper-sizes] [--cpus \"CPU ...\"]" >&2
       exit 2 ;;
  esac
done
if ! command -v qemu-x86_64 >/dev/null; then
  [[ $(id -u) -eq 0 ]] || { echo "cpu_portability: needs qemu-user (apt-get install qemu-user)" >&2; exit 1; }
  echo "cpu_portability: installing qemu-user" >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends qemu-user >/dev/null
fi
scripts/build.sh release skyweave >/dev/null
bin=build/release/bin/skyweave
"$bin" --version
out=$(mktemp -d -t skyweave-cpu-XXXXXX)
trap 'rm -rf "$out"' EXIT
args=(sim --algo bo_maddpg --episodes "$episodes" --eval-every 1 --seed 5 "${sizes[@]}")
files=(episodes.csv slots.csv eval.csv eval_slots.csv decisions.csv checkpoints/checkpoint.bin)

start=$SECONDS
"$bin" "${args[@]}" --out "$out/host" >/dev/null 2>&1
echo "host ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')): $((SECONDS - start)) s"
status=0
for cpu in $cpus; do
  start=$SECONDS
  if ! qemu-x86_64 -cpu "$cpu" "$bin" "${args[@]}" --out "$out/$cpu" >"$out/$cpu.log" 2>&1; then
    echo "$cpu: the run failed under qemu:" >&2
    tail -n 5 "$out/$cpu.log" >&2
    status=1
    continue
  fi
  differ=()
  for f in "${files[@]}"; do cmp -s "$out/host/$f" "$out/$cpu/$f" || differ+=("$f"); done
  if [[ ${#differ[@]} -eq 0 ]]; then
    echo "$cpu (qemu): $((SECONDS - start)) s, ${#files[@]} files byte-identical to the host's"
  else
    echo "$cpu (qemu): $((SECONDS - start)) s, DIFFERENT: ${differ[*]}"
    status=1
  fi
done
# A CPU without the build's instructions (Nehalem, 2008: no AVX) gets a message and exit 1 from
# the check every program makes before main, not a SIGILL.
stderr=$(qemu-x86_64 -cpu Nehalem "$bin" --version 2>&1 >/dev/null) && code=0 || code=$?
message=$(grep -v '^qemu-x86_64: warning' <<<"$stderr" || true)
if [[ $code -eq 1 && $message == *"this CPU does not have it"* ]]; then
  echo "Nehalem (qemu): refused before main, exit 1: $message"
else
  echo "Nehalem (qemu): exit $code, expected 1 and the build-target message; got: $message"
  status=1
fi
exit $status
