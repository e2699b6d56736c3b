#!/usr/bin/env bash
# Qwt for Qt 6, built once per machine (docs/building.md, "Qwt").
#
# Debian 12 ships Qwt only for Qt 5. Where the system has a Qt 6 Qwt (libqwt-qt6-dev on newer
# distributions) CMake uses that and this script does nothing. Otherwise it takes the upstream
# tarball of Debian's `qwt` source package from the unstable suite, checks its SHA-256 against
# the suite's signed Sources index, and builds a static library with this machine's qmake6 into
# a cache outside any build tree:
#
#   ${SARE_QWT_CACHE:-${XDG_CACHE_HOME:-~/.cache}/sare-studio}/qwt-VERSION-qtQTVERSION
#
# The machine's apt configuration is left alone: the index goes to a private lists folder
# through a private sources list. A second run finds the finished prefix and returns at once;
# two runs at the same time take turns on a lock. Prints the prefix on stdout.
set -euo pipefail

cache=${SARE_QWT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/sare-studio}
qmake=$(command -v qmake6 || true)
[ -n "$qmake" ] || qmake=/usr/lib/qt6/bin/qmake
[ -x "$qmake" ] || { echo "build-qwt: qmake6 not found (install qt6-base-dev-tools)" >&2; exit 1; }
qt_version=$("$qmake" -query QT_VERSION)

system_qwt() {
  local dir
  for dir in /usr/lib/*-linux-gnu /usr/lib64 /usr/lib; do
    [ -e "$dir/libqwt-qt6.so" ] && [ -e /usr/include/qwt/qwt_plot.h -o -e /usr/include/qwt-qt6/qwt_plot.h ] && return 0
  done
  return 1
}

finished_prefix() {
  local p
  for p in "$cache"/qwt-*-qt"$qt_version"; do
    [ -f "$p/.complete" ] && { echo "$p"; return 0; }
  done
  return 1
}

if system_qwt; then
  echo "build-qwt: the system's Qt 6 Qwt (libqwt-qt6) is used" >&2
  exit 0
fi
if p=$(finished_prefix); then
  echo "build-qwt: $p (cached)" >&2
  echo "$p"
  exit 0
fi

mkdir -p "$cache"
exec 9>"$cache/.qwt.lock"
flock 9
if p=$(finished_prefix); then # another run finished it while this one waited
  echo "$p"
  exit 0
fi

work=$(mktemp -d "$cache/.qwt-build.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/lists/partial" "$work/cache/archives/partial" "$work/dl"
echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian unstable main" \
  >"$work/sources.list"
apt_private=(-o "Dir::Etc::sourcelist=$work/sources.list" -o Dir::Etc::sourceparts=/nonexistent
  -o "Dir::State::Lists=$work/lists" -o "Dir::Cache=$work/cache" -o Debug::NoLocking=1)
# As root, apt would hand the download to its _apt user, who cannot enter the user's cache.
[ "$(id -u)" -ne 0 ] || apt_private+=(-o APT::Sandbox::User=root)

echo "build-qwt: reading Debian unstable's signed Sources index" >&2
apt-get "${apt_private[@]}" update -q >&2
# 'URL' FILE SIZE SHA256:HASH, as the signed index lists them; only the upstream tarball is used
# (the pool may already have dropped the .dsc and Debian tarball of the listed revision).
line=$(apt-get "${apt_private[@]}" source --print-uris qwt 2>/dev/null | grep -E "qwt_[0-9.]+\.orig\.tar\.[a-z0-9]+ " | head -n 1)
[ -n "$line" ] || { echo "build-qwt: Debian unstable lists no qwt upstream tarball" >&2; exit 1; }
file=$(echo "$line" | awk '{print $2}')
size=$(echo "$line" | awk '{print $3}')
sha=$(echo "$line" | awk '{print $4}' | sed 's/^SHA256://')
version=$(echo "$file" | sed -E 's/^qwt_([0-9.]+)\.orig.*/\1/')
[[ "$version" == 6.* ]] || { echo "build-qwt: unexpected Qwt version $version" >&2; exit 1; }
[ ${#sha} -eq 64 ] || { echo "build-qwt: no SHA-256 for $file in the index" >&2; exit 1; }

echo "build-qwt: fetching $file ($size bytes)" >&2
(cd "$work/dl" && apt-get "${apt_private[@]}" source --download-only qwt >&2 2>"$work/apt-source.log" || true)
[ -f "$work/dl/$file" ] || { cat "$work/apt-source.log" >&2; echo "build-qwt: $file could not be fetched" >&2; exit 1; }
echo "$sha  $work/dl/$file" | sha256sum --check --quiet - ||
  { echo "build-qwt: $file does not match the SHA-256 of Debian's signed index" >&2; exit 1; }

tar -xf "$work/dl/$file" -C "$work"
src=$(find "$work" -maxdepth 1 -type d -name "qwt-$version*" | head -n 1)
prefix="$cache/qwt-$version-qt$qt_version"
# Static, widgets and plot only: no DLL, SVG, OpenGL, polar, designer plugin, examples or tests.
sed -i -E \
  -e "s|^( *QWT_INSTALL_PREFIX *=).*|\1 $work/prefix|" \
  -e 's/^(QWT_CONFIG *\+= *(QwtDll|QwtSvg|QwtOpenGL|QwtPolar|QwtDesigner|QwtExamples|QwtPlayground|QwtTests))/#\1/' \
  "$src/qwtconfig.pri"
echo "build-qwt: building Qwt $version for Qt $qt_version (static, about 5 minutes on 2 cores)" >&2
start=$SECONDS
(cd "$src" && "$qmake" qwt.pro >&2 && make -s -j"$(nproc)" >&2 && make -s install >&2)
rm -rf "$work/prefix/doc" # 37 MB of HTML and man pages nothing here reads
cp "$src/COPYING" "$work/prefix/COPYING"
echo "$version $sha" >"$work/prefix/.complete"
rm -rf "$prefix"
mv "$work/prefix" "$prefix"
echo "build-qwt: $prefix in $((SECONDS - start)) s" >&2
echo "$prefix"
