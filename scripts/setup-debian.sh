#!/usr/bin/env bash
# Installs every Debian 12 package SARE Studio needs to build, test and run.
# Idempotent: packages already present are left alone; apt-get update runs once
# per invocation and only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git clang-format ccache
  # scripts/build-qwt.sh unpacks Debian's qwt upstream tarball (.tar.bz2 today, .xz possible)
  bzip2 xz-utils
  qt6-base-dev qt6-base-dev-tools qt6-serialbus-dev
  libqt6sql6-sqlite libsocketcan2
  # The study server's driver (QPSQL), and the private PostgreSQL 15 server each PostgreSQL
  # test starts for itself (tests/storage/PostgresTestServer, docs/building.md)
  libqt6sql6-psql postgresql-15
  libeigen3-dev libedf-dev libboost-dev
  xvfb xauth poppler-utils fonts-dejavu-core
  help2man librsvg2-bin lintian desktop-file-utils appstream
  clang-14 libclang-rt-14-dev
  # The SocketCAN tests' VM (scripts/socketcan-vm): QEMU, a Debian kernel with AF_CAN and vcan
  # as modules, a static busybox for its initramfs, can-utils and iproute2 (ip, tc) inside it,
  # kmod (modinfo) to collect the modules. linux-image-amd64 only puts a kernel under /boot
  # (its initramfs generation costs about 2 min at install); nothing boots it but the tests.
  qemu-system-x86 linux-image-amd64 busybox-static can-utils iproute2 kmod
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "setup: need root or sudo to install packages" >&2; exit 1; }
  SUDO="sudo"
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
else
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Qwt for Qt 6: Debian 12 has it only for Qt 5, so it is built once from Debian's own source
# into the user's cache (about 5 minutes; nothing when the system has one or the cache does).
"$(dirname "$0")/build-qwt.sh" >/dev/null
