#!/usr/bin/env bash
# Crash survival, the whole matrix: for each role (env, bs, uav 1) and three slots drawn at
# random, a lockstep BO-MADDPG swarm whose process of that role is killed with SIGKILL once its
# journal reaches the slot. The launcher starts it again (swarm --restart on-failure, the
# default); every run must end with episodes.csv, slots.csv, eval.csv, decisions.csv and the final
# checkpoint byte-identical to `skyweave sim` of the same configuration, with one restart in its
# summary.json, and leave no process and no /dev/shm file behind. One line per run, then a verdict.
#
#   scripts/crash-matrix.sh [BIN_DIR] [SEED]   (default build/release/bin, seed 1)
#
# SEED draws the slots (bash's RANDOM), so a matrix can be run again exactly. Exit status 0 when
# every run held, 1 otherwise. About 10 s per run with a release build on 2 cores.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "${1:-$root/build/release/bin}" && pwd)
RANDOM=${2:-1}
work=$(mktemp -d /tmp/skyweave-crash-matrix.XXXXXX)
trap '[[ -n ${KEEP:-} ]] || rm -rf "$work"' EXIT
say() { echo "crash-matrix: $*" >&2; }

# The paper's networks; episodes long enough that a journal polled every ~0.1 s is caught
# near its target slot.
episodes=6
slots=100
args=(--config "$root/configs/paper.yaml" --uavs 3 --seed 7 --algo bo_maddpg
      --episodes $episodes --eval-every 2 --eval-episodes 1 --set episode.slots=$slots
      --set learn.sync_every=7 --set learn.checkpoint_every=2)
results=(episodes.csv slots.csv eval.csv decisions.csv checkpoints/checkpoint.bin)

"$bin/skyweave" sim "${args[@]}" --out "$work/sim" >"$work/sim.log" 2>&1 ||
  { cat "$work/sim.log"; exit 1; }
# Wire episodes: training episodes and the evaluations between them.
wire_episodes=$((episodes + episodes / 2))

failed=0
printf '%-6s %-14s %-16s %-9s %-10s %s\n' role target killed_at restarts identical wall_s
for role in env bs "uav 1"; do
  file=${role// /-}
  for k in 1 2 3; do
    target_episode=$((RANDOM % wire_episodes))
    target_slot=$((1 + RANDOM % (slots - 1)))
    run="$work/$file-$k"
    run_id="crash-matrix-$$-$file-$k"
    shm_before=$(ls /dev/shm | sort)
    start=$(date +%s.%N)
    "$bin/skyweave" swarm "${args[@]}" --run-id "$run_id" --out "$run" >"$run.log" 2>&1 &
    launcher=$!
    journal="$run/journal/$file.journal"
    # Until the journal's last message is at or past the target (or the run is over).
    while kill -0 $launcher 2>/dev/null; do
      if [[ -f $journal ]] && at=$("$bin/skyweave" journal "$journal" 2>/dev/null); then
        read -r e s < <(python3 -c 'import json,sys; j=json.loads(sys.argv[1]); print(j["episode"] if j["episode"] is not None else -1, j["slot"] if j["slot"] is not None else -1)' "$at")
        if ((e > target_episode || (e == target_episode && s >= target_slot))); then
          pkill -KILL -f -- "--journal $journal" || say "nothing to kill at e$e/s$s"
          break
        fi
      fi
      sleep 0.02
    done
    status=0
    wait $launcher || status=$?
    wall=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$start" "$(date +%s.%N)")
    identical=yes
    for f in "${results[@]}"; do cmp -s "$work/sim/$f" "$run/$f" || identical=no; done
    ((status == 0)) || identical="no(exit $status)"
    summary=$(python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
r = s["restarts"]
at = "e%d/s%d" % (r[0]["episode"], r[0]["slot"]) if r else "-"
print(at, len(r))' "$run/summary.json" 2>/dev/null || echo "- 0")
    read -r killed_at restarts <<<"$summary"
    sleep 0.5
    left=$(comm -13 <(echo "$shm_before") <(ls /dev/shm | sort) | wc -l)
    procs=$(pgrep -f -- "--run-id $run_id" | wc -l || true)
    ((left == 0 && procs == 0)) || identical="$identical(left: $left shm, $procs proc)"
    printf '%-6s %-14s %-16s %-9s %-10s %s\n' "$file" "e$target_episode/s$target_slot" \
      "$killed_at" "$restarts" "$identical" "$wall"
    [[ $identical == yes && $restarts == 1 ]] || failed=1
  done
done
if ((failed)); then say "FAIL: some run did not end identical, restarted once and clean"; exit 1; fi
say "every run restarted once and ended byte-identical to sim, nothing left"
