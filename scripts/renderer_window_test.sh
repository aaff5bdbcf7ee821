#!/usr/bin/env bash
# The renderer window as a person uses it: under Xvfb, real key and mouse events (xdotool): h
# shows the help panel and hides it, a quick drag that starts and ends between two frames turns
# the view, Esc ends the run early with status 0. Prints PASS, or SKIP when Xvfb or xdotool is
# missing.
set -uo pipefail
cd "$(dirname "$0")/.."
name=renderer_window
source scripts/xvfb.sh
skip_without "$name" Xvfb xdotool python3
out=${VOLPAINT_GUI_OUT:-build/gui-test}/renderer
rm -rf "$out"; mkdir -p "$out"
renderer= xvfb=
trap 'stop_watching "$renderer"' EXIT
start_xvfb "$out/xvfb.log" || { echo "FAIL $name: Xvfb did not start: $(tail -2 "$out/xvfb.log")"; exit 1; }
frames=400
# Frames 300 ms apart: a drag sent in one xdotool call lands between two of them.
build/bin/volpaint-renderer --phantom 64 --band 70 135 --no-jitter --width 320 --height 240 \
  --frames $frames --frame-interval 300 --out "$out/frame" >"$out/renderer.log" 2>&1 &
renderer=$!
# The newest frame whose file is complete: the one before the newest.
settled() { sleep 1.2; ls "$out"/frame_*.png | sort | tail -2 | head -1; }
for _ in $(seq 100); do [ -f "$out/frame_0003.png" ] && break; sleep 0.1; done
[ -f "$out/frame_0003.png" ] || { echo "FAIL $name: no frames"; cat "$out/renderer.log"; exit 1; }
idle=$(settled)
xdotool key h; help=$(settled)
xdotool key h; before=$(settled)
xdotool mousemove 100 120 mousedown 1 mousemove 130 122 mousemove 160 124 mouseup 1
after=$(settled)
xdotool key Escape
wait "$renderer"; status=$?; renderer=
written=$(ls "$out"/frame_*.png | wc -l)
[ $status -eq 0 ] || { echo "FAIL $name: renderer exited with $status"; tail -5 "$out/renderer.log"; exit 1; }
[ "$written" -lt $frames ] || { echo "FAIL $name: Esc did not end the run"; exit 1; }
if python3 tests/gui/check_renderer_window.py "$idle" "$help" "$before" "$after"; then
  echo "PASS $name (frames: $idle $help $before $after)"
else
  echo "FAIL $name"; exit 1
fi
