#!/usr/bin/env bash
# Builds the programs and their man pages, then the .deb (CPack) in build/package/; prints its path.
# Usage: scripts/package.sh [BUILD_DIR]   (default: build, configured by scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ -f "$build/CPackConfig.cmake" ] || cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=(volpaint-trainer volpaint-renderer volpaint-probe)
command -v help2man >/dev/null && targets+=(volpaint_man_pages)
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
command -v dpkg-deb >/dev/null || { echo "package.sh: dpkg-deb is missing (apt-get install dpkg-dev)" >&2; exit 1; }
# Only the install rules' files go in; the build tree's tests and benchmarks stay out.
(cd "$build" && cpack -G DEB --config CPackConfig.cmake >/dev/null)
deb=$(ls -t "$build"/package/volpaint_*.deb | head -1)
echo "$deb"
