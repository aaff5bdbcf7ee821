#!/usr/bin/env bash
# A gzip-compressed NIfTI over the memory budget dropped on the trainer window (XDND, as a file
# manager drops it): the window offers to convert it once, "convert and open" (clicked with
# xdotool) writes BigDataViewer's XML + HDF5 beside it on the background job, and the window
# then opens that, read in pieces. The budget (6M) is below Colin27's 7 MB of voxels. Prints
# PASS or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=trainer_convert
source scripts/xvfb.sh
skip_without "$name" Xvfb xdotool
python="${PYTHON:-/usr/bin/python3}"  # Debian's, which has python3-xlib
"$python" -c "import Xlib" 2>/dev/null || { echo "SKIP $name: python3-xlib is not installed"; exit 0; }
colin27=/usr/share/mricron/templates/ch2.nii.gz
[ -f "$colin27" ] || { echo "SKIP $name: mricron-data is not installed"; exit 0; }
out=${VOLPAINT_GUI_OUT:-build/gui-test}-convert
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)
export XDG_DATA_HOME="$out/xdg" XDG_CONFIG_HOME="$out/config" XDG_CACHE_HOME="$out/cache"
trainer= xvfb=
trap 'stop_watching "$trainer"' EXIT
repo=$(pwd)
cp "$colin27" "$out/colin27.nii.gz"
"$repo/build/bin/volpaint-bench-large" --make-volume "$colin27" --size 48 --out "$out/small.nii" \
  >/dev/null 2>&1 || fail "could not make the small volume"
start_xvfb "$out/xvfb.log" || fail "Xvfb did not start"

(cd "$out" && "$repo/build/bin/volpaint-trainer" --volume "$out/small.nii" --memory-budget 6M \
  --exit-after 60 --print-layout --screenshot "$out/last.png" >"$out/trainer.log" 2>&1) &
trainer=$!
wait_for_line "$out/trainer.log" "^ui scale" 30 || fail "the window did not start: $(tail -3 "$out/trainer.log")"
sleep 1
window=$(find_window "volpaint trainer" 10)
"$python" tests/gui/xdnd_drop.py "$window" 600 400 "$out/colin27.nii.gz" || fail "the drop was not taken"
wait_for_line "$out/trainer.log" "layout widget convert_and_open" 15 ||
  fail "no conversion was offered: $(tail -3 "$out/trainer.log")"
grep -q "layout message .*cannot be read in pieces" "$out/trainer.log" ||
  fail "the footer did not say why: $(grep 'layout message' "$out/trainer.log" | tail -1)"
[ ! -e "$out/colin27.xml" ] || fail "a file was written before the click"
read -r x y < <(grep "layout widget convert_and_open" "$out/trainer.log" | tail -1 | awk '{print $4, $5}')
xdotool mousemove "${x%.*}" "${y%.*}" sleep 0.2 mousedown 1 sleep 0.2 mouseup 1
wait_for_line "$out/trainer.log" "^opened $out/colin27.xml" 40 ||
  fail "the converted volume did not open: $(tail -4 "$out/trainer.log")"
grep -q "colin27.xml: 181 x 217 x 181 voxels.*read in pieces" "$out/trainer.log" ||
  fail "the converted volume was not read in pieces: $(grep colin27.xml "$out/trainer.log" | tail -2)"
[ -s "$out/colin27.h5" ] || fail "no colin27.h5 beside the input"
echo "PASS $name (offered, converted to $out/colin27.xml and opened in pieces)"
