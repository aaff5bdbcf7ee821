# Sourced by the scripts that drive the trainer window with xdotool (it sources scripts/xvfb.sh):
# what they need to run (slicer_test_or_skip, below), and where a voxel of the axial slicer is on
# the screen, from the layout line the trainer prints with --print-layout.
source scripts/xvfb.sh

# read_slicer_layout LOG: sets slice, x0 y0 x1 y1 (the image's rectangle), w h (its voxels),
#   turned, flip_right, flip_up from the last "layout slicer 2" line; returns 1 when there is none.
# screen U V: prints the screen point of in-plane voxel (U, V) through the slicer's orientation
#   (radiological by default: the axial slice is shown mirrored, the patient's right on the
#   screen's left).
read_slicer_layout() {
  local layout
  layout=$(grep "layout slicer 2" "$1" | tail -1)
  [ -n "$layout" ] || return 1
  read -r _ _ _ _ slice _ x0 y0 x1 y1 _ w h _ turned _ flip_right flip_up <<<"$layout"
}
screen() { python3 -c "
import sys
u, v = map(float, sys.argv[1:3]); x0, y0, x1, y1, w, h, turned, fr, fu = map(float, sys.argv[3:])
fa, fb = (u + 0.5) / w, (v + 0.5) / h
right, up = (fb, fa) if turned else (fa, fb)
fx = 1 - right if fr else right
fy = up if fu else 1 - up
print(int(x0 + fx * (x1 - x0)), int(y0 + fy * (y1 - y0)))" "$@" "$x0" "$y0" "$x1" "$y1" "$w" "$h" "$turned" "$flip_right" "$flip_up"; }
# slicer_test_or_skip NAME TOOL...: ends the test NAME with its SKIP line (exit status 0) unless
# Xvfb, xdotool, python3, each TOOL and the bundled head are there; sets volume to the head.
slicer_test_or_skip() {
  skip_without "$1" Xvfb xdotool python3 "${@:2}"
  volume=/usr/share/mricron/templates/ch2.nii.gz
  [ -f "$volume" ] && return 0
  echo "SKIP $1: $volume missing (scripts/setup.sh installs mricron-data)"
  exit 0
}
