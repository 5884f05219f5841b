# Four network namespaces as hosts on one machine, joined by a bridge that lives in a namespace of
# its own, multicast dropped by nft in every host; the roles of a run started on them by hand,
# discovery through Debian's fast-discovery-server. Sourced (not run) by scripts/multihost-smoke.sh
# and scripts/lossy-links.sh:
#
#   tag=skyweave-mh; bin=...; root=...; say() {...}; die() {...}
#   source "$root/scripts/lib/netns-hosts.sh"
#   netns_prepare         # checks, environment, what a killed run left, $tmp, the cleanup traps
#   netns_make_hosts      # the namespaces $prefix-a..d and $prefix-br, nft table inet skyweave_mh
#   start NAME HOST PROGRAM ARGS...; wait_roles SECONDS NAME...; stop SIGNAL NAME...
#
#   host a  10.77.0.1      host b  10.77.0.2 (the discovery server, port 11811)
#   host c  10.77.0.3      host d  10.77.0.4
#
# Names are $tag-PID-HOST for namespaces and $tag-PID.XXXXXX for the temporary folder, so that a
# later run can tell what a run killed outright (SIGKILL, no trap) left: its PID is gone.

prefix=$tag-$$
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

netns_cleanup() {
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

# Checks what the run needs, sets the environment of its processes, removes what a run killed
# outright left, makes $tmp (with $tmp/logs) and installs the cleanup on any exit.
netns_prepare() {
  [[ $(id -u) -eq 0 ]] || die "needs root (network namespaces and nft)"
  local p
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
  # The sanitizer build's processes (docs/dependencies.md); the test preset sets the same.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-new_delete_type_mismatch=0:detect_leaks=1}
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp}
  # No XML profile of the caller's may change the transport or the discovery.
  unset FASTRTPS_DEFAULT_PROFILES_FILE

  # What an earlier run of this script left when it was killed outright (no trap runs on SIGKILL):
  # its namespaces, and the processes in them, the discovery server above all (it never ends).
  local ns owner dir
  for ns in $(ip netns list | awk '{print $1}' | grep -E "^$tag-[0-9]+-" || true); do
    owner=${ns#"$tag"-}
    owner=${owner%%-*}
    kill -0 "$owner" 2>/dev/null || remove_namespace "$ns"
  done
  for dir in "${TMPDIR:-/tmp}/$tag"-[0-9]*.*; do
    [[ -d $dir ]] || continue
    owner=${dir##*/"$tag"-}
    kill -0 "${owner%%.*}" 2>/dev/null || rm -rf "$dir"
  done
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/$prefix.XXXXXX")
  mkdir -p "$tmp/logs"

  trap netns_cleanup EXIT
  trap 'say "interrupted (SIGINT)"; exit 130' INT
  trap 'say "interrupted (SIGTERM)"; exit 143' TERM
}

netns_write_run() {  # netns_write_run FILE: the run of the scripts, to step with --episodes 2
  # BO-MADDPG training in lockstep, small (2 x 40 slots, 32-transition batches), with an
  # evaluation; 3 UAVs; a domain other than 0, which the server does not care about; UDP,
  # the transport that crosses hosts.
  cat >"$1" <<'EOF'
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
}

tail_log() {  # tail_log NAME: the end of a process's log, for a failure message
  say "--- last lines of $1's log ---"
  tail -n 25 "$tmp/logs/$1.log" >&2 || true
}

# The hosts: one namespace each, a veth into the bridge namespace, multicast dropped (counted in
# the rules commented "multicast"), unicast UDP to the other hosts counted ("unicast").
netns_make_hosts() {
  ip netns add "$prefix-br"
  ip -n "$prefix-br" link add br0 type bridge
  ip -n "$prefix-br" link set br0 up
  local h ns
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
}

counter() {  # counter HOST COMMENT [TABLE]: packets of the host's rules with that comment, summed
  ip netns exec "$prefix-$1" nft list table inet "${3:-skyweave_mh}" | awk -v c="comment \"$2\"" '
    index($0, c) { for (i = 1; i < NF; i++) if ($i == "packets") s += $(i + 1) }
    END { print s + 0 }'
}

start() {  # start NAME HOST PROGRAM ARGS...: in the host's namespace, log in $tmp/logs/NAME.log
  local name=$1 host=$2
  shift 2
  # Emptied here, not only by the redirection in the background: a process started again under the
  # same name (the server) must not be judged by its predecessor's log.
  : >"$tmp/logs/$name.log"
  ip netns exec "$prefix-$host" "$@" >"$tmp/logs/$name.log" 2>&1 &
  pids[$name]=$!
}

note_shm() {  # records the Fast DDS files in /dev/shm that a running process of the run maps
  local n
  for n in "${!pids[@]}"; do
    grep -o '/dev/shm/fast[^ ]*' "/proc/${pids[$n]}/maps" 2>/dev/null >>"$tmp/shm" || true
  done
}

# fast-discovery-server on host b over UDP alone, started as process "server"; returns once it
# says it runs as a SERVER.
start_server() {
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
  start server b fast-discovery-server -i 0 -l "${addr[b]}" -p 11811 -x "$tmp/server.xml"
  local deadline=$((SECONDS + 20))
  until grep -qs 'Server is running' "$tmp/logs/server.log"; do
    kill -0 "${pids[server]}" 2>/dev/null || { tail_log server; die "fast-discovery-server exited"; }
    ((SECONDS < deadline)) || { tail_log server; die "fast-discovery-server did not start in 20 s"; }
    sleep 0.1
  done
  grep -q 'Participant Type: *SERVER' "$tmp/logs/server.log" ||
    { tail_log server; die "fast-discovery-server does not run as a SERVER"; }
}

# wait_roles SECONDS NAME...: until every one of the processes has exited, noting the shared
# memory they map. The first that fails (or the run going over SECONDS, or the server dying) makes
# it print why, with the logs, and return 1; the processes still running are left running (in
# $roles_left) for the caller to stop or to die with.
wait_roles() {
  local limit=$1 n rc still
  shift
  local deadline=$((SECONDS + limit))
  roles_left=("$@")
  while ((${#roles_left[@]} > 0)); do
    note_shm
    still=()
    for n in "${roles_left[@]}"; do
      if kill -0 "${pids[$n]}" 2>/dev/null; then
        still+=("$n")
        continue
      fi
      rc=0
      wait "${pids[$n]}" || rc=$?
      unset "pids[$n]"
      ((rc == 0)) || { tail_log "$n"; say "FAIL: $n exited with $rc"; return 1; }
    done
    roles_left=("${still[@]}")
    if ((SECONDS >= deadline)); then
      for n in "${roles_left[@]}"; do tail_log "$n"; done
      say "FAIL: the run did not end in $limit s; still running: ${roles_left[*]}"
      return 1
    fi
    kill -0 "${pids[server]}" 2>/dev/null ||
      { tail_log server; say "FAIL: fast-discovery-server died"; return 1; }
    sleep 0.5
  done
}

# same_as_sim SIM_DIR RUN_DIR CHECKPOINT_DIR: every CSV the sim wrote and its checkpoint equal the
# run's byte for byte (cmp's report on stderr); sets $compared. Prints why and returns 1 if not.
same_as_sim() {
  local sim=$1 run=$2 checkpoints=$3 f
  compared=()
  for f in episodes.csv slots.csv eval.csv eval_slots.csv decisions.csv; do
    if [[ ! -f $sim/$f ]]; then
      [[ $f == episodes.csv || $f == slots.csv ]] && { say "FAIL: the sim wrote no $f"; return 1; }
      continue
    fi
    [[ -f $run/$f ]] || { say "FAIL: the sim wrote $f, the collector did not"; return 1; }
    cmp "$sim/$f" "$run/$f" >&2 || { say "FAIL: $f differs between the sim and the hosts"; return 1; }
    compared+=("$f")
  done
  cmp "$sim/checkpoints/checkpoint.bin" "$checkpoints/checkpoint.bin" >&2 ||
    { say "FAIL: the BS's checkpoint differs from the sim's"; return 1; }
  compared+=(checkpoint.bin)
}
