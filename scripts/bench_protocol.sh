#!/usr/bin/env bash
# Wire latency publish->poll (1 and 64 clients), WEIGHTS frame size, max clients, volume fetch MB/s,
# bricks/s and MB/s, bytes of the coarsest level against the whole fetch, authenticated connect time
# while 4000 connections that never send HELLO are held.
# Usage: scripts/bench_protocol.sh [--publishes N] [--max-clients N] [--fetches N] [--unauth N]
#                                  [--bricks-only] [--colin FILE]
# DEFLATE's figures on a real scan use Colin27 from Debian's mricron-data; set COLIN_DIR to read it
# from elsewhere.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-bench-protocol >/dev/null
colin="${COLIN_DIR:-/usr/share/mricron/templates}/ch2.nii.gz"
extra=()
[ -f "$colin" ] && extra=(--colin "$colin")
exec build/bin/volpaint-bench-protocol "${extra[@]}" "$@"
