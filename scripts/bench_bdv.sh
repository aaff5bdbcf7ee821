#!/usr/bin/env bash
# BigDataViewer HDF5: MB/s writing a 512^3 uint16 volume with its pyramid, and reading it back chunk by chunk (64^3 and 32^3 chunks).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$(mktemp -d -p "${TMPDIR:-/tmp}" volpaint-bdv-bench.XXXXXX)
trap 'rm -rf "$dir"' EXIT
build/bin/volpaint-bench-bdv "$dir" 512 64 32
