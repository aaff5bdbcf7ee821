#!/usr/bin/env bash
# Trainer: UI frame time while training (Xvfb, 1280x800), stroke-to-publish latency, steps/s, autosave,
# painting 10 000 strokes on Colin27 and 102 on Colin27 resampled to 512^3, exporting the
# probability (.nii.gz and .nii) of Colin27 and of Colin27 resampled to 512^3.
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
  grep -h "3-D view" "$out"/trainer*.log || true
else
  echo "ui frame figures skipped: Xvfb or xdotool is not installed"
fi
