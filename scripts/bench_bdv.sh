#!/usr/bin/env bash
# BigDataViewer HDF5: MB/s writing a 512^3 uint16 volume with its pyramid and reading it back chunk by chunk (64^3, 32^3 chunks).
# Reads are from the page cache; as root with VOLPAINT_BENCH_DROP_CACHES=1 the caches are dropped
# first too (the whole machine's), for reads from the disk.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$(mktemp -d -p "${TMPDIR:-/tmp}" volpaint-bdv-bench.XXXXXX)
trap 'rm -rf "$dir"' EXIT
bench=build/bin/volpaint-bench-bdv
for chunk in 64 32; do
  xml="$dir/bench_$chunk.xml"
  "$bench" write "$xml" 512 "$chunk"
  "$bench" read "$xml" 512_cached
  if [ "${VOLPAINT_BENCH_DROP_CACHES:-0}" = 1 ] && [ -w /proc/sys/vm/drop_caches ]; then
    sync && echo 1 >/proc/sys/vm/drop_caches
    "$bench" read "$xml" 512_disk
  fi
  rm -f "$xml" "${xml%.xml}.h5"
done
