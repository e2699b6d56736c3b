#!/usr/bin/env bash
# Builds the initramfs of the SocketCAN test VM (docs/hardware.md, "The hardware path on a
# real kernel"):
#   build-initramfs.sh OUT.cpio.gz [KERNEL_VERSION]
# Busybox (static: the initramfs has no libc) plus the kernel modules that give the guest its
# 9p root and a vcan interface, and the guest's /init (init.sh beside this script). The kernel
# version defaults to the newest /lib/modules/* that has a /boot/vmlinuz-*; the modules must be
# that kernel's own, since a module only loads into the kernel it was built for.
# Exit 77 (CTest's skip) when busybox, the kernel or a module is missing.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
out=${1:?usage: build-initramfs.sh OUT.cpio.gz [KERNEL_VERSION]}
if [ $# -ge 2 ]; then
  kver=$2
else
  kver=$("$here/find-kernel.sh" version) || exit 77
fi

busybox=/bin/busybox
# Debian's busybox-static puts a static binary there; the dynamic "busybox" package does too,
# and that one cannot run in an initramfs without a libc: refuse it.
if [ ! -x "$busybox" ] || { command -v readelf >/dev/null && LC_ALL=C readelf -l "$busybox" | grep -q INTERP; }; then
  echo "build-initramfs: no static $busybox (apt-get install busybox-static)" >&2
  exit 77
fi

# virtio_pci: the bus the 9p devices sit on; 9pnet_virtio + 9p: the host's root and the job
# directory; can + can-raw: AF_CAN and CAN_RAW sockets (what Qt's socketcan plugin opens); vcan:
# the virtual interface. Their dependencies come from modinfo, loaded first.
wanted=(virtio_pci 9pnet_virtio 9p can can-raw vcan)
# sch_tbf: a token-bucket qdisc gives vcan0 (which transmits instantly) the limited rate and
# short queue of a real CAN controller, so that a flood fills the transmit queue. Optional: the
# tests that need it say so when it is missing.
optional=(sch_tbf)

work=$(mktemp -d "${TMPDIR:-/tmp}/sare-initramfs.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work"/{bin,dev,proc,sys,newroot,job,lib/modules}

declare -A seen=()
order=()
# Depth first over "depends" so that every module comes after what it needs (insmod, unlike
# modprobe, does not resolve dependencies).
add_module() {
  local name=$1 dep deps
  name=${name//-/_}
  [ -n "${seen[$name]:-}" ] && return 0
  seen[$name]=1
  local file
  # A dependency modinfo does not know cannot be loaded anyway; the module that needs it then
  # fails in the guest's insmod, which names it.
  file=$(modinfo -k "$kver" -F filename "$name" 2>/dev/null) || return 0
  [ "$file" = "(builtin)" ] && return 0 # built into this kernel
  deps=$(modinfo -k "$kver" -F depends "$name")
  IFS=, read -ra deps_arr <<<"$deps"
  for dep in "${deps_arr[@]}"; do
    [ -n "$dep" ] && add_module "$dep"
  done
  local target="$work/lib/modules/$name.ko"
  # Later Debian kernels compress modules; busybox insmod wants them plain.
  case "$file" in
    *.ko) cp "$file" "$target" ;;
    *.ko.xz) xz -dc "$file" >"$target" ;;
    *.ko.zst) zstd -qdc "$file" >"$target" ;;
    *.ko.gz) gzip -dc "$file" >"$target" ;;
    *) echo "build-initramfs: unknown module format $file" >&2; exit 1 ;;
  esac
  order+=("$name")
}
for m in "${wanted[@]}"; do
  if ! modinfo -k "$kver" -F filename "$m" >/dev/null 2>&1; then
    echo "build-initramfs: module $m not found for kernel $kver (apt-get install linux-image-amd64)" >&2
    exit 77
  fi
  add_module "$m"
done
for m in "${optional[@]}"; do
  if modinfo -k "$kver" -F filename "$m" >/dev/null 2>&1; then
    add_module "$m"
  fi
done
printf '%s\n' "${order[@]}" >"$work/lib/modules/order"

cp "$busybox" "$work/bin/busybox"
# Applet links, so that init.sh reads like ordinary shell.
for applet in $("$busybox" --list); do
  [ "$applet" = busybox ] || ln -s busybox "$work/bin/$applet"
done
cp "$here/init.sh" "$work/init"
chmod 755 "$work/init"

# newc is the only cpio format the kernel unpacks; gzip is built into every Debian kernel. The
# archive is written beside OUT and renamed, so a reader never sees half of one.
tmp_out=$(mktemp "$out.XXXXXX")
(cd "$work" && find . | LC_ALL=C sort | "$busybox" cpio -o -H newc 2>/dev/null) | gzip -1 >"$tmp_out"
mv -f "$tmp_out" "$out"
