#!/usr/bin/env bash
# The docker-compose experiment tested for real (docs/deployment.md): a private Docker daemon in a
# network namespace of its own, the image of scripts/docker-image.sh, a 3-UAV lockstep bo_maddpg
# run with `docker-compose up --scale uav=3`, and its episodes.csv, slots.csv and checkpoint
# compared byte for byte with `skyweave sim` of the same options. Run by the test suite (ctest
# -R compose_smoke); as root, as the suite is.
#
#   scripts/compose-smoke.sh [--secure]
#
# --secure: the same run under DDS Security, its folder made by scripts/make-certs.sh and given to
# docker-compose as CERTS (docs/deployment.md); the run directory's run.json must name /certs.
#
# Installs docker.io, docker-compose, debootstrap and iproute2 (ip netns) if missing. Touches
# nothing of the host's network namespace (the daemon's bridges live in its own) and leaves nothing
# behind, also on failure: no container, network, volume, daemon, mount, namespace or temporary
# folder (a run killed outright leaves them to the next run, which removes them first). Exit 0
# when the results are equal; 1 with the reason otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
started=$SECONDS
say() { echo "compose-smoke: $*" >&2; }
die() {
  say "FAILED: $*"
  exit 1
}
secure=0
case ${1:-} in
  '') ;;
  --secure) secure=1 ;;
  *) echo "usage: scripts/compose-smoke.sh [--secure]" >&2; exit 2 ;;
esac
[[ $(id -u) == 0 ]] || die "needs root (apt-get, ip netns, dockerd)"

# --- the packages ---------------------------------------------------------------------------
missing=()
for p in docker.io docker-compose debootstrap iproute2; do
  [[ $(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true) == "install ok installed" ]] ||
    missing+=("$p")
done
if ((${#missing[@]})); then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt_log=/tmp/skyweave-compose-apt.log
  apt-get install -y -o DPkg::Lock::Timeout=300 "${missing[@]}" >"$apt_log" 2>&1 ||
    { apt-get update >>"$apt_log" 2>&1 &&
      apt-get install -y -o DPkg::Lock::Timeout=300 "${missing[@]}" >>"$apt_log" 2>&1; } ||
    { tail -n 20 "$apt_log" >&2; die "apt-get install ${missing[*]} failed ($apt_log)"; }
fi
# The host's own network namespace must not change: its links now, compared at the end.
host_links() { ip -o link show | awk -F': ' '{ print $2 }' | sed 's/@.*//' | sort; }
host_links_before=$(host_links)

# --- what this run makes, and how it is all removed ---------------------------------------------
prefix=skyweave-compose-smoke
ns=""
tmp=""
dockerd_pid=""

# Stops the daemon of folder $1 (its pid file, else PID $3) and removes its mounts, namespace $2
# and the folder. Only what this script made: the daemon by its PID, processes and mounts that name
# the folder.
remove_world() {
  local dir=$1 netns=$2 pid=${3:-} i
  [[ -s $dir/dockerd.pid ]] && pid=$(cat "$dir/dockerd.pid")
  if [[ -n $pid ]] && [[ -r /proc/$pid/cmdline ]] && tr '\0' ' ' <"/proc/$pid/cmdline" |
    grep -qF -- "--data-root $dir/data"; then
    kill -TERM "$pid" 2>/dev/null || true
    for ((i = 0; i < 200; i++)); do [[ -d /proc/$pid ]] || break; sleep 0.1; done
    [[ -d /proc/$pid ]] && { say "dockerd $pid did not stop on SIGTERM: SIGKILL"; kill -KILL "$pid"; }
    for ((i = 0; i < 50; i++)); do [[ -d /proc/$pid ]] || break; sleep 0.1; done
  fi
  # A daemon killed outright leaves its containerd (and shims); each names the folder.
  local p
  for p in /proc/[0-9]*; do
    [[ -r $p/cmdline ]] || continue
    if tr '\0' ' ' <"$p/cmdline" 2>/dev/null | grep -qF -- "$dir/"; then
      say "killing leftover process ${p#/proc/}: $(tr '\0' ' ' <"$p/cmdline" | cut -c1-120)"
      kill -KILL "${p#/proc/}" 2>/dev/null || true
    fi
  done
  # The nsfs mount dockerd leaves at EXEC_ROOT/netns/default, overlays of a killed daemon: deepest
  # first.
  local m
  while read -r m; do
    umount "$m" 2>/dev/null || umount -l "$m" || say "cannot unmount $m"
  done < <(awk -v d="$dir/" 'index($2, d) == 1 { print $2 }' /proc/self/mounts | sort -r)
  [[ -n $netns ]] && [[ -e /run/netns/$netns ]] && ip netns delete "$netns"
  rm -rf "$dir"
}

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [[ -n $tmp ]]; then
    if [[ -n $dockerd_pid ]] && [[ -d /proc/$dockerd_pid ]]; then
      (cd "$root" && DOCKER_HOST=unix://$tmp/docker.sock COMPOSE_PROJECT_NAME=skyweave \
        timeout 120 docker-compose down -v --remove-orphans >"$tmp/down.log" 2>&1) ||
        { say "docker-compose down failed:"; tail -n 5 "$tmp/down.log" >&2; }
    fi
    remove_world "$tmp" "$ns" "$dockerd_pid"
    # Proof of it: nothing of this run is left.
    [[ -e $tmp ]] && { say "left behind: $tmp"; rc=1; }
    [[ -e /run/netns/$ns ]] && { say "left behind: network namespace $ns"; rc=1; }
    grep -qF " $tmp/" /proc/self/mounts && { say "left behind: mounts under $tmp"; rc=1; }
    [[ -n $dockerd_pid ]] && [[ -d /proc/$dockerd_pid ]] && { say "left behind: dockerd $dockerd_pid"; rc=1; }
    # New bridges or veths on the host would be Docker's: it must have made them in $ns only.
    local new
    new=$(comm -13 <(echo "$host_links_before") <(host_links) | grep -E '^(br-|docker|veth)' || true)
    [[ -z $new ]] || { say "the host's network namespace has new links: $new"; rc=1; }
  fi
  ((rc == 0)) && say "passed in $((SECONDS - started)) s" || say "exit $rc after $((SECONDS - started)) s"
  exit "$rc"
}
trap cleanup EXIT
trap 'say "stopped by a signal"; exit 1' INT TERM

# A run killed outright (SIGKILL, a timeout) left its world: remove it, if its script is gone.
for old in /tmp/"$prefix".*; do
  [[ -d $old ]] || continue
  owner=$(cat "$old/owner.pid" 2>/dev/null || true)
  [[ -n $owner ]] && [[ -d /proc/$owner ]] && continue
  say "removing what an earlier run left: $old"
  remove_world "$old" "$(cat "$old/netns" 2>/dev/null || true)"
done

tmp=$(mktemp -d "/tmp/$prefix.XXXXXX")
echo $$ >"$tmp/owner.pid"
ns=$prefix-$$
echo "$ns" >"$tmp/netns"
# Every docker and docker-compose command of this script talks to the private daemon only.
unset DOCKER_CONTEXT COMPOSE_FILE
export DOCKER_HOST=unix://$tmp/docker.sock

# --- the private daemon -------------------------------------------------------------------------
# Its own network namespace: the compose network's bridge and veths are made there, not on the
# host; its socket, data and state are in $tmp.
ip netns add "$ns" || die "ip netns add $ns failed"
ip -n "$ns" link set lo up
mkdir -p "$tmp/data" "$tmp/exec"
nsenter --net="/run/netns/$ns" dockerd --iptables=false --ip6tables=false --ip-masq=false \
  --ip-forward=false --bridge=none --storage-driver=overlay2 \
  --exec-opt native.cgroupdriver=cgroupfs --data-root "$tmp/data" --exec-root "$tmp/exec" \
  --pidfile "$tmp/dockerd.pid" -H "unix://$tmp/docker.sock" >"$tmp/dockerd.log" 2>&1 &
dockerd_pid=$!
for ((i = 0; i < 300; i++)); do
  docker version >/dev/null 2>&1 && break
  [[ -d /proc/$dockerd_pid ]] || { tail -n 20 "$tmp/dockerd.log" >&2; die "dockerd exited at start"; }
  sleep 0.1
done
docker version >/dev/null 2>&1 || { tail -n 20 "$tmp/dockerd.log" >&2; die "dockerd not up after 30 s"; }
say "private dockerd $dockerd_pid in network namespace $ns"

# --- the image ----------------------------------------------------------------------------------
t=$SECONDS
scripts/docker-image.sh || die "scripts/docker-image.sh failed"
say "image built in $((SECONDS - t)) s"

# --- the run, in containers -----------------------------------------------------------------------
uavs=3 episodes=2 run_id=smoke-$$
sets="learn.algo=bo_maddpg seed=1"
export COMPOSE_PROJECT_NAME=skyweave UAVS=$uavs EPISODES=$episodes RUN_ID=$run_id SETS=$sets \
  POLICY=hover CONFIG=/opt/skyweave/configs/paper.yaml DISCOVERY_SERVER= IMAGE=skyweave:latest \
  CERTS=
if ((secure)); then
  scripts/make-certs.sh "$tmp/certs" "$uavs" 2>/dev/null || die "scripts/make-certs.sh failed"
  export CERTS=$tmp/certs
  say "DDS Security: certificates of $uavs UAVs in $CERTS"
fi
t=$SECONDS
timeout 600 docker-compose up --no-color --scale uav=$uavs >"$tmp/up.log" 2>&1 ||
  { tail -n 30 "$tmp/up.log" >&2; die "docker-compose up failed or took over 600 s"; }
say "docker-compose up --scale uav=$uavs ran in $((SECONDS - t)) s"
# Every container ran to the end: exit 0 each, and exactly one UAV replica per UAV.
mapfile -t states < <(docker-compose ps -q | xargs docker inspect -f '{{.Name}} {{.State.ExitCode}}')
bad=$(printf '%s\n' "${states[@]}" | awk '$2 != 0')
[[ -z $bad ]] || { tail -n 30 "$tmp/up.log" >&2; die "containers failed: $bad"; }
replicas=$(printf '%s\n' "${states[@]}" | grep -c '_uav_' || true)
((replicas == uavs)) || die "$replicas uav replicas, expected $uavs: ${states[*]}"
for ((k = 1; k <= uavs; k++)); do
  grep -q "uav $k: id from the container's docker-compose name" "$tmp/up.log" ||
    die "no replica took UAV id $k (see the uav lines of docker-compose up)"
done
docker cp "$(docker-compose ps -q collector)":/runs/"$run_id" "$tmp/compose-run" ||
  die "no run directory /runs/$run_id in the volume"

# --- the same run in one process, and the comparison ----------------------------------------------
sim_sets=()
for kv in $sets; do sim_sets+=(--set "$kv"); done
build/release/bin/skyweave sim --config configs/paper.yaml --episodes "$episodes" \
  --set uavs.count=$uavs "${sim_sets[@]}" --policy hover --out "$tmp/sim-run" >"$tmp/sim.log" 2>&1 ||
  { tail -n 20 "$tmp/sim.log" >&2; die "skyweave sim failed"; }
for f in episodes.csv slots.csv checkpoints/checkpoint.bin; do
  [[ -s $tmp/compose-run/$f ]] || die "the compose run wrote no $f"
  cmp "$tmp/sim-run/$f" "$tmp/compose-run/$f" >&2 ||
    die "$f of docker-compose differs from skyweave sim with the same options"
done
if ((secure)); then
  grep -q '"security_dir": "/certs"' "$tmp/compose-run/run.json" ||
    die "the compose run's run.json names no dds.security.dir /certs: it did not run secured"
fi
say "episodes.csv, slots.csv and the checkpoint equal skyweave sim's ($(($(wc -l <"$tmp/compose-run/slots.csv") - 1)) slot rows)"
