#!/bin/sh
# Two sare-studio builds' live view, measured in turn in one run, so the same machine state
# applies to both: bench-ui-side-by-side.sh OLD NEW [ROUNDS] [SECONDS] [--bench-ui-minimised]
# Example: the QCustomPlot view before issue 20 against the Qwt one after it,
#   git worktree add /tmp/old 2bbce65 && (cd /tmp/old && cmake --preset release && cmake --build --preset release)
#   benchmarks/bench-ui-side-by-side.sh /tmp/old/build/release/app/sare-studio build/release/app/sare-studio 3 10
# Each run gets a throw-away settings, data and audit-key home and the offscreen platform on a
# 1600x1000 screen (the benchmark's window is 1280x800).
set -eu
old=$1
new=$2
rounds=${3:-3}
secs=${4:-10}
extra=${5:-}
home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT
printf '{"screens": [{"name": "bench", "x": 0, "y": 0, "width": 1600, "height": 1000}]}\n' >"$home/screen.json"
for round in $(seq 1 "$rounds"); do
    for studio in "$old" "$new"; do
        run="$home/run-$round"
        rm -rf "$run" && mkdir -p "$run"
        XDG_CONFIG_HOME="$run/config" XDG_DATA_HOME="$run/data" SARE_AUDIT_KEY_DIR="$run/keys" \
            QT_QPA_PLATFORM="offscreen:configfile=$home/screen.json" \
            "$studio" --simulate --bench-ui "$secs" $extra 2>/dev/null |
            awk -v b="$studio" '/redraw rate/ {f = $3} /process CPU/ {p = $3; g = $10}
                /load average/ {l = $3} END {printf "%-48s %5s fps  process %5s %%  GUI thread %5s %%  load %s\n", b, f, p, g, l}'
    done
done
