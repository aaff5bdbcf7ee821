#!/usr/bin/env bash
# Renderer: ms per 512x512 frame (median of 20 after warm-up) on OSMesa/llvmpipe, live/baked/1-D TF.
# Prints figure render_{live,baked,tf1d}_{128,256}_512_ms and render_{live,baked,tf1d}_colin27_512_ms.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-bench-render >/dev/null
colin27=/usr/share/mricron/templates/ch2.nii.gz  # Debian package mricron-data (scripts/setup.sh)
echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores; LP_NUM_THREADS=${LP_NUM_THREADS:-default}"
json=$(mktemp)
trap 'rm -f "$json"' EXIT
./build/bin/volpaint-bench-render --colin27 "$colin27" --benchmark_format=json "$@" >"$json"
python3 - "$json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
for r in runs:
    if "median_ms" not in r:
        print(f"# {r['name']}: {r.get('error_message', 'no result')}")
        continue
    print(f"# {r['name']}: median {r['median_ms']:.1f} ms (min {r['min_ms']:.1f}, max {r['max_ms']:.1f}),"
          f" CPU {r['median_cpu_ms']:.1f} ms/frame over all threads, on {r.get('label', '?')}")
for r in runs:
    if "median_ms" in r:
        _, mode, volume, size = r["name"].split("/")[:4]
        print(f"figure render_{mode}_{volume}_{size}_ms {r['median_ms']:.1f} ms")
PY
