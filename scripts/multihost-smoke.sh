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
# What a run killed outright (SIGKILL, no trap) left is removed by the next run at its start.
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

[[ $(id -u) -eq 0 ]] || die "needs root (network namespaces and nft)"
for p in skyweave skyweave-env skyweave-bs skyweave-uav; do
  [[ -x $bin/$p ]] || die "$bin/$p is missing: build the skyweave target first"
done
command -v fast-discovery-server >/dev/null ||
  die "fast-discovery-server is missing (Debian package fastdds-tools)"
if ! command -v nft >/dev/null; then
  say "installing nftables"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y --no-install-recommends nftables >/tmp/skyweave-apt.log 2>&1 ||
    { apt-get update >>/tmp/skyweave-apt.log 2>&1 &&
      apt-get install -y --no-install-recommends nftables >>/tmp/skyweave-apt.log 2>&1; } ||
    { tail -n 20 /tmp/skyweave-apt.log >&2; die "apt-get install nftables failed"; }
fi
# The sanitizer build's processes (README, "Dependencies"); the test preset sets the same.
export ASAN_OPTIONS=${ASAN_OPTIONS:-new_delete_type_mismatch=0:detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp}
# No XML profile of the caller's may change the transport or the discovery.
unset FASTRTPS_DEFAULT_PROFILES_FILE

prefix=skyweave-mh-$$
hosts=(a b c d)
declare -A addr=([a]=10.77.0.1 [b]=10.77.0.2 [c]=10.77.0.3 [d]=10.77.0.4)
server=${addr[b]}:11811
declare -A pids=()
started=$SECONDS

# Kills whatever still runs in a namespace (by PID: `ip netns pids`), then deletes it.
remove_namespace() {
  local pid
  for pid in $(ip netns pids "$1" 2>/dev/null); do kill -KILL "$pid" 2>/dev/null || true; done
  ip netns exec "$1" nft delete table inet skyweave_mh 2>/dev/null || true
  ip netns del "$1" 2>/dev/null || true
}
# What an earlier run of this script left when it was killed outright (no trap runs on SIGKILL):
# its namespaces, and the processes in them, the discovery server above all (it never ends).
for ns in $(ip netns list | awk '{print $1}' | grep -E '^skyweave-mh-[0-9]+-' || true); do
  owner=${ns#skyweave-mh-}
  owner=${owner%%-*}
  kill -0 "$owner" 2>/dev/null || remove_namespace "$ns"
done
for dir in "${TMPDIR:-/tmp}"/skyweave-mh-[0-9]*.*; do
  [[ -d $dir ]] || continue
  owner=${dir##*/skyweave-mh-}
  kill -0 "${owner%%.*}" 2>/dev/null || rm -rf "$dir"
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/$prefix.XXXXXX")
mkdir -p "$tmp/logs"

stop() {  # stop SIGNAL NAME...: the signal, SIGKILL after 5 s, and reap
  local signal=$1 n
  shift
  for n in "$@"; do
    [[ -n ${pids[$n]:-} ]] && kill "-$signal" "${pids[$n]}" 2>/dev/null || true
  done
  local deadline=$((SECONDS + 5))
  for n in "$@"; do
    [[ -n ${pids[$n]:-} ]] || continue
    while kill -0 "${pids[$n]}" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.1; done
    kill -KILL "${pids[$n]}" 2>/dev/null || true
    wait "${pids[$n]}" 2>/dev/null || true
    unset "pids[$n]"
  done
}

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  # The server with SIGINT, on which it removes its own files (on SIGTERM it leaves them).
  stop INT server
  stop TERM "${!pids[@]}"
  local ns
  for ns in "${hosts[@]}" br; do remove_namespace "$prefix-$ns"; done
  # Shared-memory files the run's processes mapped, unless a living process still uses them.
  local f
  while read -r f; do
    [[ -e $f ]] || continue
    grep -qsF "$f" /proc/[0-9]*/maps || ls -l /proc/[0-9]*/fd 2>/dev/null | grep -qF "$f" ||
      rm -f "$f" "${f}_el" "${f}_sl" "/dev/shm/sem.${f##*/}_mutex"
  done < <(sort -u "$tmp/shm" 2>/dev/null || true)
  rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'say "interrupted (SIGINT)"; exit 130' INT
trap 'say "interrupted (SIGTERM)"; exit 143' TERM

tail_log() {  # tail_log NAME: the end of a process's log, for a failure message
  say "--- last lines of $1's log ---"
  tail -n 25 "$tmp/logs/$1.log" >&2 || true
}

# --- the hosts: one namespace each, a veth into the bridge namespace, multicast dropped ---------
ip netns add "$prefix-br"
ip -n "$prefix-br" link add br0 type bridge
ip -n "$prefix-br" link set br0 up
for h in "${hosts[@]}"; do
  ns=$prefix-$h
  ip netns add "$ns"
  ip -n "$ns" link set lo up
  # Made in the host's namespace, its peer put straight into the bridge's.
  ip -n "$ns" link add eth0 type veth peer name "port-$h" netns "$prefix-br"
  ip -n "$prefix-br" link set "port-$h" master br0 up
  ip -n "$ns" addr add "${addr[$h]}/24" dev eth0
  ip -n "$ns" link set eth0 up
  # As on a LAN with a default route: multicast could go out if nothing dropped it.
  ip -n "$ns" route add 224.0.0.0/4 dev eth0
  ip netns exec "$ns" nft -f - <<EOF
table inet skyweave_mh {
  chain out {
    type filter hook output priority 0; policy accept;
    ip daddr 224.0.0.0/4 counter drop comment "multicast"
    ip daddr 10.77.0.0/24 ip daddr != ${addr[$h]} meta l4proto udp counter accept comment "unicast"
  }
  chain in {
    type filter hook input priority 0; policy accept;
    ip daddr 224.0.0.0/4 counter drop comment "multicast"
  }
}
EOF
done

counter() {  # counter HOST COMMENT: packets of the host's rules with that comment, summed
  ip netns exec "$prefix-$1" nft list table inet skyweave_mh | awk -v c="comment \"$2\"" '
    index($0, c) { for (i = 1; i < NF; i++) if ($i == "packets") s += $(i + 1) }
    END { print s + 0 }'
}

start() {  # start NAME HOST PROGRAM ARGS...: in the host's namespace, log in $tmp/logs/NAME.log
  local name=$1 host=$2
  shift 2
  ip netns exec "$prefix-$host" "$@" >"$tmp/logs/$name.log" 2>&1 &
  pids[$name]=$!
}

note_shm() {  # records the Fast DDS files in /dev/shm that a running process of the run maps
  local n
  for n in "${!pids[@]}"; do
    grep -o '/dev/shm/fast[^ ]*' "/proc/${pids[$n]}/maps" 2>/dev/null >>"$tmp/shm" || true
  done
}

# --- the run: BO-MADDPG training in lockstep, small (2 x 40 slots, 32-transition batches), with an
# evaluation; a domain other than 0, which the server does not care about --------------------------
cat >"$tmp/run.yaml" <<'EOF'
seed: 3
uavs:
  count: 3
episode:
  slots: 40
clock:
  mode: lockstep
learn:
  algo: bo_maddpg
  eval_every: 2
  batch: 32
  actor_hidden: [16, 16]
  critic_hidden: [16, 16]
dds:
  domain: 5
  transport: udp
EOF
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
  if [[ $rc -eq 0 ]] || ! grep -q 'discovery: after 3 s still waiting' "$tmp/logs/$n.log"; then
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
cat >"$tmp/server.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<!-- fast-discovery-server over UDP alone (by default it opens shared memory in /dev/shm too). The
     profile wins over the command line: without the prefix of -i 0 and SERVER it would run as a
     plain SIMPLE participant. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="server" is_default_profile="true">
      <rtps>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <userTransports><transport_id>udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
EOF
run_t0=$SECONDS
start server b fast-discovery-server -i 0 -l "${addr[b]}" -p 11811 -x "$tmp/server.xml"
deadline=$((SECONDS + 20))
until grep -qs 'Server is running' "$tmp/logs/server.log"; do
  kill -0 "${pids[server]}" 2>/dev/null || { tail_log server; die "fast-discovery-server exited"; }
  ((SECONDS < deadline)) || { tail_log server; die "fast-discovery-server did not start in 20 s"; }
  sleep 0.1
done
grep -q 'Participant Type: *SERVER' "$tmp/logs/server.log" ||
  { tail_log server; die "fast-discovery-server does not run as a SERVER"; }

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
deadline=$((SECONDS + 600))
left=("${roles[@]}")
while ((${#left[@]} > 0)); do
  note_shm
  still=()
  for n in "${left[@]}"; do
    if kill -0 "${pids[$n]}" 2>/dev/null; then
      still+=("$n")
      continue
    fi
    rc=0
    wait "${pids[$n]}" || rc=$?
    unset "pids[$n]"
    ((rc == 0)) || { tail_log "$n"; die "$n exited with $rc"; }
  done
  left=("${still[@]}")
  if ((SECONDS >= deadline)); then
    for n in "${left[@]}"; do tail_log "$n"; done
    die "the run did not end in 600 s; still running: ${left[*]}"
  fi
  kill -0 "${pids[server]}" 2>/dev/null || { tail_log server; die "fast-discovery-server died"; }
  sleep 0.5
done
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
compared=()
for f in episodes.csv slots.csv eval.csv eval_slots.csv decisions.csv; do
  if [[ ! -f $tmp/sim/$f ]]; then
    [[ $f == episodes.csv || $f == slots.csv ]] && die "the sim wrote no $f"
    continue
  fi
  [[ -f $tmp/swarm/$f ]] || die "the sim wrote $f, the collector did not"
  cmp "$tmp/sim/$f" "$tmp/swarm/$f" >&2 || die "$f differs between the sim and the hosts"
  compared+=("$f")
done
cmp "$tmp/sim/checkpoints/checkpoint.bin" "$tmp/swarm-checkpoints/checkpoint.bin" >&2 ||
  die "the BS's checkpoint differs from the sim's"
compared+=(checkpoint.bin)
say "byte-identical to skyweave sim: ${compared[*]}"
say "ok in $((SECONDS - started)) s"
