#!/usr/bin/env bash
# The main job: installs what is missing, builds the release build and runs the default scenario
# (configs/paper.yaml) as a local swarm of processes over Fast DDS. Extra arguments go to
# `skyweave swarm`, e.g. scripts/demo.sh --episodes 20 --uavs 5.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
scripts/build.sh release
out=${SKYWEAVE_OUT:-runs/demo-$(date +%Y%m%d-%H%M%S)}
build/release/bin/skyweave swarm --config configs/paper.yaml --policy random --episodes 10 \
  --out "$out" "$@"
echo "summary: $out/summary.json"
