#!/usr/bin/env bash
# Checks that a change of the code changes no result: runs the same set of runs with a reference
# build and with this checkout's release build and compares their output files byte for byte.
#
#   scripts/same_results.sh REV          build git revision REV (a worktree under build/) as the reference
#   scripts/same_results.sh BIN_DIR      use the binaries in BIN_DIR (skyweave, skyweave-env, ...) as the reference
#
# The set: a 3-episode sim of bo_maddpg, joint and layered (each with an evaluation after every
# episode); sims of every formation strategy under a random scripted policy; swarms of N = 1, 3 and
# 8 UAV processes training bo_maddpg. Compared: episodes.csv, slots.csv, eval.csv, eval_slots.csv, decisions.csv and
# checkpoints/checkpoint.bin, whichever the reference writes. Exit 0 when every file is equal, 1 otherwise.
# Both builds must be made for the same CPU (release builds use -march=native).
set -euo pipefail
ref=${1:?usage: scripts/same_results.sh REV|BIN_DIR}
cd "$(dirname "$0")/.."
root=$PWD

if [[ -x "$ref/skyweave" ]]; then
  ref_bin=$(cd "$ref" && pwd)
else
  sha=$(git rev-parse --verify "$ref^{commit}")
  tree=$root/build/ref-${sha:0:12}
  if [[ ! -x $tree/build/release/bin/skyweave ]]; then
    [[ -d $tree ]] || git worktree add --detach "$tree" "$sha" >/dev/null
    echo "same_results: building the reference ${sha:0:12} in $tree" >&2
    (cd "$tree" && scripts/build.sh release >/dev/null)
  fi
  ref_bin=$tree/build/release/bin
fi
scripts/build.sh release >/dev/null
new_bin=$root/build/release/bin

work=$(mktemp -d /tmp/skyweave-same.XXXXXX)
trap 'rm -rf "$work"' EXIT

# name|command arguments (after `skyweave`)
runs=(
  "sim-bo_maddpg|sim --algo bo_maddpg --episodes 3 --eval-every 1 --eval-episodes 1 --seed 7"
  "sim-joint|sim --algo joint --episodes 3 --eval-every 1 --eval-episodes 1 --seed 7"
  "sim-layered|sim --algo layered --episodes 3 --eval-every 1 --eval-episodes 1 --seed 7"
  "sim-bo|sim --algo bo --episodes 2 --seed 7"
  "sim-eda_nf|sim --policy random --episodes 2 --seed 3 --set formation.strategy=eda_nf"
  "sim-non_coop|sim --policy random --episodes 2 --seed 3 --set formation.strategy=non_coop"
  "sim-buffer|sim --policy random --episodes 2 --seed 3 --set formation.strategy=buffer"
  "sim-dynamic_nf|sim --policy random --episodes 2 --seed 3 --set formation.strategy=dynamic_nf"
  "swarm-1|swarm --algo bo_maddpg --uavs 1 --episodes 2 --eval-every 1 --set episode.slots=50 --seed 5"
  "swarm-3|swarm --algo bo_maddpg --uavs 3 --episodes 2 --eval-every 1 --set episode.slots=50 --seed 5"
  "swarm-8|swarm --algo bo_maddpg --uavs 8 --episodes 2 --eval-every 1 --set episode.slots=50 --seed 5"
  "swarm-3-joint|swarm --algo joint --uavs 3 --episodes 2 --eval-every 1 --set episode.slots=50 --seed 5"
)
# A file the reference wrote must be written equal; one only the new build writes (a new output)
# is not compared.
files=(episodes.csv slots.csv eval.csv eval_slots.csv decisions.csv checkpoints/checkpoint.bin)

status=0
for entry in "${runs[@]}"; do
  name=${entry%%|*}
  read -r -a args <<<"${entry#*|}"
  for side in ref new; do
    bin=$ref_bin; [[ $side == new ]] && bin=$new_bin
    if ! "$bin/skyweave" "${args[@]}" --out "$work/$side/$name" >"$work/$side-$name.log" 2>&1; then
      echo "FAIL $name: the $side build failed; log:" >&2
      tail -n 20 "$work/$side-$name.log" >&2
      status=1
      continue 2
    fi
  done
  compared=0
  for f in "${files[@]}"; do
    a=$work/ref/$name/$f b=$work/new/$name/$f
    if [[ -f $a ]]; then
      if ! cmp -s "$a" "$b"; then
        echo "FAIL $name: $f differs" >&2
        status=1
      fi
      compared=$((compared + 1))
    fi
  done
  echo "same_results: $name: $compared files compared" >&2
done
if [[ $status -eq 0 ]]; then echo "same_results: every file equal" >&2; fi
exit $status
