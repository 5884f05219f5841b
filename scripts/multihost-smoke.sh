#!/usr/bin/env bash
# A swarm over several hosts without multicast, on one machine: network namespaces as hosts,
# joined by a bridge that lives in a namespace of its own, multicast dropped by nft in every host,
# discovery through Debian's fast-discovery-server. A lockstep training run of the roles started
# by hand must give the CSVs and checkpoint of `skyweave sim` byte for byte.
#
#   scripts/multihost-smoke.sh BIN_DIR    (skyweave, skyweave-env, -bs, -uav of one build)
#
#   host a  10.77.0.1  skyweave-env, skyweave collect
#   host b  10.77.0.2  skyweave-bs, fast-discovery-server -i 0 (port 11811)
#   host c  10.77.0.3  skyweave-uav 1 and 2
#   host d  10.77.0.4  skyweave-uav 3
#
# Needs root (namespaces, nft); installs nftables if missing. Nothing is created in the caller's
# own network namespace: every link is made inside a namespace (`ip -n`). Everything it starts or
# creates is removed on any exit: processes (by PID), namespaces with their nft tables, the
# temporary folder, and any Fast DDS shared-memory file its processes mapped (none, see below).
# What a run killed outright (SIGKILL, no trap) left is removed by the next run at its start. The
# hosts, the server and the cleanup are scripts/lib/netns-hosts.sh, shared with lossy-links.sh.
#
# dds.transport is udp, so that the namespaces are separate hosts to Fast DDS too. /dev/shm is
# shared by every namespace of the machine: with Fast DDS's default transports (shared memory +
# UDP, data sharing) the processes of all four "hosts" met there (measured: segments, ports and
# data-sharing pools in /dev/shm, and participant ids 0..5 taken across the hosts as if on one
# machine). Real hosts share no memory, UDP is what crosses them, and it leaves nothing in
# /dev/shm. The script checks that no process of the run maps a Fast DDS segment and that every
# host sent unicast UDP to the others.
set -euo pipefail

bin=${1:?usage: scripts/multihost-smoke.sh BIN_DIR}
bin=$(cd "$bin" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
say() { echo "multihost-smoke: $*" >&2; }
die() { say "FAIL: $*"; exit 1; }

tag=skyweave-mh
source "$root/scripts/lib/netns-hosts.sh"
netns_prepare
netns_make_hosts

# --- the run: netns_write_run's (BO-MADDPG training in lockstep, small, domain 5) -----------------
netns_write_run "$tmp/run.yaml"
episodes=2

say "skyweave sim (the reference)"
"$bin/skyweave" sim --config "$tmp/run.yaml" --episodes "$episodes" --out "$tmp/sim" \
  >"$tmp/logs/sim.log" 2>&1 &
pids[sim]=$!

# --- without the server nobody finds anybody: multicast really is dropped -------------------------
say "simple discovery (multicast) across the hosts must fail"
probe_t0=$SECONDS
probe=(--config "$tmp/run.yaml" --run-id probe --episodes 1 --discovery-timeout 3
       --set dds.discovery=simple --set uavs.count=2)
start probe-collect a "$bin/skyweave" collect "${probe[@]}" --out "$tmp/probe"
start probe-env a "$bin/skyweave-env" "${probe[@]}"
start probe-bs b "$bin/skyweave-bs" "${probe[@]}"
start probe-uav-1 c "$bin/skyweave-uav" "${probe[@]}" --id 1
start probe-uav-2 d "$bin/skyweave-uav" "${probe[@]}" --id 2
for n in probe-collect probe-env probe-bs probe-uav-1 probe-uav-2; do
  rc=0
  wait "${pids[$n]}" || rc=$?
  unset "pids[$n]"
  if [[ $rc -eq 0 ]] || ! grep -q 'discovery: after 3 s without progress, still waiting' "$tmp/logs/$n.log"; then
    tail_log "$n"
    die "$n did not fail discovery as it must without multicast (exit $rc): is multicast dropped?"
  fi
done
for h in "${hosts[@]}"; do
  dropped=$(counter "$h" multicast)
  ((dropped > 0)) || die "host $h: the nft multicast rule dropped no packet during simple discovery"
  say "host $h: $dropped multicast packets dropped"
done
say "probe: $((SECONDS - probe_t0)) s"

# --- the same hosts through the discovery server ------------------------------------------------
run_t0=$SECONDS
start_server

say "swarm over 4 hosts, discovery server $server"
args=(--config "$tmp/run.yaml" --run-id multihost --episodes "$episodes"
      --set dds.discovery_server="$server")
start collect a "$bin/skyweave" collect "${args[@]}" --out "$tmp/swarm"
start env a "$bin/skyweave-env" "${args[@]}"
start bs b "$bin/skyweave-bs" "${args[@]}" --checkpoint-dir "$tmp/swarm-checkpoints"
start uav-1 c "$bin/skyweave-uav" "${args[@]}" --id 1
start uav-2 c "$bin/skyweave-uav" "${args[@]}" --id 2
start uav-3 d "$bin/skyweave-uav" "${args[@]}" --id 3
roles=(collect env bs uav-1 uav-2 uav-3)

# Until every role has exited: the first that fails fails the smoke, with its log.
wait_roles 600 "${roles[@]}" || exit 1
say "swarm: $((SECONDS - run_t0)) s"

# --- what crossed the bridge, and how ------------------------------------------------------------
if [[ -s $tmp/shm ]]; then
  sort -u "$tmp/shm" >&2
  die "processes of the run mapped Fast DDS shared memory: the transport was not UDP alone"
fi
for h in "${hosts[@]}"; do
  sent=$(counter "$h" unicast)
  ((sent > 0)) || die "host $h sent no unicast UDP to the other hosts"
  say "host $h: $sent unicast UDP packets sent, $(counter "$h" multicast) multicast dropped"
done

# --- the results equal the sim's ------------------------------------------------------------------
rc=0
wait "${pids[sim]}" || rc=$?
unset "pids[sim]"
((rc == 0)) || { tail_log sim; die "skyweave sim exited with $rc"; }
same_as_sim "$tmp/sim" "$tmp/swarm" "$tmp/swarm-checkpoints" || exit 1
say "byte-identical to skyweave sim: ${compared[*]}"
say "ok in $((SECONDS - started)) s"
