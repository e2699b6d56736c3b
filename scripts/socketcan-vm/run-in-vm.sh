#!/usr/bin/env bash
# Runs a program on a real Linux CAN stack: boots Debian's kernel under QEMU (TCG, no KVM
# needed) with vcan0 up, runs PROGRAM as root inside a chroot of this machine's root (read-only)
# and exits with its status, the guest's console on stdout (docs/hardware.md, "The hardware
# path on a real kernel").
#
#   run-in-vm.sh [--timeout S] [--env NAME=VALUE]... [--keep DIR] PROGRAM [ARG]...
#
# PROGRAM and its arguments are host paths; the guest sees the host's files except under /tmp,
# /run and /dev/shm (tmpfs in the guest). $SARE_VM_OUT in the guest is a writable directory
# whose contents (and the core of any program that crashed) end up in --keep DIR on the host.
# Exit codes: PROGRAM's, 77 when QEMU, the kernel or busybox is missing (CTest's skip), 124
# when the VM did not stop within the timeout (default 300 s), 125 when the VM stopped without
# a status, 130 when stopped by a signal.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
timeout_s=300
keep=""
envs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --timeout) timeout_s=$2; shift 2 ;;
    --env) envs+=("$2"); shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    --) shift; break ;;
    -*) echo "run-in-vm: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "usage: run-in-vm.sh [--timeout S] [--env NAME=VALUE]... [--keep DIR] PROGRAM [ARG]..." >&2; exit 2; }

# SARE_VM_QEMU: another QEMU binary (or a missing one, to see the skip).
qemu=${SARE_VM_QEMU:-$(command -v qemu-system-x86_64 || true)}
if [ -z "$qemu" ] || [ ! -x "$qemu" ]; then
  echo "run-in-vm: SKIP: no qemu-system-x86_64 (apt-get install qemu-system-x86)" >&2
  exit 77
fi
kver=$("$here/find-kernel.sh" version) || { echo "run-in-vm: SKIP: no bootable kernel" >&2; exit 77; }

program=$(realpath "$1")
shift
[ -x "$program" ] || { echo "run-in-vm: $program is not executable" >&2; exit 2; }
# The guest has its own /tmp, /run and /dev/shm (tmpfs over the read-only root), so a program
# (or build tree) there is not what it would run.
case "$program" in
  /tmp/* | /run/* | /dev/shm/*)
    echo "run-in-vm: $program is under /tmp, /run or /dev/shm, which the guest does not share; build elsewhere" >&2
    exit 2 ;;
esac

# One directory per run, shared with the guest as the "job" 9p export: parallel runs (ctest -j)
# each have their own initramfs, job, status and output, and nothing is left behind.
job=$(mktemp -d "${TMPDIR:-/tmp}/sare-vm.XXXXXX")
trap 'rm -rf "$job"' EXIT
mkdir "$job/out"
"$here/build-initramfs.sh" "$job/initramfs.cpio.gz" "$kver"

# The job: what the guest's /init runs in the chroot. Arguments are quoted with %q so that any
# path survives; the environment is the guest's own (a clean one: HOME and XDG_RUNTIME_DIR on
# tmpfs, since the root is read-only), plus --env.
{
  echo "set -e"
  printf 'export PATH=%q\n' "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"
  echo "export HOME=/tmp/home XDG_RUNTIME_DIR=/run/user/0 TMPDIR=/tmp LANG=C.UTF-8"
  printf 'export SARE_VM_OUT=%q\n' "$job/out"
  for e in "${envs[@]}"; do printf 'export %q\n' "$e"; done
  echo 'mkdir -p "$HOME" "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"'
  # A crash in the guest leaves its core beside the output (gdb PROGRAM CORE on the host).
  echo 'ulimit -c unlimited; echo "$SARE_VM_OUT/core.%e.%p" >/proc/sys/kernel/core_pattern || true'
  printf 'cd %q 2>/dev/null || cd /\n' "$PWD"
  echo "set +e"
  printf '%q' "$program"
  for a in "$@"; do printf ' %q' "$a"; done
  echo
} >"$job/run.sh"
printf '%s' "$job" >"$job/hostpath"

# TCG: no KVM here (and none needed). -nodefaults: no NIC, VGA, floppy or CD, so the guest has
# no network and nothing but the two 9p shares; -no-reboot with panic=-1 turns a kernel panic
# into QEMU exiting. Serial console on stdio (stdin closed: nobody types into CI).
# multidevs=remap: the host's root spans several filesystems, whose inode numbers would clash.
# quiet loglevel=3: kernel chatter would interleave with the job's output. mitigations=off:
# under TCG, speculation workarounds only cost time.
# The CPU model has SSE4.2 but no AVX: QEMU 7.2's TCG (the first with AVX2) faults on the
# masked-off lanes of vpmaskmovd, which real CPUs never touch, and Qt's AVX2 raster code relies
# on that (sare-studio died in QRasterPaintEngine::drawImage in about one run in ten).
cpus=${SARE_VM_CPUS:-2}
cpu_model=${SARE_VM_CPU:-Nehalem}
start=$SECONDS
timeout --kill-after=10 "$timeout_s" "$qemu" \
  -accel tcg,thread=multi -cpu "$cpu_model" -smp "$cpus" -m "${SARE_VM_MEMORY_MB:-1024}" \
  -nodefaults -no-user-config -display none -monitor none -serial stdio -no-reboot \
  -kernel "/boot/vmlinuz-$kver" -initrd "$job/initramfs.cpio.gz" \
  -append "console=ttyS0 quiet loglevel=3 panic=-1 mitigations=off" \
  -virtfs "local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap" \
  -virtfs "local,path=$job,mount_tag=job,security_model=none,multidevs=remap" \
  </dev/null &
vm=$!
# Stopped from outside (ctest's own timeout, Ctrl-C): stop the VM too, not leave it running.
# timeout(1) passes the signal on to QEMU.
stopped=""
trap 'stopped=1; kill -TERM "$vm" 2>/dev/null' INT TERM HUP
set +e
wait "$vm"
rc=$?
while [ -n "$stopped" ] && kill -0 "$vm" 2>/dev/null; do
  wait "$vm"
done
set -e
echo "run-in-vm: VM ran $((SECONDS - start)) s (kernel $kver, $cpus CPUs, TCG)" >&2
if [ -n "$stopped" ]; then
  echo "run-in-vm: stopped from outside" >&2
  exit 130
fi

# --keep: DIR becomes this run's output; an older one is removed only when it was ours.
if [ -n "$keep" ]; then
  if [ -e "$keep" ]; then
    [ -f "$keep/.sare-vm-out" ] || { echo "run-in-vm: --keep $keep exists and is not a run's output; left alone" >&2; exit 2; }
    rm -rf "$keep"
  fi
  mkdir -p "$keep"
  cp -a "$job/out/." "$keep/"
  touch "$keep/.sare-vm-out"
fi
if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
  echo "run-in-vm: the VM did not stop within $timeout_s s; killed" >&2
  exit 124
fi
if [ ! -s "$job/status" ]; then
  echo "run-in-vm: the VM stopped (QEMU status $rc) without the job's status" >&2
  exit 125
fi
exit "$(cat "$job/status")"
