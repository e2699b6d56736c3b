#!/bin/sh
# /init of the SocketCAN test VM (busybox sh, PID 1). Brings up what a CAN test needs on a real
# kernel, runs the job the host left in the "job" 9p share inside a chroot of the host's root,
# writes its exit status beside it and powers off. Anything unexpected powers off too: the host
# reads a missing status file as a failure, so PID 1 must never wait for a login.
export PATH=/bin

fail() {
  echo "vm-init: $*"
  poweroff -f
}

mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev

# insmod in the order build-initramfs.sh worked out (each after what it depends on).
while read -r m; do
  insmod "/lib/modules/$m.ko" || fail "cannot load module $m"
done </lib/modules/order

# The host's root, read-only: the binaries, libraries, Qt plugins and fonts under test are the
# host's own files, so nothing is copied. cache=loose lets the guest keep pages of files it
# mmaps (executables, libraries) instead of asking the host on every fault; it is safe because
# nothing changes them while the VM runs. msize: large 9p messages, far fewer round trips.
opts=trans=virtio,version=9p2000.L,msize=512000
mount -t 9p -o "$opts,ro,cache=loose" hostroot /newroot || fail "cannot mount the host's root"
# The job directory, writable and uncached so that what the guest writes is on the host when
# the VM stops.
mount -t 9p -o "$opts" job /job || fail "cannot mount the job directory"
[ -r /job/hostpath ] && [ -r /job/run.sh ] || fail "no job in the job directory"
hostpath=$(cat /job/hostpath)

# The interface under test, as on a workstation (packaging/README-CAN.md): vcan0, up.
ip link set lo up
ip link add dev vcan0 type vcan || fail "cannot create vcan0"
ip link set vcan0 up || fail "cannot bring vcan0 up"

# The chroot gets the kernel's own /proc, /sys and /dev (the host's are not in the 9p export),
# and tmpfs where programs write (/tmp, /run, /dev/shm), since the root is read-only. The job
# directory appears at its host path too, so paths the host handed over work unchanged.
r=/newroot
mount -t proc proc $r/proc
mount -t sysfs sysfs $r/sys
mount -t devtmpfs devtmpfs $r/dev
mkdir -p $r/dev/pts $r/dev/shm
mount -t devpts devpts $r/dev/pts
mount -t tmpfs -o mode=1777 tmpfs $r/dev/shm
mount -t tmpfs -o mode=1777 tmpfs $r/tmp
mount -t tmpfs -o mode=755 tmpfs $r/run
mkdir -p "$r$hostpath" 2>/dev/null
mount -o bind /job "$r$hostpath" || fail "cannot show the job directory at $hostpath"

# Plain newlines on the console (the tty would add a carriage return to each), so the host
# prints the job's output as the job wrote it.
stty -F /dev/console -onlcr 2>/dev/null
echo "vm-init: kernel $(uname -r) up $(cut -d' ' -f1 /proc/uptime) s; running the job"
# The job's output is the VM's console, which the host prints.
chroot $r /bin/sh "$hostpath/run.sh" </dev/console >/dev/console 2>&1
status=$?
echo "$status" >/job/status
echo "vm-init: job exited with status $status after $(cut -d' ' -f1 /proc/uptime) s"

sync
umount "$r$hostpath" 2>/dev/null
umount /job 2>/dev/null
poweroff -f
