#!/usr/bin/env bash
# Builds the image docker-compose.yml runs (docs/deployment.md) with nothing from an image
# registry, in three steps:
#   1. the release binaries: scripts/build.sh release skyweave (incremental);
#   2. the base image BASE_IMAGE, if the daemon lacks it: Debian 12 from debootstrap
#      --variant=minbase with the runtime libraries, `docker import`ed; the root filesystem's tar is
#      kept in build/docker/ and imported again next time (--rebuild-base makes it anew);
#   3. the image IMAGE: the Dockerfile over a staging folder holding only bin/, configs/ and
#      docker/, built with no network (docker build --network=none), checked by running
#      `skyweave --version` inside it.
#
#   scripts/docker-image.sh [--rebuild-base]
#
# Environment: DOCKER_HOST (the daemon; default the system's), IMAGE (skyweave:latest),
# BASE_IMAGE (skyweave-base:bookworm), DEBIAN_MIRROR (http://deb.debian.org/debian). Making the base
# image needs root (debootstrap) and the Debian mirror; the rest needs only the daemon.
set -euo pipefail
cd "$(dirname "$0")/.."
image=${IMAGE:-skyweave:latest}
base=${BASE_IMAGE:-skyweave-base:bookworm}
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
rebuild_base=0
case ${1:-} in
  '') ;;
  --rebuild-base) rebuild_base=1 ;;
  *) echo "usage: scripts/docker-image.sh [--rebuild-base]" >&2; exit 2 ;;
esac
say() { echo "docker-image: $*" >&2; }
die() { say "error: $*"; exit 1; }
command -v docker >/dev/null || die "no docker client (apt-get install docker.io)"
docker version --format '{{.Server.Version}}' >/dev/null 2>&1 ||
  die "no Docker daemon at ${DOCKER_HOST:-the default socket}"

# What the programs load (ldd of build/release/bin/*) and fast-discovery-server (fastdds-tools).
packages=libfastrtps2.9,libfastcdr1,libyaml-cpp0.7,libspdlog1.10,libfmt9,libnlopt0,fastdds-tools
programs=(skyweave skyweave-env skyweave-bs skyweave-uav)

say "release build (scripts/build.sh release skyweave)"
scripts/build.sh release skyweave >build/docker-build.log 2>&1 ||
  { tail -20 build/docker-build.log >&2; die "release build failed (build/docker-build.log)"; }

mkdir -p build/docker
rootfs_tar=build/docker/base-bookworm-$(echo "$packages" | md5sum | cut -c1-12).tar
if ((rebuild_base)) || ! docker image inspect "$base" >/dev/null 2>&1; then
  if ((rebuild_base)) || [[ ! -s $rootfs_tar ]]; then
    [[ $(id -u) == 0 ]] || die "making the base image needs root (debootstrap)"
    command -v debootstrap >/dev/null || die "no debootstrap (apt-get install debootstrap)"
    rootfs=$(mktemp -d /tmp/skyweave-rootfs.XXXXXX)
    trap 'rm -rf "$rootfs"' EXIT
    say "debootstrap --variant=minbase bookworm with $packages ($mirror)"
    debootstrap --variant=minbase --include="$packages" bookworm "$rootfs" "$mirror" \
      >build/docker/debootstrap.log 2>&1 ||
      { tail -20 build/docker/debootstrap.log >&2; die "debootstrap failed (build/docker/debootstrap.log)"; }
    # The package cache and lists are of no use without a network.
    rm -rf "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/lib/apt/lists/*
    tar -C "$rootfs" -cf "$rootfs_tar.tmp" . && mv "$rootfs_tar.tmp" "$rootfs_tar"
    rm -rf "$rootfs"
    trap - EXIT
  fi
  say "docker import $rootfs_tar as $base"
  docker import "$rootfs_tar" "$base" >/dev/null
fi

# The build context: only what the Dockerfile copies.
stage=build/docker/context
rm -rf "$stage"
mkdir -p "$stage/bin"
for p in "${programs[@]}"; do cp build/release/bin/"$p" "$stage/bin/"; done
cp -r configs docker "$stage/"
say "docker build $image (context: $(du -sh "$stage" | cut -f1))"
DOCKER_BUILDKIT=0 docker build --network=none --build-arg "BASE=$base" -t "$image" \
  -f Dockerfile "$stage" >build/docker/image-build.log 2>&1 ||
  { tail -20 build/docker/image-build.log >&2; die "docker build failed (build/docker/image-build.log)"; }
# Every library found, the programs start: the image runs what this checkout built.
docker run --rm --network=none "$image" --version >/dev/null ||
  die "skyweave does not start in $image (a library missing from the base image?)"
say "built $image"
