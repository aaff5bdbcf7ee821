#!/usr/bin/env bash
# Trainer: UI frame time while training (Xvfb, 1280x800; with and without the 3-D pane), stroke-to-publish latency, steps/s, autosave,
# painting 10 000 strokes on Colin27 and 102 on Colin27 resampled to 512^3, exporting the
# probability (.nii.gz and .nii) of Colin27 and of Colin27 resampled to 512^3; UI frames during a
# window export (Ctrl+E, the background job); frames at 2560x1440 with a HiDPI scale of 2.
set -euo pipefail
cd "$(dirname "$0")/.."
build/bin/volpaint-bench-trainer
if command -v Xvfb >/dev/null && command -v xdotool >/dev/null; then
  out=build/bench-trainer; rm -rf "$out"; mkdir -p "$out"
  source scripts/xvfb.sh
  start_xvfb "$out/xvfb.log" || { echo "Xvfb did not start: $(tail -2 "$out/xvfb.log")" >&2; exit 1; }
  trap 'kill $xvfb 2>/dev/null' EXIT
  # Training runs for the whole window life (the brain strokes are pre-painted); the mouse paints
  # too. ui_run SUFFIX TRAINER-FLAGS...: one 15 s window, its figures named ui_frame_ms_*SUFFIX.
  ui_run() {
    local suffix=$1; shift
    build/bin/volpaint-trainer --strokes scripts/strokes/colin27_brain.json \
      --session "$out/s$suffix.vps" --exit-after 15 --frame-log "$out/frames$suffix.txt" \
      --autosave-seconds 5 "$@" >"$out/trainer$suffix.log" 2>&1 &
    local trainer=$!
    sleep 4
    for i in $(seq 20); do xdotool mousemove $((480 + i * 4)) 660 mousedown 1 mousemove $((490 + i * 4)) 680 mouseup 1 sleep 0.2; done
    wait $trainer
    # Skip the frames that begin in the first second (start-up: shader compile, first textures;
    # the 3-D pane's scene upload), and say what the first frame took.
    head -1 "$out/frames$suffix.txt" | awk -v s="$suffix" '{printf "first_frame_ms%s %.1f ms\n", s, $1}'
    awk 'BEGIN{t=0} {if (t > 1000) print $1; t+=$1}' "$out/frames$suffix.txt" | sort -n |
      awk -v s="$suffix" '{a[NR]=$1} END {printf "frames%s %d\nfigure ui_frame_ms_median%s %.1f ms\nfigure ui_frame_ms_max%s %.1f ms\n", s, NR, s, a[int((NR+1)/2)], s, a[NR]}'
  }
  ui_run "" --3d-view off
  # The same with the 3-D pane beside the slicers (drawn row by row where a whole frame is slow).
  ui_run _3d_pane --3d-view on
else
  echo "ui frame figures skipped: Xvfb or xdotool is not installed"
fi
# The window during an export: Ctrl+E after the brain strokes trained, its Save chooser taken as
# it proposes (the volume's name, here); the probability and labels are written on the
# background job while the window draws. Figures over the frames drawn while the job ran (the
# frame log's 4th column; the frame that held the chooser open left out), and the job's own
# duration.
if command -v Xvfb >/dev/null && command -v xdotool >/dev/null; then
  out=build/bench-trainer/export; rm -rf "$out"; mkdir -p "$out"
  [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null  # the run above's X server
  source scripts/xvfb.sh
  start_xvfb "$out/xvfb.log" || { echo "Xvfb did not start" >&2; exit 1; }
  trap 'kill $xvfb 2>/dev/null' EXIT
  repo=$(pwd)
  (cd "$out" && XDG_DATA_HOME="$repo/$out/xdg" XDG_CONFIG_HOME="$repo/$out/config" NO_AT_BRIDGE=1 \
    GSETTINGS_BACKEND=memory "$repo/build/bin/volpaint-trainer" \
    --strokes "$repo/scripts/strokes/colin27_brain.json" --session "$repo/$out/s.vps" --exit-after 20 \
    --frame-log "$repo/$out/frames.txt" --autosave-seconds 0 --3d-view off \
    >"$repo/$out/trainer.log" 2>&1) &
  trainer=$!
  sleep 6
  xdotool keydown ctrl keydown e sleep 0.25 keyup e keyup ctrl
  dialog=$(find_window "Export results" 20)
  [ -n "$dialog" ] || { echo "Ctrl+E showed no Save chooser" >&2; exit 1; }
  sleep 1
  xdotool windowfocus --sync "$dialog" sleep 0.3 key Return
  wait $trainer
  awk 'prev && $4 == 1 {print $1} {prev = $4}' "$out/frames.txt" | sort -n |
    awk '{a[NR]=$1} END {if (NR == 0) {print "no frame drawn during the export" > "/dev/stderr"; exit 1}
      printf "frames during export %d\nfigure ui_frame_ms_median_during_export %.1f ms\nfigure ui_frame_ms_max_during_export %.1f ms\n", NR, a[int((NR+1)/2)], a[NR]}'
  sed -n 's/^exported .*(\([0-9.]*\) s)$/figure export_in_window_colin27_s \1 s/p' "$out/trainer.log"
fi
# A HiDPI desktop: 2560x1440 at Xft.dpi 192 (UI scale 2), training, the mouse moving
# over the slicers; median and max frame over the run after its first second.
if command -v Xvfb >/dev/null && command -v xrdb >/dev/null; then
  out=build/bench-trainer/hidpi; rm -rf "$out"; mkdir -p "$out"
  [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null
  XVFB_SCREEN=2560x1440x24 start_xvfb "$out/xvfb.log" || { echo "Xvfb did not start" >&2; exit 1; }
  echo "Xft.dpi: 192" | xrdb -nocpp -merge
  XDG_DATA_HOME="$out/xdg" build/bin/volpaint-trainer --strokes scripts/strokes/colin27_brain.json \
    --session "$out/s.vps" --size 2560x1440 --exit-after 12 --frame-log "$out/frames.txt" \
    --autosave-seconds 0 --3d-view off >"$out/trainer.log" 2>&1 &
  trainer=$!
  sleep 4
  for i in $(seq 20); do xdotool mousemove $((1200 + i * 20)) 700 sleep 0.2; done
  wait $trainer
  grep -q "^ui scale 2.00" "$out/trainer.log" || echo "warning: the UI scale was not 2" >&2
  awk 'BEGIN{t=0} {t+=$1; if (t > 1000) print $1}' "$out/frames.txt" | sort -n |
    awk '{a[NR]=$1} END {printf "figure ui_frame_ms_median_2560x1440 %.1f ms\nfigure ui_frame_ms_max_2560x1440 %.1f ms\n", a[int((NR+1)/2)], a[NR]}'
fi
