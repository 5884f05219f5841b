#!/usr/bin/env bash
# The files of a DDS Security run (docs/protocol.md "Security") for `dds.security.dir`: a CA, one
# certificate and key per role (env, bs, launcher, uav-1 .. uav-N, and pinger and echo for
# `skyweave bench`), the governance and each role's permissions, signed by the CA (openssl smime).
#
#   scripts/make-certs.sh DIR N
#
# DIR/ca.pem (the identity and permissions CA; ca.key stays beside it: keep it to itself),
# DIR/governance.p7s, and per role ROLE.pem, ROLE.key, ROLE.permissions.p7s. A role's certificate
# names it (CN=uav 3) and its permissions let it publish and subscribe exactly the topics its
# role uses (common/transport/topology.cc) and the benchmarks' topics, on any domain; what a UAV
# writes in its own name (action, status, proposal, experience) UAV i may publish only in its own
# partition "from uav i", every other topic in any partition. The governance admits
# authenticated participants only and encrypts discovery, liveliness and data. ECDSA P-256,
# valid 10 years. Making a folder again replaces its files.
set -euo pipefail

if [[ $# -ne 2 || ! $2 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: scripts/make-certs.sh DIR N   (N: the number of UAVs, >= 1)" >&2
  exit 2
fi
dir=$1
uavs=$2
command -v openssl >/dev/null || { echo "make-certs: openssl is missing (apt-get install openssl)" >&2; exit 1; }
mkdir -p "$dir"
cd "$dir"

key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; }
sign() { openssl smime -sign -in "$1" -text -out "$2" -signer ca.pem -inkey ca.key; }

key ca.key
openssl req -x509 -new -key ca.key -sha256 -days 3650 -subj "/CN=skyweave CA" -out ca.pem

cat >governance.xml <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign governance.xml governance.p7s

# Topics as the topology gives them to each role (ready both ways for everyone), and the
# benchmarks' own (`skyweave bench`: skyweave/bench/...).
topics() {
  for t in "$@"; do echo "          <topic>skyweave/$t</topic>"; done
  echo "          <topic>skyweave/bench/*</topic>"
}
# An allow rule of its own for publishing the topics $1 in partition $2 only. Its own, and ahead
# of the role's other rule: Fast DDS checks a writer against the first rule that names its topic,
# and a writer's partitions against every publish element of that rule (a "*" beside it would
# admit any partition).
own_partition_rule() {
  [[ -z $1 ]] && return
  echo "      <allow_rule>"
  echo "        <domains><id_range><min>0</min><max>232</max></id_range></domains>"
  echo "        <publish>"
  echo "          <topics>"
  for t in $1; do echo "            <topic>skyweave/$t</topic>"; done
  echo "          </topics>"
  echo "          <partitions><partition>$2</partition></partitions>"
  echo "        </publish>"
  echo "      </allow_rule>"
}
permissions() {  # ROLE FILE "PUBLISHED" "SUBSCRIBED" ["PUBLISHED FROM ITS OWN PARTITION" PARTITION]
  cat >"$2.permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <permissions>
    <grant name="$2">
      <subject_name>CN=$1</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2099-01-01T00:00:00</not_after></validity>
$(own_partition_rule "${5:-}" "${6:-}")
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish>
          <topics>
$(topics $3)
          </topics>
          <partitions><partition>*</partition></partitions>
        </publish>
        <subscribe>
          <topics>
$(topics $4)
          </topics>
          <partitions><partition>*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$2.permissions.xml" "$2.permissions.p7s"
}

role() {  # ROLE "PUBLISHED" "SUBSCRIBED" ["PUBLISHED FROM ITS OWN PARTITION" PARTITION]
  local file=${1// /-}
  key "$file.key"
  openssl req -new -key "$file.key" -subj "/CN=$1" -out "$file.csr"
  openssl x509 -req -in "$file.csr" -CA ca.pem -CAkey ca.key -CAcreateserial -days 3650 -sha256 \
    -out "$file.pem" 2>/dev/null
  rm -f "$file.csr"
  permissions "$1" "$file" "$2" "$3" "${4:-}" "${5:-}"
}

role env "slot observation metrics ready" "action formation ready"
role bs "formation policy metrics ready" "slot status experience ready"
role launcher "ready" "metrics ready"
for ((i = 1; i <= uavs; i++)); do
  role "uav $i" "metrics ready" "slot observation formation policy proposal ready" \
    "action status proposal experience" "from uav $i"
done
# The round trip of `skyweave bench dds-pingpong` (and of bench swarm's RTT figure).
role pinger "" ""
role echo "" ""
echo "make-certs: $dir: CA, governance, $((uavs + 3)) roles (env, bs, launcher, uav-1..uav-$uavs) and the benchmarks' pinger and echo" >&2
