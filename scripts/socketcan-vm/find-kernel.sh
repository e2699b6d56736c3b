#!/usr/bin/env bash
# Prints the kernel the SocketCAN test VM boots: find-kernel.sh version|image
# The newest version that has both a readable /boot/vmlinuz-VERSION and its modules with vcan
# (the host's own running kernel may be another one, or none of Debian's: in a container it is
# the host's, and its /lib/modules is usually absent). Exit 77 (CTest's skip) when there is none.
set -euo pipefail

what=${1:-version}
found=""
for dir in /lib/modules/*/; do
  v=$(basename "$dir")
  [ -r "/boot/vmlinuz-$v" ] || continue
  modinfo -k "$v" -F filename vcan >/dev/null 2>&1 || continue
  found="$found$v"$'\n'
done
kver=$(printf '%s' "$found" | sort -V | tail -n 1)
if [ -z "$kver" ]; then
  echo "find-kernel: no /boot/vmlinuz-* with its modules (apt-get install linux-image-amd64)" >&2
  exit 77
fi
case "$what" in
  version) echo "$kver" ;;
  image) echo "/boot/vmlinuz-$kver" ;;
  *) echo "find-kernel: usage: find-kernel.sh version|image" >&2; exit 2 ;;
esac
