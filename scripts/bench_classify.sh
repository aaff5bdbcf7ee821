#!/usr/bin/env bash
# CPU classification of a 256^3 volume: 11-8-1, 32-8-1 beside its floor, 42-8-1 (RGB), 11-20-1, scalar reference (ms);
# one slice per axis as the trainer's live view classifies it (14-16-1, one thread).
# Prints the median wall time of 5 repetitions of each (1 for the slow scalar reference), one run.
# The floor of 32-8-1 is its multiply-adds (inputs that are not a function of position alone times
# hidden units, plus hidden units, per voxel) at the FMA peak measured in the same run (512-bit
# FMA chains on every core).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-bench-classify >/dev/null
json=$(mktemp)
trap 'rm -f "$json"' EXIT
./build/bin/volpaint-bench-classify --benchmark_repetitions=5 --benchmark_out="$json" \
  --benchmark_out_format=json "$@" >&2
python3 - "$json" <<'PY'
import json, statistics, sys
runs, cpu, multiply_adds = {}, {}, {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") == "iteration":
        name = b["run_name"].split("/")
        if name[0] == "classify_slice_256_14x16":
            name[0] = f"classify_slice_256_14x16_axis{name[1]}"
        runs.setdefault(name[0], []).append(b["real_time"])
        cpu.setdefault(name[0], []).append(b["cpu_time"])
        if "multiply_adds" in b:
            multiply_adds[name[0]] = b["multiply_adds"]
for name in ("classify_256_11x8", "classify_256_32x8", "classify_256_42x8", "classify_256_11x20",
             "classify_256_11x8_scalar", *(f"classify_slice_256_14x16_axis{a}" for a in range(3))):
    if name in runs:
        print(f"figure {name}_ms {statistics.median(runs[name]):.2f} ms")
if "fma_peak" in runs:
    # the fastest repetition: the peak is what the cores reach when nothing else runs on them
    fma_per_ms = multiply_adds["fma_peak"] / min(runs["fma_peak"])
    print(f"figure fma_peak_gflops {2 * fma_per_ms / 1e6:.1f} GFLOP/s")
    if "classify_256_32x8" in runs:
        floor = multiply_adds["classify_256_32x8"] / fma_per_ms
        ratio = statistics.median(runs["classify_256_32x8"]) / floor
        print(f"figure classify_256_32x8_floor_ms {floor:.2f} ms")
        print(f"figure classify_256_32x8_floor_ratio {ratio:.2f} x")
        # The same from the calling thread's CPU time in both (each thread does an equal share):
        # on a machine other programs keep busy, wall times measure them too.
        cpu_ratio = statistics.median(cpu["classify_256_32x8"]) / min(cpu["fma_peak"])
        cpu_ratio /= multiply_adds["classify_256_32x8"] / multiply_adds["fma_peak"]
        print(f"figure classify_256_32x8_floor_ratio_cpu {cpu_ratio:.2f} x")
PY
