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
port=$((41000 + RANDOM % 4000))
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; }
trap cleanup EXIT
fail() { echo "FAIL $name: $*"; exit 1; }
TIMEFORMAT=%U+%S

run_trainer() {  # $1: log; prints "user+sys" CPU seconds of the trainer into $1.cpu
  { time build/bin/volpaint-trainer --headless --volume "$volume" --train-seconds 3 \
      --strokes scripts/strokes/colin27_brain.json --strokes scripts/strokes/colin27_scalp.json \
      --serve --listen "127.0.0.1:$port" --serve-seconds 4 >"$1" 2>&1; } 2>"$1.cpu"
}

run_trainer "$out/alone.log" || fail "trainer failed alone: $(tail -2 "$out/alone.log")"
port=$((port + 1))
run_trainer "$out/trainer.log" &
trainer=$!; pids+=($trainer)
for i in $(seq 8); do
  build/bin/volpaint-renderer --offscreen --connect "127.0.0.1:$port" --wait 30 --width 64 --height 64 \
    --frames 24 --frame-interval 400 >"$out/renderer$i.log" 2>&1 &
  pids+=($!)
done
for p in "${pids[@]:1}"; do wait "$p" || fail "a renderer failed: $(tail -2 "$out"/renderer*.log | head -4)"; done
wait "$trainer" || fail "trainer failed: $(tail -2 "$out/trainer.log")"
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
