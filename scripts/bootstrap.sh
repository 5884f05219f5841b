#!/usr/bin/env bash
# Installs exactly the Debian packages skyweave needs that are missing. Idempotent and silent when
# nothing is missing; run by scripts/demo.sh and scripts/test.sh before they build.
set -euo pipefail

# clang, llvm (llvm-profdata, llvm-cov) and libclang-rt-14-dev (libFuzzer, the sanitizer runtimes,
# only recommended by clang): the fuzz build (scripts/fuzz.sh).
packages=(
  g++ cmake ninja-build pkg-config git procps clang-format parallel openssl
  clang llvm libclang-rt-14-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libnlopt-cxx-dev libspdlog-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev zlib1g-dev
  python3 python3-matplotlib python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "bootstrap: installing missing Debian packages: ${missing[*]}" >&2
if [[ $(id -u) -ne 0 ]]; then
  echo "bootstrap: not root; install them yourself: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
if ! apt-get install -y --no-install-recommends "${missing[@]}" >/tmp/skyweave-apt.log 2>&1; then
  # A fresh machine has no package lists yet: fetch them once and retry.
  if ! { apt-get update >>/tmp/skyweave-apt.log 2>&1 &&
         apt-get install -y --no-install-recommends "${missing[@]}" >>/tmp/skyweave-apt.log 2>&1; }; then
    echo "bootstrap: apt-get failed; see /tmp/skyweave-apt.log (last lines below)" >&2
    tail -n 20 /tmp/skyweave-apt.log >&2
    exit 1
  fi
fi
echo "bootstrap: done" >&2
