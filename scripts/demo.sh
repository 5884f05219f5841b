#!/usr/bin/env bash
# The main job: installs what is missing, builds the release build and runs the default scenario
# (configs/paper.yaml). Extra arguments go to `skyweave sim`, e.g. scripts/demo.sh --episodes 20.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
scripts/build.sh release
out=${SKYWEAVE_OUT:-runs/demo-$(date +%Y%m%d-%H%M%S)}
build/release/bin/skyweave sim --config configs/paper.yaml --policy random --episodes 10 \
  --out "$out" "$@"
echo "run directory: $out"
echo "summary:       $out/summary.json"
