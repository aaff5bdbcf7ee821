#!/usr/bin/env bash
# Renderer ms per frame on OSMesa/llvmpipe: the real Colin27 scenes first, then band-network cases.
# Real scenes: the networks the headless trainer trains from the bundled strokes (brain; brain +
# scalp), 512^2 unless named, idle and while training (a new weight version every frame, and a
# trainer training on this machine meanwhile). Figures: render_real_{brain,two}_ms (the live path
# auto picks), render_real_brain_training_ms, render_real_brain_1024_ms, per path
# render_real_{brain,two}_{shader,bake,frozen}[_training]_ms; the easy case, a hand-made band
# network: render_band_{live,baked,tf1d}_{128,256,colin27}_512_ms. The shader path of a 14-input,
# 16-hidden brain network: render_real_brain_14inputs_shader_ms. Large volumes: Colin27
# resampled (trilinear) to 512^3 with its brain strokes scaled, trained there, rendered by the
# renderer program itself: render_real_512cubed_ms (median of frames 1-8),
# render_real_512cubed_first_frame_s (after the volume arrived), render_real_512cubed_rss_mb;
# the same scene in bricks (--bricks on): large_512_frame_ms; both in one process, interleaved:
# large_512_interleaved_{whole,bricked}_{ms,cpu_ms}.
# Stroke to screen (tests/bench/stroke_to_screen_bench.cpp): stroke_to_screen_{ms,frames}.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-bench-render volpaint-bench-stroke-to-screen \
  volpaint-trainer volpaint-renderer >/dev/null
colin27=/usr/share/mricron/templates/ch2.nii.gz  # Debian package mricron-data (scripts/setup.sh)
out=build/bench-render
mkdir -p "$out"
echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores; LP_NUM_THREADS=${LP_NUM_THREADS:-default}"
# The real networks, trained here from the strokes scripts/run.sh paints (4 s per material, seed 1).
train() {  # $1: output weights, then the stroke files
  local weights=$1; shift
  local strokes=()
  for s in "$@"; do strokes+=(--strokes "$s"); done
  build/bin/volpaint-trainer --headless --volume "$colin27" "${strokes[@]}" --train-seconds 4 \
    --seed 1 --features "${FEATURES:-recommended}" ${HIDDEN:+--hidden "$HIDDEN"} \
    --export-weights "$weights" >"$weights.log" 2>&1 ||
    { cat "$weights.log"; exit 1; }
}
train "$out/brain.json" scripts/strokes/colin27_brain.json
train "$out/two.json" scripts/strokes/colin27_brain.json scripts/strokes/colin27_scalp.json
# A 14-input network (paper11 + position squared, 16 hidden), for the shader's
# cost of today's inputs: render_real_brain_14inputs_shader_ms beside render_real_brain_shader_ms.
FEATURES=paper,position2 HIDDEN=16 train "$out/brain14.json" scripts/strokes/colin27_brain.json
bench=(./build/bin/volpaint-bench-render --colin27 "$colin27" --real-brain "$out/brain.json"
       --real-two "$out/two.json" --benchmark_format=json)
"${bench[@]}" --benchmark_filter='-_training' "$@" >"$out/idle.json"
./build/bin/volpaint-bench-render --colin27 "$colin27" --real-brain "$out/brain14.json" \
  --benchmark_filter='^real/brain/shader/512/' --benchmark_format=json "$@" >"$out/idle14.json"
# While training: a headless trainer trains on the same 2 cores for the whole run.
build/bin/volpaint-trainer --headless --volume "$colin27" --strokes scripts/strokes/colin27_brain.json \
  --train-seconds 600 >/dev/null 2>&1 &
trainer=$!
trap 'kill $trainer 2>/dev/null || true' EXIT
sleep 2  # past loading: training has begun
"${bench[@]}" --benchmark_filter='_training' "$@" >"$out/training.json"
kill $trainer 2>/dev/null || true
# A stroke on the trainer to new pixels on the renderer, both on this machine.
build/bin/volpaint-bench-stroke-to-screen --volume "$colin27" --strokes scripts/strokes/colin27_brain.json
# 512^3: made once and kept in build/ (the resampling takes ~30 s, training there ~3 min).
big=$out/colin27_512.nii.gz
if [ ! -f "$big" ] || [ ! -f "$out/brain_512_strokes.json" ]; then
  /usr/bin/python3 scripts/volumes/resample.py "$colin27" 512 "$big" \
    scripts/strokes/colin27_brain.json "$out/brain_512_strokes.json"
fi
if [ ! -f "$out/brain_512.json" ]; then
  build/bin/volpaint-trainer --headless --volume "$big" --strokes "$out/brain_512_strokes.json" \
    --train-seconds 4 --seed 1 --export-weights "$out/brain_512.json" >"$out/brain_512.log" 2>&1 ||
    { cat "$out/brain_512.log"; exit 1; }
fi
/usr/bin/time -f 'max_rss_kb %M' build/bin/volpaint-renderer --offscreen --volume "$big" \
  --weights "$out/brain_512.json" --frames 9 --out "$out/real_512cubed" >"$out/512cubed.log" 2>&1 ||
  { cat "$out/512cubed.log"; exit 1; }
grep -E '^(live path|volpaint-renderer: texture)' "$out/512cubed.log" | sed 's/^/# 512^3: /' || true
# The same scene through the brick atlas and page table (--bricks on): large_512_frame_ms.
build/bin/volpaint-renderer --offscreen --volume "$big" --weights "$out/brain_512.json" \
  --bricks on --frames 9 --out "$out/large_512" >"$out/large_512.log" 2>&1 ||
  { cat "$out/large_512.log"; exit 1; }
python3 - "$out/large_512.log" <<'PY'
import re, statistics, sys
frames = [float(ms) for _, ms in re.findall(r"^frame (\d+) ([0-9.]+) ms", open(sys.argv[1]).read(), re.M)][1:]
print(f"# 512^3 bricked frames 1-8: {', '.join(f'{f:.0f}' for f in frames)} ms")
print(f"figure large_512_frame_ms {statistics.median(frames):.1f} ms")
PY
# Both again in one process, frames interleaved round by round (the same load on both), with CPU
# time: large_512_interleaved_{whole,bricked}_{ms,cpu_ms}.
./build/bin/volpaint-bench-render --large "$big" --large-weights "$out/brain_512.json" \
  --benchmark_filter='^large/' --benchmark_format=json "$@" >"$out/large.json"
python3 - "$out/large.json" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1]))["benchmarks"]:
    if "whole_ms" not in r:
        print(f"# {r['name']}: {r.get('error_message', 'no result')}")
        continue
    print(f"# {r['name']}: {r.get('label', '?')}")
    for path in ("whole", "bricked"):
        print(f"figure large_512_interleaved_{path}_ms {r[path + '_ms']:.1f} ms")
        print(f"figure large_512_interleaved_{path}_cpu_ms {r[path + '_cpu_ms']:.1f} ms")
PY
python3 - "$out/512cubed.log" <<'PY'
import re, statistics, sys
log = open(sys.argv[1]).read()
frames = [float(ms) for _, ms in re.findall(r"^frame (\d+) ([0-9.]+) ms", log, re.M)][1:]
first = float(re.search(r"^first frame ([0-9.]+) s", log, re.M).group(1))
rss = int(re.search(r"max_rss_kb (\d+)", log).group(1))
print(f"# 512^3 frames 1-8: {', '.join(f'{f:.0f}' for f in frames)} ms")
print(f"figure render_real_512cubed_ms {statistics.median(frames):.1f} ms")
print(f"figure render_real_512cubed_first_frame_s {first:.2f} s")
print(f"figure render_real_512cubed_rss_mb {rss / 1024:.0f} MB")
PY
python3 - "$out/idle.json" "$out/training.json" <<'PY'
import json, sys
runs = [r for path in sys.argv[1:] for r in json.load(open(path))["benchmarks"]]
for r in runs:
    if "median_ms" not in r:
        print(f"# {r['name']}: {r.get('error_message', 'no result')}")
        continue
    cpu = f", CPU {r['median_cpu_ms']:.1f} ms/frame over all threads" if "median_cpu_ms" in r else ""
    print(f"# {r['name']}: median {r['median_ms']:.1f} ms (min {r['min_ms']:.1f}, max {r['max_ms']:.1f})"
          f"{cpu} on {r.get('label', '?')}")
def figure(name, r):
    print(f"figure {name} {r['median_ms']:.1f} ms")
for r in runs:
    if "median_ms" not in r:
        continue
    kind, scene, mode, size = r["name"].split("/")[:4]
    if kind == "real":
        path = "" if mode.startswith("auto") else "_" + mode.replace("_training", "")
        training = "_training" if mode.endswith("_training") else ""
        sized = "" if size == "512" else "_" + size
        figure(f"render_real_{scene}{path}{training}{sized}_ms", r)
    else:
        figure(f"render_band_{scene}_{mode}_{size}_ms", r)
PY
python3 - "$out/idle14.json" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1]))["benchmarks"]:
    if "median_ms" in r:
        print(f"figure render_real_brain_14inputs_shader_ms {r['median_ms']:.1f} ms")
PY
