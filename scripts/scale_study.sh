#!/usr/bin/env bash
# How a lockstep swarm scales with its UAV processes (docs/performance.md "Hundreds of UAV
# processes"): `skyweave bench swarm --uavs N --slots SLOTS --floor none` for each N of SIZES
# (default "1 2 4 8 16 32 64 128 256"; SLOTS default 500) and each dds.endpoint_discovery of
# ENDPOINTS (default "simple static"), one JSON line each in OUT/uavs-N.json (simple) or
# OUT/uavs-N-static.json (default OUT runs/scale-study; a run already measured there is kept),
# then OUT/scale_study.png (slots/s, UAV-slots/s, start-up, RSS per process by role and CPU per
# UAV-slot against N, one line per endpoint discovery) and OUT/scale_study.md (the same as a
# table, with the CPU it came from). About 12 minutes on 2 cores, 6 of them simple endpoint
# discovery's start-up at N = 256.
# Usage: scripts/scale_study.sh [OUT] [SIZES] [SLOTS] [ENDPOINTS]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/scale-study}
sizes=${2:-1 2 4 8 16 32 64 128 256}
slots=${3:-500}
endpoints=${4:-simple static}
scripts/build.sh release >&2
bin=build/release/bin/skyweave
mkdir -p "$out"
for e in $endpoints; do
  case $e in
    simple) suffix= ;;
    static) suffix=-static ;;
    *) echo "scale_study.sh: endpoint discovery '$e' is neither simple nor static" >&2; exit 2 ;;
  esac
  for n in $sizes; do
    file="$out/uavs-$n$suffix.json"
    if [[ -s "$file" ]]; then
      echo "$file: done already" >&2
      continue
    fi
    echo "scale study: $n UAV processes, $slots slots, $e endpoint discovery" >&2
    # Written whole or not at all: a run stopped half way leaves no line to plot.
    "$bin" bench swarm --uavs "$n" --slots "$slots" --floor none \
      --set dds.endpoint_discovery="$e" > "$file.tmp"
    mv "$file.tmp" "$file"
  done
done
grep -m1 "model name" /proc/cpuinfo | sed 's/.*: //' > "$out/cpu.txt"
nproc >> "$out/cpu.txt"
# Debian's python3 has python3-matplotlib; a python3 earlier on PATH (pyenv, venv) may not.
python=${SKYWEAVE_PYTHON:-$([[ -x /usr/bin/python3 ]] && echo /usr/bin/python3 || echo python3)}
"$python" scripts/scale_study.py "$out"
