#!/usr/bin/env bash
# The trainer window as a person uses it: under Xvfb, paint with real mouse events (xdotool) on the
# axial slicer, let it train, then check the session recorded the strokes in the expected voxels
# and that the classified slice changed; then that "next" jumps to a suggestion, and that the 3-D
# pane shows the trained brain. Prints PASS or SKIP (when Xvfb or xdotool is missing).
set -uo pipefail
cd "$(dirname "$0")/.."
name=trainer_window
source scripts/slicer_screen.sh
slicer_test_or_skip "$name"
out=${VOLPAINT_GUI_OUT:-build/gui-test}
rm -rf "$out"; mkdir -p "$out"
trainer= xvfb=
trap 'stop_watching "$trainer"' EXIT
start_xvfb "$out/xvfb.log" || { echo "FAIL $name: Xvfb did not start: $(tail -2 "$out/xvfb.log")"; exit 1; }
# --exit-after leaves room for a loaded machine: the drags end about 15 s after a quick start.
# No 3-D pane here: on llvmpipe auto's trial frames (half a second each, once the first weights
# come) would swallow the drags' steps; the pane has its own run below.
build/bin/volpaint-trainer --volume "$volume" --session "$out/session.vps" --exit-after 40 \
  --screenshot "$out/trainer.png" --frame-log "$out/frames.txt" --print-layout --autosave-seconds 2 \
  --3d-view off >"$out/trainer.log" 2>&1 &
trainer=$!
for _ in $(seq 100); do grep -q "layout slicer 2" "$out/trainer.log" && break; sleep 0.1; done
sleep 1  # let the first frames (texture uploads) pass
read_slicer_layout "$out/trainer.log" || { echo "FAIL $name: the window never drew its slicers"; cat "$out/trainer.log"; exit 1; }
drag() {  # drag from voxel ($1,$2) to ($3,$4) with mouse button $5
  read -r sx sy <<<"$(screen "$1" "$2")"; read -r ex ey <<<"$(screen "$3" "$4")"
  # A hand's pace: the window replays every event in order, however the frames fall.
  xdotool mousemove "$sx" "$sy" sleep 0.3 mousedown "$5" sleep 0.3
  for t in 1 2 3 4 5 6 7 8; do
    xdotool mousemove $((sx + (ex - sx) * t / 8)) $((sy + (ey - sy) * t / 8)) sleep 0.15
  done
  xdotool sleep 0.3 mouseup "$5" sleep 0.4
}
drag 80 100 100 120 1                  # material: inside the brain
xdotool key bracketright bracketright  # bigger brush
# "not material" is the second paint: pick it in the panel (where the trainer says it drew the
# radio button), then paint outside the head.
read -r _ _ _ bx by <<<"$(grep "layout widget not_material" "$out/trainer.log" | tail -1)"
[ -n "${bx:-}" ] || { echo "FAIL $name: the trainer printed no layout for the 'not material' button"; exit 1; }
xdotool mousemove "$bx" "$by" click 1 sleep 0.3
drag 10 10 10 60 1
drag 170 10 170 60 1
wait "$trainer"; status=$?; trainer=
[ $status -eq 0 ] || { echo "FAIL $name: trainer exited with $status"; tail -20 "$out/trainer.log"; exit 1; }
# The classified pane is the right half of the slicer's row.
box="[$(python3 -c "print(int(${x1}+20), int(${y0}), 1280, int(${y1}))" | tr ' ' ',')]"
expect="{\"axis\": 2, \"slice\": $slice, \"material\": [[80, 100], [100, 120]], \"background\": [[10, 10], [10, 60], [170, 10]], \"classified_box\": $box}"
python3 tests/gui/check_trainer_window.py "$out/session.vps" "$out/trainer.png" "$expect" ||
  { echo "FAIL $name"; exit 1; }
# "next" (where to paint next): a second short run from the bundled brain strokes; a click on the
# button must jump the slicers to a suggestion (the trainer prints it).
build/bin/volpaint-trainer --volume "$volume" --session "$out/next.vps" --exit-after 12 \
  --strokes scripts/strokes/colin27_brain.json --print-layout --autosave-seconds 0 \
  --screenshot "$out/next.png" >"$out/next.log" 2>&1 &
trainer=$!
for _ in $(seq 100); do grep -q "layout widget next_suggestion" "$out/next.log" && break; sleep 0.1; done
read -r _ _ _ nx ny <<<"$(grep "layout widget next_suggestion" "$out/next.log" | tail -1)"
[ -n "${nx:-}" ] || { echo "FAIL $name: the trainer printed no layout for the 'next' button"; exit 1; }
sleep 3  # weights first: the button suggests nothing before the live material has some
xdotool mousemove "$nx" "$ny" sleep 0.3 mousedown 1 sleep 0.3 mouseup 1
wait "$trainer"; status=$?; trainer=
[ $status -eq 0 ] || { echo "FAIL $name: trainer exited with $status"; tail -20 "$out/next.log"; exit 1; }
grep "^suggestion 1 of " "$out/next.log" ||
  { echo "FAIL $name: 'next' suggested nothing"; tail -20 "$out/next.log"; exit 1; }
# This run left --3d-view at auto: its trial must have decided, and said so.
grep -E "^3-D view (on|off): [0-9]+ ms a frame" "$out/next.log" ||
  { echo "FAIL $name: --3d-view auto decided nothing"; tail -20 "$out/next.log"; exit 1; }
# The 3-D pane: the brain strokes trained with the pane on; a left-drag on
# it orbits. At 1280 x 800 the pane is the column right of the slicers, its image at the top.
build/bin/volpaint-trainer --volume "$volume" --session "$out/pane.vps" --exit-after 18 \
  --strokes scripts/strokes/colin27_brain.json --autosave-seconds 0 --3d-view on \
  --screenshot "$out/trainer_3d_pane.png" >"$out/pane.log" 2>&1 &
trainer=$!
sleep 8  # the first weights and the pane's first frames
xdotool mousemove 1050 180 sleep 0.3 mousedown 1 sleep 0.3
for t in 1 2 3 4 5 6 7 8; do xdotool mousemove $((1050 + 6 * t)) $((180 + t)) sleep 0.15; done
xdotool sleep 0.3 mouseup 1
wait "$trainer"; status=$?; trainer=
[ $status -eq 0 ] || { echo "FAIL $name: trainer exited with $status"; tail -20 "$out/pane.log"; exit 1; }
python3 tests/gui/check_3d_pane.py "$out/trainer_3d_pane.png" "[922, 0, 1280, 360]" ||
  { echo "FAIL $name: 3-D pane"; tail -5 "$out/pane.log"; exit 1; }
sort -n "$out/frames.txt" | awk '{a[NR]=$1} END {printf "frames %d, median %.1f ms, max %.1f ms\n", NR, a[int(NR/2)+1], a[NR]}'
echo "PASS $name (screenshots: $out/trainer.png, $out/next.png, $out/trainer_3d_pane.png)"
