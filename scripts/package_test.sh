#!/usr/bin/env bash
# The install rules and the .deb: `cmake --install` into a temporary prefix, then the installed
# volpaint-trainer answers --help and --version (the project version and git revision) from there,
# the strokes, docs, .desktop file, icon and (with help2man) man pages are in place; where
# dpkg-deb exists, scripts/package.sh builds the .deb and `dpkg-deb -c` lists the three programs.
# Prints PASS, or FAIL with the reason.
set -uo pipefail
cd "$(dirname "$0")/.."
name=package
fail() { echo "FAIL $name: $*"; exit 1; }
[ -f build/CMakeCache.txt ] || fail "no build/ (run scripts/setup.sh first)"
targets=(volpaint-trainer volpaint-renderer volpaint-probe)
command -v help2man >/dev/null && targets+=(volpaint_man_pages)
cmake --build build --target "${targets[@]}" >/dev/null || fail "building ${targets[*]} failed"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install build --prefix "$tmp" >"$tmp.log" 2>&1 || { cat "$tmp.log"; rm -f "$tmp.log"; fail "cmake --install failed"; }
rm -f "$tmp.log"
"$tmp/bin/volpaint-trainer" --help >"$tmp/help.txt" || fail "installed volpaint-trainer --help exited non-zero"
grep -q -- "--export-probability" "$tmp/help.txt" || fail "installed --help does not list --export-probability"
version=$("$tmp/bin/volpaint-trainer" --version) || fail "installed volpaint-trainer --version exited non-zero"
project=$(sed -n 's/^project(volpaint VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
[[ "$version" == "volpaint-trainer $project (git "* ]] || fail "--version printed '$version', expected 'volpaint-trainer $project (git ...)'"
for p in volpaint-renderer volpaint-probe; do
  "$tmp/bin/$p" --version | grep -q "^$p $project" || fail "installed $p --version is wrong"
done
for f in share/volpaint/strokes/colin27_brain.json share/doc/volpaint/README.md \
         share/doc/volpaint/LICENSE share/applications/volpaint-trainer.desktop \
         share/icons/hicolor/scalable/apps/volpaint-trainer.svg share/mime/packages/volpaint.xml; do
  [ -s "$tmp/$f" ] || fail "$f is not installed"
done
grep -q "^Exec=volpaint-trainer %f$" "$tmp/share/applications/volpaint-trainer.desktop" ||
  fail "the .desktop file does not pass the opened file (%f)"
if command -v help2man >/dev/null; then
  for p in volpaint-trainer volpaint-renderer volpaint-probe; do
    grep -q "^\.TH" "$tmp/share/man/man1/$p.1" 2>/dev/null || fail "man page $p.1 missing or empty"
  done
  grep -q "^\.SH EXAMPLES" "$tmp/share/man/man1/volpaint-trainer.1" || fail "volpaint-trainer.1 has no EXAMPLES"
fi
if ! command -v dpkg-deb >/dev/null; then
  echo "PASS $name (installed to a temporary prefix; no dpkg-deb, so no .deb)"; exit 0
fi
deb=$(bash scripts/package.sh 2>"$tmp/package.err" | tail -1) || { cat "$tmp/package.err"; fail "scripts/package.sh failed"; }
listing=$(dpkg-deb -c "$deb") || fail "dpkg-deb -c $deb failed"
for p in volpaint-trainer volpaint-renderer volpaint-probe; do
  grep -q "\./usr/bin/$p\$" <<<"$listing" || fail "$deb does not hold usr/bin/$p"
done
depends=$(dpkg-deb -f "$deb" Depends)
grep -q libglfw3 <<<"$depends" || fail "$deb Depends lacks libglfw3: $depends"
echo "PASS $name (installed to a temporary prefix; $(basename "$deb") holds the 3 programs)"
