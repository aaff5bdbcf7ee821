#!/usr/bin/env bash
# Odd DICOM in the trainer window, under Xvfb: a single-slice CT image (tests/data/
# write_odd_dicoms.py) opens as one slicer, laid out large (not three panes, two of them one-voxel
# strips), with the file's window preset; then a DICOM that GDCM fails an assertion on
# (pydicom's rtdose_1frame.dcm: an RT Dose without NumberOfFrames) dropped on the window is
# refused by name while the window keeps painting, and it exits 0 when its time is up. Prints
# PASS (screenshot path) or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=trainer_single_slice
source scripts/xvfb.sh
skip_without "$name" Xvfb xdotool
python="${PYTHON:-/usr/bin/python3}"  # Debian's: pydicom, numpy, python3-xlib
"$python" -c "import pydicom, numpy, Xlib" 2>/dev/null ||
  { echo "SKIP $name: $python lacks pydicom, numpy or python3-xlib"; exit 0; }
dose=$("$python" -c 'import pydicom.data, os; print(os.path.dirname(pydicom.data.__file__))')/test_files/rtdose_1frame.dcm
fail() { echo "FAIL $name: $*"; exit 1; }
out=${VOLPAINT_GUI_OUT:-build/gui-test}-single-slice
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)
export XDG_DATA_HOME="$out/xdg" XDG_CONFIG_HOME="$out/config" NO_AT_BRIDGE=1 GSETTINGS_BACKEND=memory
"$python" tests/data/write_odd_dicoms.py "$out" || fail "tests/data/write_odd_dicoms.py failed"
trainer= xvfb=
trap 'stop_watching "$trainer"' EXIT
start_xvfb "$out/xvfb.log" || fail "Xvfb did not start"
build/bin/volpaint-trainer --volume "$out/single_slice.dcm" --exit-after 14 --print-layout \
  --3d-view off --autosave-seconds 0 --screenshot "$out/single_slice.png" >"$out/trainer.log" 2>&1 &
trainer=$!
for _ in $(seq 150); do grep -q "^layout slicer" "$out/trainer.log" && break; sleep 0.1; done
sleep 2
layouts=$(grep "^layout slicer" "$out/trainer.log" | awk '{print $3}' | sort -u | tr '\n' ' ')
[ "$layouts" = "2 " ] || fail "expected the axial slicer alone, the window laid out slicers: ${layouts:-none}"
read -r _ _ _ _ _ _ x0 y0 x1 y1 _ w h _ <<<"$(grep "^layout slicer 2" "$out/trainer.log" | tail -1)"
[ "$w $h" = "64 48" ] || fail "the slicer shows $w x $h voxels, not the 64 x 48 image"
wide=$(python3 -c "print(int($x1 - $x0 > 400 and $y1 - $y0 > 250))")
[ "$wide" = 1 ] || fail "the one slicer is not laid out large: $x0 $y0 $x1 $y1"
window=$(find_window "volpaint trainer" 10)
[ -n "$window" ] || fail "no trainer window"
"$python" tests/gui/xdnd_drop.py "$window" 600 400 "$dose" || fail "the drop was not taken"
for _ in $(seq 200); do grep -q "rtdose_1frame.dcm: unsupported DICOM" "$out/trainer.log" && break; sleep 0.1; done
grep -q "rtdose_1frame.dcm: unsupported DICOM: an RT Dose without NumberOfFrames" "$out/trainer.log" ||
  fail "the dropped RT Dose was not refused by name: $(tail -3 "$out/trainer.log")"
kill -0 "$trainer" 2>/dev/null || fail "the trainer died on the dropped RT Dose"
wait "$trainer"; status=$?; trainer=
[ "$status" -eq 0 ] || fail "the trainer exited with status $status: $(tail -3 "$out/trainer.log")"
[ -s "$out/single_slice.png" ] || fail "no screenshot"
echo "PASS $name (one slicer at $x0 $y0 $x1 $y1; RT Dose refused, window kept; screenshot: $out/single_slice.png)"
