#!/usr/bin/env bash
# Crash survival, the whole matrix: for each role (env, bs, uav 1), three lockstep BO-MADDPG
# swarms whose process of that role is killed with SIGKILL at a random moment of its stepping.
# The launcher starts it again (swarm --restart on-failure, the default); every run must end with
# episodes.csv, slots.csv, eval.csv, decisions.csv and the final checkpoint byte-identical to
# `skyweave sim` of the same configuration, with one restart in its summary.json (which says at
# which episode and slot the role died), and leave no process and no new /dev/shm file behind.
# One line per run (with the restarted process's replay: events, seconds, after a snapshot or
# from the start), then a verdict.
#
#   scripts/crash-matrix.sh [BIN_DIR] [SEED]   (default build/release/bin, seed 1)
#
# The moments: an uninterrupted swarm first gives the start-up and stepping times; each kill
# comes at start-up + U(0.05, 0.8) x stepping, U drawn from SEED (bash's RANDOM). Slots follow from
# the moment and the machine's speed, so the same SEED gives other slots on another machine; the
# slot each role died at is in the table. Another Fast DDS program running meanwhile shows up as
# files left in /dev/shm. Exit status 0 when every run held, 1 otherwise. About 15 s per run with
# a release build on 2 cores; KEEP=1 keeps the work folder.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "${1:-$root/build/release/bin}" && pwd)
RANDOM=${2:-1}
work=$(mktemp -d /tmp/skyweave-crash-matrix.XXXXXX)
trap '[[ -n ${KEEP:-} ]] || rm -rf "$work"' EXIT
say() { echo "crash-matrix: $*" >&2; }

# The paper's networks; episodes long enough for a kill to land anywhere in an episode.
episodes=6
slots=100
args=(--config "$root/configs/paper.yaml" --uavs 3 --seed 7 --algo bo_maddpg
      --episodes $episodes --eval-every 2 --eval-episodes 1 --set episode.slots=$slots
      --set learn.sync_every=7 --set learn.checkpoint_every=2)
results=(episodes.csv slots.csv eval.csv decisions.csv checkpoints/checkpoint.bin)

"$bin/skyweave" sim "${args[@]}" --out "$work/sim" >"$work/sim.log" 2>&1 ||
  { cat "$work/sim.log"; exit 1; }
"$bin/skyweave" swarm "${args[@]}" --run-id "crash-matrix-$$-reference" --out "$work/reference" \
  >"$work/reference.log" 2>&1 || { cat "$work/reference.log"; exit 1; }
read -r startup stepping < <(python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
print(s["wall_s"] - s["stepping_s"], s["stepping_s"])' "$work/reference/summary.json")
say "uninterrupted swarm: start-up $(printf %.1f "$startup") s, stepping $(printf %.1f "$stepping") s"

failed=0
printf '%-6s %-8s %-12s %-9s %-10s %-7s %s\n' role kill_s killed_at restarts identical wall_s replay
for role in env bs "uav 1"; do
  file=${role// /-}
  for k in 1 2 3; do
    kill_s=$(python3 -c "import sys; a, st, su = map(float, sys.argv[1:]); print(f'{su + (0.05 + 0.75 * a / 32767) * st:.2f}')" \
      "$RANDOM" "$stepping" "$startup")
    run="$work/$file-$k"
    run_id="crash-matrix-$$-$file-$k"
    shm_before=$(ls /dev/shm | sort)
    start=$(date +%s.%N)
    "$bin/skyweave" swarm "${args[@]}" --run-id "$run_id" --out "$run" >"$run.log" 2>&1 &
    launcher=$!
    sleep "$kill_s"
    pkill -KILL -f -- "--journal $run/journal/$file.journal" || say "$file-$k: over before ${kill_s} s"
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
    # The restarted process's replay, from its log: events, seconds, and whether after a snapshot.
    replay=$(sed -nE 's/.*restarted: replayed ([0-9]+) journaled events( after its snapshot)? in ([0-9.]+) s.*/\1 in \3 s\2/p' \
      "$run/logs/$file.log" | tail -1)
    printf '%-6s %-8s %-12s %-9s %-10s %-7s %s\n' "$file" "$kill_s" "$killed_at" "$restarts" \
      "$identical" "$wall" "${replay:--}"
    [[ $identical == yes && $restarts == 1 ]] || failed=1
  done
done
if ((failed)); then say "FAIL: some run did not end identical, restarted once and clean"; exit 1; fi
say "every run restarted once and ended byte-identical to sim, nothing left"
