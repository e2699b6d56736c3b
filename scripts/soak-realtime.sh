#!/bin/sh
# Soak test of the real-time simulated suit on a busy machine (issue 7, "Timing that tells the
# host's stall from the sensor's silence"; docs/architecture.md, *Time*): while two CPU-bound
# processes load the cores, run `sare simulate --realtime --scenario loaded-assisted` for SECONDS
# and report what a healthy run must show — no latched fault (any fault here is spurious: nothing
# is injected) and no rejected frame.
#
#   scripts/soak-realtime.sh [SECONDS] [BUILD_DIR] [LOADS]   default: 600 s, build/release, 2
#
# LOADS busy loops instead of 2 make a 2-core machine as contended as a busier CI host (8 gave
# this machine the host stalls a CI run showed with 2).
#
# Exit 0 on PASS, 1 on FAIL, 2 on a usage or setup error.
set -eu

seconds=${1:-600}
build=${2:-build/release}
loads=${3:-2}

case $seconds$loads in
'' | *[!0-9]*)
    echo "usage: $0 [SECONDS] [BUILD_DIR] [LOADS]  (whole numbers, SECONDS > 0)" >&2
    exit 2
    ;;
esac
if [ "$seconds" -le 0 ]; then
    echo "usage: $0 [SECONDS] [BUILD_DIR] [LOADS]  (whole numbers, SECONDS > 0)" >&2
    exit 2
fi
sare=$build/app/sare
if [ ! -x "$sare" ]; then
    echo "$0: $sare not found: build the 'sare' target first" >&2
    exit 2
fi
if ! command -v python3 >/dev/null 2>&1; then
    echo "$0: python3 is needed to read the run's JSON" >&2
    exit 2
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/sare-soak.XXXXXX")
load_pids=""
cleanup() {
    for pid in $load_pids; do
        kill "$pid" 2>/dev/null || true
    done
    for pid in $load_pids; do
        wait "$pid" 2>/dev/null || true
    done
    rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# The load: busy loops, by default one per core of the 2-core machines the issue was seen on.
i=0
while [ "$i" -lt "$loads" ]; do
    sh -c 'while :; do :; done' &
    load_pids="$load_pids $!"
    i=$((i + 1))
done

echo "soak: sare simulate --realtime --scenario loaded-assisted --duration $seconds" \
    "with $loads CPU-bound load processes ($(nproc 2>/dev/null || echo '?') cores)"
status=0
"$sare" simulate --realtime --scenario loaded-assisted --duration "$seconds" \
    --out "$work/soak.edf" --json >"$work/run.json" 2>"$work/run.err" || status=$?

if [ -s "$work/run.err" ]; then
    echo "sare stderr:"
    sed 's/^/  /' "$work/run.err"
fi
if [ "$status" -ne 0 ]; then
    echo "sare simulate exited $status"
    echo "FAIL"
    exit 1
fi

python3 - "$work/run.json" <<'EOF'
import json
import sys

with open(sys.argv[1]) as f:
    run = json.load(f)
frames = run.get("frames", {})
latency = run.get("reaction_latency_ms", {})
faults = run.get("faults", [])

print(f"duration:          {run.get('duration_s')} s simulated, {run.get('wall_s', 0):.1f} s wall"
      f" (speedup {run.get('speedup', 0):.4f})")
print(f"lifts:             {run.get('lifts')}")
print(f"faults:            {len(faults)} (latched_faults {run.get('latched_faults')})")
for fault in faults:
    print(f"  - {fault.get('name')}: value {fault.get('value')} limit {fault.get('limit')}"
          f" at {fault.get('detected_at_s')} s — {fault.get('description')}")
print(f"host_stalls:       {run.get('host_stalls')}")
print(f"frames:            sent {frames.get('sent')} received {frames.get('received')}"
      f" rejected {frames.get('rejected')} counter_gaps {frames.get('counter_gaps')}"
      f" lost {frames.get('lost')}")
print(f"reaction latency:  p50 {latency.get('p50')} ms  p99 {latency.get('p99')} ms"
      f"  max {latency.get('max')} ms  (n={latency.get('count')})")
print(f"final state:       {run.get('final', {}).get('controller_state')}")

reasons = []
if faults:
    reasons.append(f"{len(faults)} spurious fault(s)")
if run.get("latched_faults") != len(faults):
    reasons.append(f"latched_faults {run.get('latched_faults')} disagrees with faults[] ({len(faults)})")
if frames.get("rejected", -1) != 0:
    reasons.append(f"{frames.get('rejected')} rejected frame(s)")
if reasons:
    print("FAIL: " + ", ".join(reasons))
    sys.exit(1)
print("PASS")
EOF
