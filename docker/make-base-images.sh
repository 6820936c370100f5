#!/usr/bin/env bash
# Make the two base images of docker/Dockerfile locally, where no registry is
# reachable, from Debian's packages (debootstrap + docker import), tagged as the
# standard images so the same Dockerfile builds unchanged:
#
#   debian:bookworm-slim   Debian 12, minbase
#   rust:1.95-bookworm     Debian 12 with gcc, libc6-dev, libssl-dev and pkg-config
#                          (as in the official image), plus this machine's own
#                          Rust toolchain (rustup's server is not reachable here), and
#                          this machine's CA bundle (its egress proxy signs TLS, and
#                          cargo fetches crates through it)
#
# An image that already exists is left alone. Prints the tags it made, one per line, on
# stdout (so a caller can remove them again). Needs root, debootstrap and docker.
set -euo pipefail
RUNTIME_TAG=${RUNTIME_TAG:-debian:bookworm-slim}
RUST_TAG=${RUST_TAG:-rust:1.95-bookworm}
MIRROR=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
work=$(mktemp -d /tmp/v2x-base.XXXXXX)
trap 'rm -rf "$work"' EXIT

have() { docker image inspect "$1" >/dev/null 2>&1; }
need() { command -v "$1" >/dev/null 2>&1 || { echo "make-base-images: $1 is missing (apt-get install $2)" >&2; exit 1; }; }
need debootstrap debootstrap
need docker docker.io

import() { # rootfs tag [docker import --change ...]
  local root=$1 tag=$2; shift 2
  tar -C "$root" -c . | docker import "$@" - "$tag" >/dev/null
  echo "$tag"
}

if ! have "$RUNTIME_TAG"; then
  echo "make-base-images: $RUNTIME_TAG from Debian bookworm (debootstrap)" >&2
  debootstrap --variant=minbase bookworm "$work/runtime" "$MIRROR" >"$work/runtime.log" 2>&1 \
    || { tail -20 "$work/runtime.log" >&2; exit 1; }
  rm -rf "$work/runtime/var/cache/apt/archives/"*.deb "$work/runtime/var/lib/apt/lists/"*
  import "$work/runtime" "$RUNTIME_TAG" --change 'CMD ["bash"]'
fi

if ! have "$RUST_TAG"; then
  toolchain=$(rustc --print sysroot)
  version=$(rustc --version)
  echo "make-base-images: $RUST_TAG from Debian bookworm + gcc, and $version from $toolchain" >&2
  debootstrap --variant=minbase --include=gcc,libc6-dev,ca-certificates,libssl-dev,pkg-config bookworm "$work/rust" "$MIRROR" \
    >"$work/rust.log" 2>&1 || { tail -20 "$work/rust.log" >&2; exit 1; }
  rm -rf "$work/rust/var/cache/apt/archives/"*.deb
  mkdir -p "$work/rust/usr/local/rust" "$work/rust/usr/local/cargo"
  cp -a "$toolchain/bin" "$toolchain/lib" "$work/rust/usr/local/rust/"
  cp /etc/ssl/certs/ca-certificates.crt "$work/rust/etc/ssl/certs/ca-certificates.crt"
  import "$work/rust" "$RUST_TAG" \
    --change 'ENV PATH=/usr/local/rust/bin:/usr/local/cargo/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
    --change 'ENV CARGO_HOME=/usr/local/cargo' \
    --change 'CMD ["bash"]'
fi
