#!/usr/bin/env bash
# The main job: installs what is missing, builds, and starts volpaint on the bundled Colin27 head.
#  - With a display: the trainer window (paint on it) and a renderer window that follows every
#    stroke over TCP on loopback. Close the trainer window to end both.
#  - Without one: the headless trainer paints the bundled stroke scripts (the brain, then the scalp
#    as a faint second material), trains and serves; the off-screen renderer connects over TCP,
#    renders while training proceeds, and writes images. Ends by itself and says where the files are.
# Environment: VOLPAINT_OUT (output folder, default out/), VOLPAINT_PORT (default 47800).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
volume=/usr/share/mricron/templates/ch2.nii.gz
truth=/usr/share/mricron/templates/ch2bet.nii.gz
port=${VOLPAINT_PORT:-47800}
out=${VOLPAINT_OUT:-out}
mkdir -p "$out"
trainer=build/bin/volpaint-trainer
renderer=build/bin/volpaint-renderer
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${VOLPAINT_HEADLESS:-}" ]; then
  echo "volpaint: trainer window (paint: left drag; erase: right drag; [ ] brush size) and renderer window"
  "$trainer" --volume "$volume" --serve --listen "127.0.0.1:$port" --session "$out/session.vps" &
  pids+=($!)
  "$renderer" --connect "127.0.0.1:$port" --wait 30 &
  pids+=($!)
  wait "${pids[0]}"
  exit 0
fi

echo "volpaint: no display: headless trainer + off-screen renderer on 127.0.0.1:$port, files in $out/"
rm -rf "$out/slices" "$out/render"; mkdir -p "$out/render"
"$trainer" --headless --volume "$volume" \
  --strokes scripts/strokes/colin27_brain.json --strokes scripts/strokes/colin27_scalp.json \
  --train-seconds 4 --ground-truth "$truth" --error-csv "$out/error_vs_time.csv" \
  --export-slices "$out/slices" --export-probability "$out/probability.nii.gz" \
  --export-labels "$out/labels.nii.gz" --serve --listen "127.0.0.1:$port" --serve-seconds 600 \
  >"$out/trainer.log" 2>&1 &
trainer_pid=$!
pids+=($trainer_pid)
# Frames while the brain trains (its weights change every frame), then while the scalp trains.
"$renderer" --offscreen --connect "127.0.0.1:$port" --wait 60 --frames 14 --out "$out/render/frame" \
  --frame-interval 500 --overlay --azimuth 30 --elevation 15 | tee "$out/renderer.log"
# The finished classification, once training is over, from two sides and with a wedge cut away.
until grep -q "serving the final weights" "$out/trainer.log"; do
  kill -0 "$trainer_pid" 2>/dev/null || { echo "volpaint: the trainer stopped:"; tail "$out/trainer.log"; exit 1; }
  sleep 0.5
done
"$renderer" --offscreen --connect "127.0.0.1:$port" --frames 1 --out "$out/render/final_front" \
  --azimuth 30 --elevation 15 >/dev/null
"$renderer" --offscreen --connect "127.0.0.1:$port" --frames 1 --out "$out/render/final_cut" \
  --azimuth 60 --elevation 25 --cut 1,0,0,0 --cut 0,1,0,0 >/dev/null
kill "$trainer_pid" 2>/dev/null || true
echo
echo "error against training time (brain, Dice against ch2bet > 0):"
grep -E "^  brain" "$out/trainer.log" | awk 'NR % 5 == 0' || true
echo
echo "volpaint: wrote"
echo "  $out/render/frame_*.png        volume renderings while training proceeds"
echo "  $out/render/final_*.png        the finished classification (front; wedge cut away)"
echo "  $out/slices/*.png              classified x, y, z slices with the colour bar"
echo "  $out/error_vs_time.csv         loss, sample error, Dice, balanced error every 0.1 s"
echo "  $out/probability*.nii.gz, $out/labels.nii.gz   NIfTI results on Colin27's grid"
