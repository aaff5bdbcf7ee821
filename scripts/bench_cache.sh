#!/usr/bin/env bash
# Volumes read in pieces: a 512^3 uint16 file read brick by brick mapped and with pread (MiB/s,
# from disk and from the page cache); xy, xz, yz slices through the brick cache cold and warm.
set -euo pipefail
cd "$(dirname "$0")/.."
exec build/bin/volpaint-bench-brick-cache "${1:-5}"
