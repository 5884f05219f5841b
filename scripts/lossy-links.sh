#!/usr/bin/env bash
# Random packet loss between hosts: the four network-namespace hosts of scripts/multihost-smoke.sh
# (a bridge in a namespace of its own, multicast dropped by nft, discovery through
# fast-discovery-server, dds.transport udp), each host dropping at random LOSS % of the UDP packets
# that reach it from the others, and the same lockstep 3-UAV BO-MADDPG run at each rate. Fast DDS's
# reliable topics must recover every lost sample (heartbeat dds.heartbeat_ms, 100 ms by default
# at 3 UAVs, no NACK response delay: apply_reliability_timing in common/transport/dds/qos.cc), so
# the CSVs and checkpoint must stay those of `skyweave sim` byte for byte at every rate; what the
# loss costs is time.
#
#   scripts/lossy-links.sh BIN_DIR [LOSS_PERCENT...]    (integers 0-100, default: 5 20)
#   STALL_S=60 scripts/lossy-links.sh ...                (clock.stall_s of the roles, default 30)
#   HEARTBEAT_MS=10 scripts/lossy-links.sh ...           (dds.heartbeat_ms of the roles; auto: 100)
#
#   host a  10.77.0.1  skyweave-env, skyweave collect
#   host b  10.77.0.2  skyweave-bs, fast-discovery-server -i 0 (port 11811)
#   host c  10.77.0.3  skyweave-uav 1 and 2
#   host d  10.77.0.4  skyweave-uav 3
#
# 0 % runs first, on the same namespaces, as the baseline. Prints one line per rate on stdout:
# the loss set, the fraction of packets the nft rule really dropped (its counter over every UDP
# packet that came in from the other hosts, all hosts summed; per host on stderr), the stepping's
# wall time (from the env's first slot to its last, without discovery: summary.json's stepping_s),
# slots/s over it, the slowdown against 0 %, the slot latency p50 / p99, and whether the results
# equal the sim's. A rate whose run fails (a stall: the lockstep watchdog, clock.stall_s, 30 s by
# default, saw no message for that long) gets its stall message and how long the run had lasted,
# and the next rate runs. Exit 0 only if every rate's results were identical.
#
# Needs root (namespaces, nft); installs nftables if missing. Like multihost-smoke.sh it touches
# nothing in the caller's network namespace and removes everything it starts or creates on any exit
# (scripts/lib/netns-hosts.sh); a run killed outright is cleaned up by the next.
set -euo pipefail

bin=${1:?usage: scripts/lossy-links.sh BIN_DIR [LOSS_PERCENT...]}
bin=$(cd "$bin" && pwd)
shift
root=$(cd "$(dirname "$0")/.." && pwd)
say() { echo "lossy-links: $*" >&2; }
die() { say "FAIL: $*"; exit 1; }

(($# > 0)) || set -- 5 20
rates=(0)  # the baseline, always first
for p in "$@"; do
  # numgen draws an integer: whole percents only.
  [[ $p =~ ^[0-9]+$ ]] && ((10#$p <= 100)) || die "loss '$p' is not a whole percent 0-100"
  p=$((10#$p))
  [[ " ${rates[*]} " == *" $p "* ]] || rates+=("$p")
done
command -v python3 >/dev/null || die "python3 is missing (it reads summary.json)"

tag=skyweave-ll
source "$root/scripts/lib/netns-hosts.sh"
netns_prepare
netns_make_hosts

# --- the run: multihost-smoke.sh's (2 training episodes of 40 slots, 32-transition batches, an
# evaluation); every rate runs it again with a run id of its own ----------------------------------
domain=5 uavs=3  # netns_write_run's
netns_write_run "$tmp/run.yaml"
episodes=2

say "skyweave sim (the reference)"
"$bin/skyweave" sim --config "$tmp/run.yaml" --episodes "$episodes" --out "$tmp/sim" \
  >"$tmp/logs/sim.log" 2>&1 &
pids[sim]=$!

# The Fast DDS ports: the discovery server's, and every port of the domain (RTPS defaults: base
# 7400 + 250 x domain, then participant ports within the 250 of the domain). Nothing else sends UDP
# in these namespaces; "udp" counts all of it, so a packet outside the ports would show as a
# measured fraction below the rate.
ports="11811, $((7400 + 250 * domain))-$((7400 + 250 * domain + 249))"

# set_loss PERCENT: a fresh table inet skyweave_loss (fresh counters) in every host. In the input
# hook and for packets from eth0 only: every packet between two hosts crosses exactly one such rule,
# its receiver's, so it is lost with the rate's probability once; packets between two processes of
# one host (over lo) are no link and are never lost.
set_loss() {
  local h
  for h in "${hosts[@]}"; do
    ip netns exec "$prefix-$h" nft delete table inet skyweave_loss 2>/dev/null || true
    ip netns exec "$prefix-$h" nft -f - <<EOF
table inet skyweave_loss {
  chain in {
    type filter hook input priority -10; policy accept;
    iifname "eth0" meta l4proto udp counter comment "udp"
    iifname "eth0" udp dport { $ports } numgen random mod 100 < $1 counter drop comment "lost"
  }
}
EOF
  done
}

summary() {  # summary DIR KEY: a number of DIR/summary.json ("slot_latency_us.p99"), or "-"
  python3 - "$1/summary.json" "$2" <<'EOF' 2>/dev/null || echo -
import json, sys
v = json.load(open(sys.argv[1]))
for k in sys.argv[2].split("."):
    v = v[k]
print(v if isinstance(v, (int, float)) else "-")
EOF
}

slots_stepped() {  # slots_stepped DIR: the slots of slots.csv and eval_slots.csv (a row per UAV)
  local f n=0
  for f in "$1/slots.csv" "$1/eval_slots.csv"; do [[ -f $f ]] && n=$((n + $(wc -l <"$f") - 1)); done
  echo $((n / uavs))
}

hops() {  # hops DIR: summary.json's hop latencies, "topic p50/p99 ms", or nothing
  python3 - "$1/summary.json" <<'EOF' 2>/dev/null || true
import json, sys
h = json.load(open(sys.argv[1])).get("hop_latency_us") or {}
print(", ".join(f"{t} {p['p50'] / 1e3:.1f}/{p['p99'] / 1e3:.1f}" for t, p in h.items()))
EOF
}

# --- one run per rate ---------------------------------------------------------------------------
declare -A lost_fraction=() stepping=() rate_slots=() p50=() p99=() outcome=()
failed=0
for p in "${rates[@]}"; do
  set_loss "$p"
  out=$tmp/runs/loss-$p
  mkdir -p "$out"
  start_server
  say "loss $p %: swarm over 4 hosts, discovery server $server"
  run_t0=$SECONDS
  args=(--config "$tmp/run.yaml" --run-id "lossy-$p" --episodes "$episodes"
        --set dds.discovery_server="$server" ${STALL_S:+--set clock.stall_s="$STALL_S"}
        ${HEARTBEAT_MS:+--set dds.heartbeat_ms="$HEARTBEAT_MS"})
  start "collect-$p" a "$bin/skyweave" collect "${args[@]}" --out "$out/swarm"
  start "env-$p" a "$bin/skyweave-env" "${args[@]}"
  start "bs-$p" b "$bin/skyweave-bs" "${args[@]}" --checkpoint-dir "$out/checkpoints"
  start "uav-1-$p" c "$bin/skyweave-uav" "${args[@]}" --id 1
  start "uav-2-$p" c "$bin/skyweave-uav" "${args[@]}" --id 2
  start "uav-3-$p" d "$bin/skyweave-uav" "${args[@]}" --id 3
  roles=("collect-$p" "env-$p" "bs-$p" "uav-1-$p" "uav-2-$p" "uav-3-$p")
  ok=1
  if ! wait_roles 900 "${roles[@]}"; then
    ok=0
    # A stall is reported by every role that waited (first the one whose watchdog fired).
    stalls=$(cd "$tmp/logs" && grep -H 'stall:' "${roles[@]/%/.log}" 2>/dev/null || true)
    say "loss $p %: the run failed after $((SECONDS - run_t0)) s${stalls:+; stall messages:}"
    [[ -z $stalls ]] || sed 's/^/  /' <<<"$stalls" >&2
    stop TERM "${roles[@]}"
  fi
  say "loss $p %: $((SECONDS - run_t0)) s with discovery"
  stop INT server

  # What the rule dropped, per host and in all.
  lost=0 total=0
  for h in "${hosts[@]}"; do
    l=$(counter "$h" lost skyweave_loss)
    t=$(counter "$h" udp skyweave_loss)
    say "loss $p %: host $h dropped $l of $t UDP packets from the other hosts" \
        "($(awk -v l="$l" -v t="$t" 'BEGIN { printf "%.4f", t ? l / t : 0 }'))"
    lost=$((lost + l)) total=$((total + t))
  done
  ((total > 0)) || die "loss $p %: no UDP packet came in from another host"
  ((p == 0 || lost > 0)) || die "loss $p %: the nft rule dropped nothing"
  lost_fraction[$p]=$(awk -v l="$lost" -v t="$total" 'BEGIN { printf "%.4f", l / t }')

  if [[ -s $tmp/shm ]]; then
    sort -u "$tmp/shm" >&2
    die "processes of the run mapped Fast DDS shared memory: the transport was not UDP alone"
  fi
  if [[ -n ${pids[sim]:-} ]]; then
    rc=0
    wait "${pids[sim]}" || rc=$?
    unset "pids[sim]"
    ((rc == 0)) || { tail_log sim; die "skyweave sim exited with $rc"; }
  fi
  stepping[$p]=$(summary "$out/swarm" stepping_s)
  p50[$p]=$(summary "$out/swarm" slot_latency_us.p50)
  p99[$p]=$(summary "$out/swarm" slot_latency_us.p99)
  # Every slot the env stepped, the evaluation's too (stepping_s covers both).
  rate_slots[$p]=$(slots_stepped "$out/swarm")
  hop=$(hops "$out/swarm")
  [[ -z $hop ]] || say "loss $p %: hop latency p50/p99 ms: $hop"
  if ((ok)) && same_as_sim "$tmp/sim" "$out/swarm" "$out/checkpoints"; then
    outcome[$p]=identical
    say "loss $p %: byte-identical to skyweave sim: ${compared[*]}"
  else
    outcome[$p]=$( ((ok)) && echo differ || echo failed)
    failed=1
  fi
done

# --- the table ----------------------------------------------------------------------------------
ms() { [[ $1 == - ]] && echo - || awk -v u="$1" 'BEGIN { printf "%.1f", u / 1000 }'; }
base=${stepping[0]}
printf '%-6s %-9s %-10s %-8s %-9s %-17s %s\n' loss% dropped stepping_s slots/s slowdown \
  'slot_p50/p99_ms' results
for p in "${rates[@]}"; do
  s=${stepping[$p]}
  if [[ $s == - ]]; then
    rate=- slowdown=- s=-
  else
    rate=$(awk -v n="${rate_slots[$p]}" -v s="$s" 'BEGIN { printf "%.1f", n / s }')
    slowdown=$([[ $base == - ]] && echo - ||
               awk -v s="$s" -v b="$base" 'BEGIN { printf "%.2fx", s / b }')
    s=$(awk -v s="$s" 'BEGIN { printf "%.2f", s }')
  fi
  printf '%-6s %-9s %-10s %-8s %-9s %-17s %s\n' "$p" "${lost_fraction[$p]}" "$s" "$rate" \
    "$slowdown" "$(ms "${p50[$p]}")/$(ms "${p99[$p]}")" "${outcome[$p]}"
done
say "$((SECONDS - started)) s in all"
((failed == 0)) || die "not every rate's results equal the sim's"
