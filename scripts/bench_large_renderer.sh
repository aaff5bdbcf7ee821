#!/usr/bin/env bash
# The renderer on volumes too big to hold, streamed brick by brick over loopback (OSMesa, 512^2).
# The trainer (headless, training 4 s on the brain strokes scaled to the volume, then serving)
# serves colin27_N.xml of `scripts/bench.sh large`'s cache brick by brick: 2048^3 read in pieces
# (its BigDataViewer pyramid), 1024^3 held whole under the default budget (2 GiB) with a pyramid
# made in memory. volpaint-renderer --connect draws it
# headless. Figures per N in 1024 2048:
# large_N_renderer_rss_mb (peak, GNU time, over both runs), large_N_first_frame_s (from
# connecting the brick connection to the end of the first frame), large_N_bytes_before_first_frame_mb
# (brick payloads before the first scene), large_N_frame_ms_moving (median of the last 20 of 40 frames, the camera turning
# 2 degrees a frame as a drag does), large_N_frame_ms_rest (median of the last 10 of 60 frames
# at rest, bricks refined meanwhile). serve() is the one place that names the server.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-trainer volpaint-renderer >/dev/null
cache=${VOLPAINT_BENCH_LARGE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/volpaint/bench-large}
out=build/bench-large-renderer
mkdir -p "$out"
sizes=${VOLPAINT_BENCH_LARGE_SIZES:-1024 2048}
echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
serve() {  # $1: edge, $2: port, $3: log; prints the server's pid
  build/bin/volpaint-trainer --headless --volume "$cache/colin27_$1.xml" \
    --strokes "$cache/colin27_$1_brain.json" --train-seconds 4 --seed 1 --serve \
    --listen "127.0.0.1:$2" --serve-seconds 1800 >"$3" 2>&1 &
  echo $!
}
median() { sort -n | awk '{a[NR]=$1} END {if (NR) print (NR % 2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
for n in $sizes; do
  xml=$cache/colin27_$n.xml
  [ -e "$xml" ] || { echo "bench_large_renderer: $xml missing (scripts/bench.sh large makes it)" >&2; exit 2; }
  port=$((47900 + n / 64))
  server=$(serve "$n" "$port" "$out/serve_$n.log")
  trap 'kill $server 2>/dev/null || true' EXIT
  # Its first weights are out once training has begun.
  for i in $(seq 150); do grep -q "^training:" "$out/serve_$n.log" && break; sleep 0.2; done
  run() {  # $1: name, then renderer options
    local name=$1; shift
    /usr/bin/time -v build/bin/volpaint-renderer --offscreen --context osmesa \
      --connect "127.0.0.1:$port" --wait 120 --width 512 --height 512 "$@" \
      >"$out/${name}_$n.log" 2>&1 || { tail -20 "$out/${name}_$n.log"; exit 1; }
  }
  run rest --frames 60
  run moving --frames 40 --turn 2
  kill "$server" 2>/dev/null || true
  wait "$server" 2>/dev/null || true
  trap - EXIT
  rss=$(grep -h "Maximum resident set size" "$out/rest_$n.log" "$out/moving_$n.log" |
        awk '{if ($NF > m) m = $NF} END {printf "%.0f", m / 1024}')
  ready=$(grep -o "held whole after [0-9.]* s" "$out/rest_$n.log" | awk '{print $4}')
  bytes=$(grep -o "s and [0-9.]* MiB of bricks" "$out/rest_$n.log" | awk '{printf "%.1f", $3 * 1.048576}')
  first=$(grep -o "first frame [0-9.]* s" "$out/rest_$n.log" | head -1 | awk '{print $3}')
  rest=$(grep -E "^frame [0-9]+ " "$out/rest_$n.log" | tail -10 | awk '{print $3}' | median)
  moving=$(grep -E "^frame [0-9]+ " "$out/moving_$n.log" | tail -20 | awk '{print $3}' | median)
  grep -h "bricks:\|streamed:\|live path" "$out/rest_$n.log" "$out/moving_$n.log" |
    cut -c1-200 | sed 's/^/# rest, moving: /'
  grep -E "^frame 59 " "$out/rest_$n.log" | sed 's/^/# /'
  echo "figure large_${n}_renderer_rss_mb $rss MB"
  echo "figure large_${n}_first_frame_s $(awk -v a="$ready" -v b="$first" 'BEGIN {printf "%.2f", a + b}') s"
  echo "figure large_${n}_bytes_before_first_frame_mb $bytes MB"
  echo "figure large_${n}_frame_ms_moving $moving ms"
  echo "figure large_${n}_frame_ms_rest $rest ms"
done
