#!/usr/bin/env bash
# sare db push throughput (docs/multisite.md, "Throughput"): a site database of N finished
# sessions (one virtual subject each, the paper's protocol: 5 EDF+ recordings per session) made
# by `sare trial run --simulate`, pushed by the real `sare db push` to a study on a private
# PostgreSQL 15 server started here (its own cluster in a temporary folder, Unix socket only, no
# TCP port; run as the postgres account when started as root) and to a study file; pushed again
# to show what an idempotent re-push costs. Prints sessions per second with their recordings.
#   benchmarks/push_throughput.sh [--sare build/release/app/sare] [--sessions 10] [--repeat 3]
set -euo pipefail
SARE=build/release/app/sare
SESSIONS=10
REPEAT=3
while [ $# -gt 0 ]; do
  case "$1" in
    --sare) SARE=$2; shift 2 ;;
    --sessions) SESSIONS=$2; shift 2 ;;
    --repeat) REPEAT=$2; shift 2 ;;
    *) echo "usage: $0 [--sare PATH] [--sessions N] [--repeat R]" >&2; exit 2 ;;
  esac
done
SARE=$(readlink -f "$SARE")
PGBIN=/usr/lib/postgresql/15/bin
[ -x "$PGBIN/initdb" ] || { echo "needs postgresql-15 (scripts/setup-debian.sh)" >&2; exit 1; }
WORK=$(mktemp -d /tmp/sare-push-bench-XXXXXX)
export SARE_AUDIT_KEY_DIR=$WORK/keys
AS=()
if [ "$(id -u)" -eq 0 ]; then chown postgres "$WORK"; AS=(runuser -u postgres --); fi
cleanup() { "${AS[@]}" "$PGBIN/pg_ctl" -D "$WORK/data" -m immediate stop >/dev/null 2>&1 || true; rm -rf "$WORK"; }
trap cleanup EXIT
"${AS[@]}" "$PGBIN/initdb" -D "$WORK/data" -U bench -A trust --no-sync -E UTF8 --locale=C >/dev/null
"${AS[@]}" "$PGBIN/pg_ctl" -D "$WORK/data" -l "$WORK/log" -w \
  -o "-c listen_addresses='' -c unix_socket_directories=$WORK" start >/dev/null
URL="postgresql://bench@/study?host=$WORK"

echo "making a site database of $SESSIONS sessions ..."
for i in $(seq 1 "$SESSIONS"); do
  "$SARE" trial run --simulate --subjects 1 --seed $((100 + i)) --db "$WORK/site.sqlite" --out "$WORK/out$i" >/dev/null 2>&1
done
echo "recordings: $(du -sc "$WORK"/out*/*.edf | tail -1 | cut -f1) KiB in $(ls "$WORK"/out*/*.edf | wc -l) files"

one() { # target, label
  python3 -c '
import json, sys
o = json.load(sys.stdin)
print("%-11s %3d sessions, %3d recordings (%.1f MB) in %.3f s: %.1f sessions/s, %.0f MB/s" % (
    sys.argv[1], o["sessions_pushed"], o["files_copied"], o["bytes_copied"] / 1e6, o["seconds"],
    o["sessions_pushed"] / o["seconds"], o["bytes_copied"] / 1e6 / o["seconds"]))' "$1"
}
for r in $(seq 1 "$REPEAT"); do
  rm -rf "$WORK/store" "$WORK/study.sqlite"* && mkdir "$WORK/store"
  "${AS[@]}" "$PGBIN/psql" -q -h "$WORK" -U bench -d postgres -c "DROP DATABASE IF EXISTS study" -c "CREATE DATABASE study" 2>/dev/null
  "$SARE" db study --db "$URL" --create bench --file-store "$WORK/store" >/dev/null
  "$SARE" db push --db "$WORK/site.sqlite" --to "$URL" --site bench --json 2>/dev/null | one "PostgreSQL"
  again=$("$SARE" db push --db "$WORK/site.sqlite" --to "$URL" --json 2>/dev/null)
  echo "  pushed again: $(echo "$again" | python3 -c 'import json,sys; o=json.load(sys.stdin); print("%d unchanged in %.3f s" % (o["sessions_unchanged"], o["seconds"]))')"
  rm -rf "$WORK/store" && mkdir "$WORK/store"
  "$SARE" db study --db "$WORK/study.sqlite" --create bench --file-store "$WORK/store" >/dev/null
  "$SARE" db push --db "$WORK/site.sqlite" --to "$WORK/study.sqlite" --site bench --json 2>/dev/null | one "study file"
done
