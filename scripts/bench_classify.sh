#!/usr/bin/env bash
# CPU classification of a 256^3 volume: 11-8-1, 42-8-1 (RGB), 11-20-1 and the scalar reference (ms).
# Prints the median wall time of 5 repetitions of each (1 for the slow scalar reference), one run.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-bench-classify >/dev/null
json=$(mktemp)
trap 'rm -f "$json"' EXIT
./build/bin/volpaint-bench-classify --benchmark_repetitions=5 --benchmark_out="$json" \
  --benchmark_out_format=json "$@" >&2
python3 - "$json" <<'PY'
import json, statistics, sys
runs = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") == "iteration":
        runs.setdefault(b["run_name"].split("/")[0], []).append(b["real_time"])
for name in ("classify_256_11x8", "classify_256_42x8", "classify_256_11x20", "classify_256_11x8_scalar"):
    if name in runs:
        print(f"figure {name}_ms {statistics.median(runs[name]):.1f} ms")
PY
