#!/usr/bin/env bash
# One trainer, 8 off-screen renderers at once: each must see the scene change (a second material
# added while they run) and end on the trainer's newest weights. Also prints the trainer's CPU
# time until its final weights, with 8 renderers beside a run with none.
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

# Port 0: the kernel picks a free one and the trainer logs it, so no test collides with a port
# another process already holds. The trainer serves until this script stops it (SIGTERM).
start_trainer() {  # $1: log
  build/bin/volpaint-trainer --headless --volume "$volume" --train-seconds 3 \
    --strokes scripts/strokes/colin27_brain.json --strokes scripts/strokes/colin27_scalp.json \
    --serve --listen 127.0.0.1:0 --serve-seconds 300 >"$1" 2>&1 &
  trainer=$!; pids+=($trainer)
}
wait_for() {  # $1: log, $2: pattern; while the trainer runs, up to 120 s
  for _ in $(seq 1200); do
    grep -qE "$2" "$1" && return 0
    kill -0 "$trainer" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}
cpu_seconds() {  # user + sys of process $1 so far
  awk -v hz="$(getconf CLK_TCK)" '{printf "%.2f", ($14 + $15) / hz}' "/proc/$1/stat"
}
stop_trainer() {  # SIGTERM ends serving; the trainer must exit cleanly
  kill -TERM "$trainer"; wait "$trainer" || fail "trainer failed: $(excerpt "$1")"
}
last_version() { grep -oE "weights v[0-9]+" "$1" | tail -1 | grep -oE "[0-9]+"; }

start_trainer "$out/alone.log"
wait_for "$out/alone.log" "serving the final weights" ||
  fail "trainer failed alone: $(excerpt "$out/alone.log")"
cpu_alone=$(cpu_seconds "$trainer")
stop_trainer "$out/alone.log"

start_trainer "$out/trainer.log"
wait_for "$out/trainer.log" "listening on 127\.0\.0\.1:[0-9]+" ||
  fail "the trainer never listened: $(excerpt "$out/trainer.log")"
port=$(grep -oE "listening on 127\.0\.0\.1:[0-9]+" "$out/trainer.log" | grep -oE "[0-9]+$")
renderers=()
for i in $(seq 8); do
  build/bin/volpaint-renderer --offscreen --connect "127.0.0.1:$port" --wait 30 --width 64 --height 64 \
    --frames 100000 --frame-interval 400 >"$out/renderer$i.log" 2>&1 &
  renderers+=($!); pids+=($!)
done
wait_for "$out/trainer.log" "serving the final weights" ||
  fail "trainer failed: $(excerpt "$out/trainer.log")"
cpu_with=$(cpu_seconds "$trainer")
final=$(grep -oE "serving the final weights \(version [0-9]+\)" "$out/trainer.log" | grep -oE "[0-9]+")
# Each renderer draws (and polls) as fast as 8 of them on 2 cores allow; a scene change makes it
# compile and bake first, so give every one up to 60 s to show the final version.
for _ in $(seq 600); do
  behind=0
  for i in $(seq 8); do
    kill -0 "${renderers[$((i - 1))]}" 2>/dev/null ||
      fail "renderer $i stopped early: $(excerpt "$out/renderer$i.log")"
    [ "$(last_version "$out/renderer$i.log")" = "$final" ] || behind=$((behind + 1))
  done
  [ "$behind" = 0 ] && break
  sleep 0.1
done
kill "${renderers[@]}"; wait "${renderers[@]}" 2>/dev/null
stop_trainer "$out/trainer.log"
pids=()
for i in $(seq 8); do
  log="$out/renderer$i.log"
  grep -q "scene: 2 material(s): brain (baked) scalp (live)" "$log" ||
    fail "renderer $i never saw the scalp material added ($(grep scene: "$log" | tail -1))"
  last=$(last_version "$log")
  [ "$last" = "$final" ] || fail "renderer $i ended on weights v$last, the trainer's newest is v$final"
done
# Training runs for a fixed wall time and takes whatever CPU it gets, so with 8 llvmpipe renderers
# on 2 cores the trainer gets less, not more: this shows the competition, not the serving cost.
echo "trainer CPU seconds until its final weights (user+sys, 2 materials x 3 s training):" \
  "alone $cpu_alone, with 8 renderers $cpu_with"
echo "PASS $name (8 renderers saw the scene change and ended on v$final)"
