#!/usr/bin/env bash
# Wire latency publish->poll (1 and 64 clients), WEIGHTS frame size, max clients, volume fetch MB/s,
# authenticated connect time while 4000 connections that never send HELLO are held.
# Usage: scripts/bench_protocol.sh [--publishes N] [--max-clients N] [--fetches N] [--unauth N]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-bench-protocol >/dev/null
exec build/bin/volpaint-bench-protocol "$@"
