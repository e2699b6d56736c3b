#!/usr/bin/env bash
# Installed-package test: build the .deb with CPack, lint it, unpack it into a
# temporary root and run the programs from there, as an operator's machine would.
#
#   scripts/ci-package-test.sh [BUILD_DIR]      (default: build/release)
#
# BUILD_DIR must already be configured and built (cmake --build --preset release).
# Needs lintian, dpkg-deb, desktop-file-validate and appstreamcli
# (scripts/setup-debian.sh installs them). Exit 0 when every check passes, 1 otherwise.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 1

build_dir="${1:-build/release}"
start=$(date +%s)
results=()
failed=0

pass() { results+=("PASS  $1"); echo "ci-package-test: PASS  $1"; }
fail() { results+=("FAIL  $1"); echo "ci-package-test: FAIL  $1" >&2; failed=1; }
# check NAME COMMAND...: run COMMAND, record NAME as passed or failed.
check() {
  local name="$1"
  shift
  if "$@"; then pass "$name"; else fail "$name"; fi
}
summary() {
  echo
  echo "ci-package-test: summary ($(($(date +%s) - start)) s)"
  printf '  %s\n' "${results[@]}"
  if [ "$failed" -eq 0 ]; then echo "ci-package-test: PASS"; else echo "ci-package-test: FAIL"; fi
}

if [ ! -f "$build_dir/CPackConfig.cmake" ]; then
  echo "ci-package-test: $build_dir is not a configured build directory (cmake --preset release)" >&2
  exit 1
fi
for tool in cpack lintian dpkg-deb desktop-file-validate appstreamcli; do
  command -v "$tool" >/dev/null 2>&1 || { echo "ci-package-test: $tool not found (scripts/setup-debian.sh)" >&2; exit 1; }
done

work=$(mktemp -d "${TMPDIR:-/tmp}/sare-package-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
root="$work/root"
mkdir -p "$root" "$work/runtime" "$work/config"
chmod 700 "$work/runtime"

# 1. Build the package. CPack leaves the .deb in the build directory; remove old
# ones first so the one tested is the one just built.
rm -f "$build_dir"/sare-studio_*.deb
if (cd "$build_dir" && cpack -G DEB >"$work/cpack.log" 2>&1); then
  pass "cpack builds the package"
else
  cat "$work/cpack.log" >&2
  fail "cpack builds the package"
  summary
  exit 1
fi
deb=$(ls "$build_dir"/sare-studio_*.deb 2>/dev/null | head -n 1)
if [ -z "$deb" ]; then
  fail "cpack wrote sare-studio_*.deb"
  summary
  exit 1
fi
echo "ci-package-test: $deb, $(stat -c %s "$deb") bytes"

# 2. Lint it: any error or warning fails (informational tags are shown, not fatal).
lintian --info --fail-on error,warning "$deb" 2>&1 | grep -v '^running with root privileges' | tee "$work/lintian.log"
lintian_rc=${PIPESTATUS[0]}
if [ "$lintian_rc" -eq 0 ] && ! grep -q '^[EW]: ' "$work/lintian.log"; then
  pass "lintian: no errors, no warnings"
else
  fail "lintian: no errors, no warnings"
fi
check "Depends names the Qt SQLite driver" \
  bash -c 'dpkg-deb -f "$1" Depends | grep -q "libqt6sql6-sqlite"' _ "$deb"

# 3. Unpack into a temporary root.
check "dpkg-deb -x unpacks the package" dpkg-deb -x "$deb" "$root"
for f in usr/bin/sare usr/bin/sare-studio usr/share/doc/sare-studio/copyright \
         usr/share/doc/sare-studio/changelog.gz usr/share/man/man1/sare.1.gz \
         usr/share/man/man1/sare-studio.1.gz usr/share/icons/hicolor/scalable/apps/sare-studio.svg \
         usr/share/icons/hicolor/256x256/apps/sare-studio.png \
         usr/lib/systemd/network/80-sare-can0.network; do
  check "ships /$f" test -s "$root/$f"
done
check "desktop entry passes desktop-file-validate" \
  desktop-file-validate "$root/usr/share/applications/sare-studio.desktop"
check "metainfo passes appstreamcli validate" \
  appstreamcli validate --no-net "$root/usr/share/metainfo/org.sare.Studio.metainfo.xml"
check "man pages render without warnings" \
  bash -c 'for m in "$1"/usr/share/man/man1/*.1.gz; do
             out=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l "$m" 2>&1 >/dev/null) || exit 1
             [ -z "$out" ] || { echo "$out" >&2; exit 1; }
           done' _ "$root"

# 4. Run the unpacked programs, not the ones in the build tree.
export XDG_RUNTIME_DIR="$work/runtime" XDG_CONFIG_HOME="$work/config"
version=$(dpkg-deb -f "$deb" Version)
out=$(timeout 30 "$root/usr/bin/sare" --version 2>&1)
echo "$out"
case "$out" in
  "sare $version (commit "*")"*) pass "sare --version says 'sare $version (commit ...)'" ;;
  *) fail "sare --version says 'sare $version (commit ...)'" ;;
esac
if timeout 30 "$root/usr/bin/sare" model msam --elongation-mm 60 --json >"$work/msam.json" 2>"$work/msam.err" &&
   python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); sys.exit(0 if d else 1)' "$work/msam.json"; then
  cat "$work/msam.json"
  pass "sare model msam --elongation-mm 60 --json prints a JSON object"
else
  cat "$work/msam.json" "$work/msam.err" >&2
  fail "sare model msam --elongation-mm 60 --json prints a JSON object"
fi
out=$(QT_QPA_PLATFORM=offscreen timeout 30 "$root/usr/bin/sare-studio" --version 2>/dev/null)
echo "$out"
check "sare-studio --version says 'sare-studio $version (commit ...)'" \
  test "${out%% (commit *}" = "sare-studio $version"
# The desktop entry's command line, run from the unpacked root: the program must accept
# its options (it starts, then quits after half a second).
exec_line=$(sed -n 's/^Exec=//p' "$root/usr/share/applications/sare-studio.desktop" | head -n 1)
read -r -a exec_argv <<<"$exec_line"
if [ "${exec_argv[0]:-}" = "sare-studio" ] &&
   QT_QPA_PLATFORM=offscreen timeout 30 "$root/usr/bin/sare-studio" "${exec_argv[@]:1}" --quit-after 500 \
     >"$work/exec.log" 2>&1; then
  pass "the desktop entry's command starts: $exec_line"
else
  cat "$work/exec.log" >&2
  fail "the desktop entry's command starts: $exec_line"
fi
shot="$work/sare-studio.png"
QT_QPA_PLATFORM=offscreen timeout 60 "$root/usr/bin/sare-studio" --simulate --screenshot "$shot" \
  --quit-after 3000 >"$work/studio.log" 2>&1
studio_rc=$?
if [ "$studio_rc" -eq 0 ] && [ -s "$shot" ] && [ "$(head -c 8 "$shot" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
  pass "sare-studio --simulate --screenshot writes a PNG ($(stat -c %s "$shot") bytes)"
else
  cat "$work/studio.log" >&2
  fail "sare-studio --simulate --screenshot writes a PNG (exit $studio_rc)"
fi

summary
exit "$failed"
