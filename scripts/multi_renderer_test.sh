#!/usr/bin/env bash
# One trainer, 8 off-screen renderers at once: each must see the scene change (a second material
# added while they run) and end on the trainer's newest weights. Also prints the trainer's CPU
# time with 8 renderers beside a run with none (the cost of serving them).
set -uo pipefail
cd "$(dirname "$0")/.."
name=multi_renderer
volume=/usr/share/mricron/templates/ch2.nii.gz
[ -f "$volume" ] || { echo "SKIP $name: $volume missing (scripts/setup.sh installs mricron-data)"; exit 0; }
out=${VOLPAINT_MULTI_OUT:-build/multi-renderer}
rm -rf "$out"; mkdir -p "$out"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; }
trap cleanup EXIT
fail() { echo "FAIL $name: $*"; exit 1; }
# A log's last lines, its error lines first: what a failure report needs.
excerpt() { { grep -E "volpaint-[a-z]+:|error|cannot" "$1"; tail -3 "$1"; } | head -8; }
TIMEFORMAT=%U+%S

# Port 0: the kernel picks a free one and the trainer logs it, so no test collides with a port
# another process already holds.
run_trainer() {  # $1: log; prints "user+sys" CPU seconds of the trainer into $1.cpu
  { time build/bin/volpaint-trainer --headless --volume "$volume" --train-seconds 3 \
      --strokes scripts/strokes/colin27_brain.json --strokes scripts/strokes/colin27_scalp.json \
      --serve --listen 127.0.0.1:0 --serve-seconds 4 >"$1" 2>&1; } 2>"$1.cpu"
}

bound_port() {  # $1: log of a running trainer; waits for its "listening on HOST:PORT" line
  for _ in $(seq 300); do
    port=$(grep -oE "listening on 127\.0\.0\.1:[0-9]+" "$1" | grep -oE "[0-9]+$")
    [ -n "$port" ] && { echo "$port"; return 0; }
    kill -0 "$2" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}

run_trainer "$out/alone.log" || fail "trainer failed alone: $(excerpt "$out/alone.log")"
run_trainer "$out/trainer.log" &
trainer=$!; pids+=($trainer)
port=$(bound_port "$out/trainer.log" "$trainer") ||
  fail "the trainer never listened: $(excerpt "$out/trainer.log")"
for i in $(seq 8); do
  build/bin/volpaint-renderer --offscreen --connect "127.0.0.1:$port" --wait 30 --width 64 --height 64 \
    --frames 24 --frame-interval 400 >"$out/renderer$i.log" 2>&1 &
  pids+=($!)
done
for p in "${pids[@]:1}"; do wait "$p" || fail "a renderer failed: $(for l in "$out"/renderer*.log; do excerpt "$l"; done | head -8)"; done
wait "$trainer" || fail "trainer failed: $(excerpt "$out/trainer.log")"
pids=()
final=$(grep -oE "serving the final weights \(version [0-9]+\)" "$out/trainer.log" | grep -oE "[0-9]+")
[ -n "$final" ] || fail "the trainer never served final weights"
for i in $(seq 8); do
  log="$out/renderer$i.log"
  grep -q "scene: 2 material(s): brain (baked) scalp (live)" "$log" ||
    fail "renderer $i never saw the scalp material added ($(grep scene: "$log" | tail -1))"
  last=$(grep -oE "weights v[0-9]+" "$log" | tail -1 | grep -oE "[0-9]+")
  [ "$last" = "$final" ] || fail "renderer $i ended on weights v$last, the trainer's newest is v$final"
done
# Training runs for a fixed wall time and takes whatever CPU it gets, so these totals mostly show
# training; the serving share is what the second adds over the first when the CPU is not scarce.
echo "trainer CPU seconds (user+sys; 2 materials x 3 s training + 4 s serving):" \
  "alone $(cat "$out/alone.log.cpu"), with 8 renderers $(cat "$out/trainer.log.cpu")"
echo "PASS $name (8 renderers saw the scene change and ended on v$final)"
