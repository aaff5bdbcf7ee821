#!/usr/bin/env bash
# "next" on zoomed slicers, as a person uses it: under Xvfb, with real X events (xdotool), each
# slicer is zoomed in with Ctrl + wheel and panned away with a middle drag; then each of two clicks
# on "next" must bring the suggestion's ring inside every slicer's pane (panning only the slicers
# it was out of) without changing the zoom, and every classified pane must show the same field of
# view as its slice pane (tests/gui/check_next_suggestion.py reads the layout lines the trainer
# prints). Run at full speed and at five frames a second (--debug-frame-sleep-ms 200). Before any
# material paint, "next" says so instead of jumping. Prints PASS or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=trainer_next
source scripts/slicer_screen.sh
slicer_test_or_skip "$name" import convert
out=${VOLPAINT_GUI_OUT:-build/gui-test}/next
rm -rf "$out"; mkdir -p "$out"
trainer= xvfb=
trap 'stop_watching "$trainer"' EXIT
start_xvfb "$out/xvfb.log" || fail "Xvfb did not start: $(tail -2 "$out/xvfb.log")"

# The centre of slicer $1's slice pane, from its last "layout view" line.
pane_centre() {
  grep "layout view $1 " "$2" | tail -1 |
    awk '{for (i = 1; i < NF; i++) if ($i == "pane") printf "%d %d %d %d\n", ($(i+1) + $(i+3)) / 2, ($(i+2) + $(i+4)) / 2, $(i+3) - $(i+1), $(i+4) - $(i+2)}'
}
# zoom_and_pan_away LOG AXIS PAUSE: eight Ctrl + wheel-up steps over the slicer (a frame of
# their own each), then three middle drags towards the lower right, each 45% of the pane.
zoom_and_pan_away() {
  local cx cy pw ph step
  read -r cx cy pw ph <<<"$(pane_centre "$2" "$1")"
  [ -n "${ph:-}" ] || fail "slicer $2 printed no view"
  xdotool mousemove "$cx" "$cy" sleep "$3" keydown ctrl sleep "$3"
  for _ in 1 2 3 4 5 6 7 8; do xdotool click 4 sleep "$3"; done
  xdotool keyup ctrl sleep "$3"
  for _ in 1 2 3; do
    xdotool mousemove $((cx - pw * 9 / 40)) $((cy - ph * 9 / 40)) sleep "$3" mousedown 2 sleep "$3"
    for step in 1 2 3 4 5 6; do
      xdotool mousemove $((cx - pw * 9 / 40 + pw * 9 * step / 120)) $((cy - ph * 9 / 40 + ph * 9 * step / 120)) sleep 0.05
    done
    xdotool sleep "$3" mouseup 2 sleep "$3"
  done
}

# run_next LABEL SLEEP_MS PAUSE: the bundled brain strokes trained, the slicers zoomed and panned
# away, "next" clicked; checks the log and the last frame.
run_next() {
  local log=$out/$1.log
  build/bin/volpaint-trainer --volume "$volume" --session "$out/$1.vps" --exit-after 600 \
    --strokes scripts/strokes/colin27_brain.json --print-layout --autosave-seconds 0 \
    --3d-view off --debug-frame-sleep-ms "$2" >"$log" 2>&1 &
  trainer=$!
  wait_for_line "$log" "layout widget next_suggestion" 30 || fail "$1: no layout for the 'next' button"
  wait_for_line "$log" "layout view 2 " 30 || fail "$1: the slicers printed no view"
  sleep 3  # weights first: the button suggests nothing before the live material has some
  for axis in 0 1 2; do zoom_and_pan_away "$log" "$axis" "$3"; done
  sleep 1
  # Twice: the first suggestion lies out of the panned-away views; the second is checked against
  # the views the first left (panned only if it is out of them).
  local click grab nx ny n
  read -r _ _ _ nx ny <<<"$(grep "layout widget next_suggestion" "$log" | tail -1)"
  for n in 1 2; do
    click[n]=$(wc -l <"$log")
    xdotool mousemove "$nx" "$ny" sleep "$3" mousedown 1 sleep "$3" mouseup 1
    wait_for_line "$log" "^suggestion $n of " 30 || fail "$1: 'next' suggested nothing: $(tail -3 "$log")"
    sleep 2  # the panned frames drawn
    import -window root "$out/$1-$n.png" && convert "$out/$1-$n.png" "$out/$1-$n.ppm" ||
      fail "$1: could not grab the screen"
    grab[n]=$(wc -l <"$log")
  done
  xdotool key ctrl+q
  for _ in $(seq 300); do kill -0 "$trainer" 2>/dev/null || break; sleep 0.1; done
  wait "$trainer"; local status=$?; trainer=
  [ $status -eq 0 ] || fail "$1: trainer exited with $status: $(tail -5 "$log")"
  for n in 1 2; do
    python3 tests/gui/check_next_suggestion.py "$log" "${click[n]}" "$out/$1-$n.ppm" "${grab[n]}" ||
      fail "$1, suggestion $n: see $log"
  done
}

# No material paint yet: "next" must say so and leave the slicers where they are.
build/bin/volpaint-trainer --volume "$volume" --session "$out/empty.vps" --exit-after 600 \
  --print-layout --autosave-seconds 0 --3d-view off >"$out/empty.log" 2>&1 &
trainer=$!
wait_for_line "$out/empty.log" "layout widget next_suggestion" 30 || fail "no layout for the 'next' button"
read -r _ _ _ nx ny <<<"$(grep "layout widget next_suggestion" "$out/empty.log" | tail -1)"
xdotool mousemove "$nx" "$ny" sleep 0.3 mousedown 1 sleep 0.3 mouseup 1
wait_for_line "$out/empty.log" "^suggestion: none, paint some material first" 10 ||
  fail "'next' before any paint did not say so: $(tail -3 "$out/empty.log")"
grep -q "^suggestion [0-9]" "$out/empty.log" && fail "'next' before any paint jumped somewhere"
xdotool key ctrl+q
wait "$trainer"; trainer=

run_next full 0 0.25
run_next slow 200 0.6
echo "PASS $name (screenshots: $out/full-1.png, $out/slow-1.png)"
