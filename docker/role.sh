#!/bin/sh
# The image's entry point for the docker-compose services (docs/deployment.md): checks the run's
# settings, taken from the environment (.env), and runs one role program with them. Every role of
# the run gets the same --config, --run-id, --episodes and --set options, so every process reads
# the same configuration.
#
#   role.sh env|bs|uav|collector|discovery
#
# Exit 2, with a message naming the variable, when a setting is bad; else the program's own code.
set -eu
role=${1:-}
fail() {
  echo "skyweave compose service ${role:-?}: $*" >&2
  exit 2
}

positive() {  # positive NAME VALUE: a plain positive integer
  case $2 in
    '' | *[!0-9]* | 0*) fail "$1='$2' is not a positive integer" ;;
  esac
}
positive UAVS "${UAVS-}"
positive EPISODES "${EPISODES-}"
case ${RUN_ID-} in
  '' | .* | *[!A-Za-z0-9._-]*)
    fail "RUN_ID='${RUN_ID-}' is not a run id: letters, digits, '.', '_', '-', not starting with '.'" ;;
esac
[ -f "${CONFIG-}" ] ||
  fail "CONFIG='${CONFIG-}' is no file in the image (the repository's configs/ are /opt/skyweave/configs)"
case ${DISCOVERY_SERVER-} in
  '' | ?*:[0-9]*) ;;
  *) fail "DISCOVERY_SERVER='$DISCOVERY_SERVER' is not HOST:PORT (or empty: simple discovery)" ;;
esac
run_dir=/runs/$RUN_ID
# DDS Security: the host's CERTS folder is mounted at /certs (docker-compose.yml).
if [ -n "${CERTS-}" ]; then
  [ -f /certs/ca.pem ] && [ -f /certs/governance.p7s ] ||
    fail "CERTS='$CERTS' holds no ca.pem and governance.p7s at /certs (make it with scripts/make-certs.sh DIR UAVS)"
  # Debian's fast-discovery-server has no credentials: secure roles would never authenticate it.
  [ -z "${DISCOVERY_SERVER-}" ] ||
    fail "CERTS with DISCOVERY_SERVER='$DISCOVERY_SERVER': the discovery service runs without DDS Security, so secure roles cannot use it; leave DISCOVERY_SERVER empty (simple discovery)"
fi

# The options of every role: SETS is KEY=VALUE words, each one --set (split at spaces, no globbing,
# so a YAML list such as uavs.start=[[100,100],[200,200]] stays one word). Containers share no
# /dev/shm: UDP only. The server (or '' = simple discovery) quoted as YAML, so empty stays a string.
set -f
common="--config $CONFIG --run-id $RUN_ID --episodes $EPISODES --set uavs.count=$UAVS"
common="$common --set dds.transport=udp --set dds.discovery_server='${DISCOVERY_SERVER-}'"
[ -z "${CERTS-}" ] || common="$common --set dds.security.dir=/certs"
for kv in ${SETS-}; do
  case $kv in
    ?*=*) common="$common --set $kv" ;;
    *) fail "SETS word '$kv' is not KEY=VALUE" ;;
  esac
done

case $role in
  env) exec skyweave-env $common ;;
  bs) exec skyweave-bs $common --checkpoint-dir "$run_dir/checkpoints" ;;
  uav) exec skyweave-uav $common --id auto --policy "${POLICY:-hover}" ;;
  collector)
    # The collector alone checks it: the others would see the directory it has just made.
    [ -z "$(ls -A "$run_dir" 2>/dev/null)" ] ||
      fail "RUN_ID='$RUN_ID': $run_dir is in the volume already (an earlier run): give a new RUN_ID, or remove the volume (docker-compose down -v)"
    exec skyweave collect $common --out "$run_dir"
    ;;
  discovery)
    if [ -z "${DISCOVERY_SERVER-}" ]; then
      echo "discovery: not used (DISCOVERY_SERVER is empty: the roles use simple discovery)"
      exit 0
    fi
    # Debian's server, listening on this container's address, until the collector has written the
    # run's summary.json (its last file, also when the run fails) or the container is stopped.
    port=${DISCOVERY_SERVER##*:}
    fast-discovery-server -i 0 -l "$(hostname -i | cut -d' ' -f1)" -p "$port" &
    server=$!
    trap 'kill $server 2>/dev/null; exit 0' TERM INT
    while [ ! -e "$run_dir/summary.json" ] && kill -0 $server 2>/dev/null; do sleep 1; done
    kill $server 2>/dev/null || true
    wait $server || true
    echo "discovery: run $RUN_ID is over, server stopped"
    ;;
  *) fail "unknown service '$role'; one of env, bs, uav, collector, discovery" ;;
esac
