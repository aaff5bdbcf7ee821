#!/usr/bin/env bash
# CPU classification of a 256^3 volume: 11-8-1, 42-8-1 (RGB), 11-20-1 and the scalar reference (ms);
# one slice per axis as the trainer's live view classifies it (14-16-1, one thread).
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
        name = b["run_name"].split("/")
        if name[0] == "classify_slice_256_14x16":
            name[0] = f"classify_slice_256_14x16_axis{name[1]}"
        runs.setdefault(name[0], []).append(b["real_time"])
for name in ("classify_256_11x8", "classify_256_42x8", "classify_256_11x20", "classify_256_11x8_scalar",
             *(f"classify_slice_256_14x16_axis{a}" for a in range(3))):
    if name in runs:
        print(f"figure {name}_ms {statistics.median(runs[name]):.2f} ms")
PY
