#!/usr/bin/env bash
# The main job: installs what is missing, builds the release build, trains BO-MADDPG on the
# default scenario (configs/paper.yaml) as a local swarm of processes over Fast DDS for a short
# budget (100 training episodes with a noise-free evaluation after every 5: about a minute on
# 2 cores), then draws the figures into the run directory's plots/. Extra arguments go to
# `skyweave swarm`, e.g. scripts/demo.sh --uavs 5 --seed 2 (not the options it already gives).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
# Only what it runs: the launcher, which depends on the role programs it starts.
scripts/build.sh release skyweave
out=${SKYWEAVE_OUT:-runs/demo-$(date +%Y%m%d-%H%M%S)}
build/release/bin/skyweave swarm --config configs/paper.yaml --algo bo_maddpg --episodes 100 \
  --eval-every 5 --out "$out" "$@"
build/release/bin/skyweave plot "$out"
echo "summary: $out/summary.json; figures: $out/plots/"
