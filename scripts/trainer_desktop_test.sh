#!/usr/bin/env bash
# The trainer as a desktop application, under Xvfb as a person uses it: File > Open
# through GTK's chooser (photographed, then a path typed into it), a file dropped on the window
# (XDND), the recent list, the view
# restored from the session, an export through GTK's Save chooser on the background job with
# its progress window (photographed mid-export, the frames meanwhile logged), asking before it
# overwrites and removing its own stale files, and the layouts at 800x600 and at
# 2560x1440 with a HiDPI scale from Xft.dpi. Prints PASS or SKIP; screenshots in $out.
set -uo pipefail
cd "$(dirname "$0")/.."
name=trainer_desktop
source scripts/xvfb.sh
skip_without "$name" Xvfb xdotool xrdb import python3
python="${PYTHON:-/usr/bin/python3}"  # Debian's, which has python3-xlib
"$python" -c "import Xlib" 2>/dev/null || { echo "SKIP $name: python3-xlib is not installed"; exit 0; }
templates=/usr/share/mricron/templates
[ -f "$templates/ch2bet.nii.gz" ] || { echo "SKIP $name: mricron-data is not installed"; exit 0; }
out=${VOLPAINT_GUI_OUT:-build/gui-test}-desktop
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)
# Sessions, the recent list and GTK's settings stay inside the test's folder.
export XDG_DATA_HOME="$out/xdg" XDG_CONFIG_HOME="$out/config" NO_AT_BRIDGE=1 GSETTINGS_BACKEND=memory
trainer= xvfb=
trap 'stop_watching "$trainer"' EXIT
keys() { xdotool keydown "$1" keydown "$2" sleep 0.25 keyup "$2" keyup "$1"; }  # ImGui needs a held key
repo=$(pwd)
trainer_bin=$repo/build/bin/volpaint-trainer
start_xvfb "$out/xvfb.log" || fail "Xvfb did not start"

# 1. File > Open (Ctrl+O): GTK's chooser appears; a path typed into it opens ch2bet; the recent
#    list names it. The chooser has no window manager to focus it, so xdotool does.
(cd "$out" && "$trainer_bin" --volume "$templates/ch2.nii.gz" --exit-after 40 \
  --screenshot "$out/opened.png" >"$out/open.log" 2>&1) &
trainer=$!
wait_for_line "$out/open.log" "^ui scale" 30 || fail "the window did not start: $(tail -3 "$out/open.log")"
sleep 2
keys ctrl o
dialog=$(find_window "Open a volume" 20)
[ -n "$dialog" ] || fail "Ctrl+O showed no chooser"
sleep 1.5
import -window root "$out/open_dialog.png"
xdotool windowfocus --sync "$dialog" sleep 0.3 key ctrl+l sleep 0.3
xdotool type --delay 15 "$templates/ch2bet.nii.gz"
xdotool sleep 0.5 key Return
wait_for_line "$out/open.log" "^opened $templates/ch2bet.nii.gz" 30 ||
  fail "the chosen volume did not open: $(grep -v dconf "$out/open.log" | tail -3)"
# Drag and drop: a file dropped on the window opens (tests/gui/xdnd_drop.py speaks XDND as a
# file manager does).
sleep 1
window=$(find_window "volpaint trainer" 10)
"$python" tests/gui/xdnd_drop.py "$window" 600 400 "$templates/ch2better.nii.gz" ||
  fail "the drop was not taken"
wait_for_line "$out/open.log" "^opened $templates/ch2better.nii.gz" 30 ||
  fail "the dropped volume did not open: $(grep -v dconf "$out/open.log" | tail -3)"
keys ctrl q  # quits, saving the new volume's session
wait "$trainer" || fail "the trainer did not quit cleanly on Ctrl+Q"; trainer=
grep -q "ch2bet.nii.gz" "$XDG_DATA_HOME/volpaint/recent.json" || fail "recent.json does not list ch2bet"
[ "$(ls "$XDG_DATA_HOME/volpaint/sessions" | wc -l)" -eq 3 ] || fail "expected one session per volume"

# 2. The view comes back: five wheel notches on the axial slicer move its slice; the next start
#    from the same session restores it. F1 meanwhile shows the keys-and-mouse overlay.
session="$out/view.vps"
"$trainer_bin" --volume "$templates/ch2.nii.gz" --session "$session" --exit-after 8 \
  --print-layout --autosave-seconds 0 >"$out/view1.log" 2>&1 &
trainer=$!
wait_for_line "$out/view1.log" "layout slicer 2" 30 || fail "no slicer layout printed"
read -r _ _ _ _ slice _ x0 y0 x1 y1 _ <<<"$(grep "layout slicer 2" "$out/view1.log" | tail -1)"
xdotool mousemove "$(awk "BEGIN {print int(($x0 + $x1) / 2)}")" "$(awk "BEGIN {print int(($y0 + $y1) / 2)}")" sleep 0.3
for _ in 1 2 3 4 5; do xdotool click 4 sleep 0.15; done
xdotool keydown F1 sleep 0.25 keyup F1 sleep 1  # the keys-and-mouse overlay, photographed
import -window root "$out/help_overlay.png"
wait "$trainer"; trainer=
"$trainer_bin" --volume "$templates/ch2.nii.gz" --session "$session" --exit-after 3 \
  --autosave-seconds 0 >"$out/view2.log" 2>&1 || fail "second start failed"
restored=$(grep "^view restored" "$out/view2.log")
[ -n "$restored" ] || fail "the view was not restored"
axial=$(awk '{print $6}' <<<"${restored//,/}")
[ "$axial" -eq $((slice + 5)) ] || fail "axial slice restored as $axial, left at $((slice + 5)): $restored"

# 3. Export (Ctrl+E): GTK's Save chooser asks for the folder and base name (a name typed into
#    it), then the background job writes; its progress window is photographed mid-export (by
#    the trainer itself, a third into the job: the export takes well under a second), the files
#    appear, and the frame log marks the frames drawn meanwhile. A second export to the same
#    name asks before overwriting, and once told to, removes the earlier export's stale files
#    (a material since gone, a slice since moved) but no file of anyone else's. File > Export
#    weights... writes the weights file through its own chooser.
(cd "$out" && "$trainer_bin" --volume "$templates/ch2.nii.gz" --session "$out/export.vps" \
  --strokes "$repo/scripts/strokes/colin27_brain.json" --exit-after 50 --frame-log "$out/frames.txt" \
  --autosave-seconds 0 --print-layout --job-screenshot "$out/export_progress.png" >"$out/export.log" 2>&1) &
trainer=$!
wait_for_line "$out/export.log" "^ui scale" 30 || fail "the window did not start"
sleep 5
export_dialog() {  # SCREENSHOT [NAME]: photographs the Save chooser, types NAME if given, saves
  local dialog
  dialog=$(find_window "Export results" 20)
  [ -n "$dialog" ] || fail "Ctrl+E showed no Save chooser"
  sleep 1.5
  import -window root "$out/$1"
  xdotool windowfocus --sync "$dialog" sleep 0.3
  [ -z "${2:-}" ] || { xdotool key ctrl+a; xdotool type --delay 15 "$2"; }  # type eats what follows
  xdotool sleep 0.5 key Return
}
keys ctrl e
export_dialog export_dialog.png colin
wait_for_line "$out/export.log" "^exporting colin" 10 || fail "the chooser started no export"
wait_for_line "$out/export.log" "^exported colin" 60 || fail "the export did not finish: $(tail -3 "$out/export.log")"
[ -s "$out/export_progress.png" ] || fail "no screenshot of the export's progress window"
for f in colin-probability.nii.gz colin-labels.nii.gz colin-labels_itksnap.txt; do
  [ -s "$out/$f" ] || fail "$f not written"
done
[ "$(ls "$out/colin-slices" 2>/dev/null | wc -l)" -eq 3 ] || fail "colin-slices/ should hold the 3 slices shown"
# As an export with a second material, since removed, and another slice would have left them.
touch "$out/colin-probability-scalp.nii.gz" "$out/colin-slices/scalp_axis2_90.png" \
  "$out/colin-slices/brain_axis0_1.png" "$out/colin-slices/notes.txt"
before=$(stat -c %Y.%s "$out/colin-labels.nii.gz")
sleep 1
keys ctrl e
export_dialog export_dialog_again.png  # the chooser proposes the last name: colin
sleep 1.5
read -r _ _ _ ox oy <<<"$(grep "layout widget export_overwrite" "$out/export.log" | tail -1)"
[ -n "${ox:-}" ] || fail "exporting to an existing name asked nothing: $(tail -3 "$out/export.log")"
import -window root "$out/export_overwrite.png"
[ "$(stat -c %Y.%s "$out/colin-labels.nii.gz")" = "$before" ] || fail "the labels were overwritten before the answer"
xdotool mousemove "$ox" "$oy" sleep 0.3 mousedown 1 sleep 0.2 mouseup 1
wait_for_line "$out/export.log" "^exported colin.*removed 3 file(s) of an earlier export" 60 ||
  fail "the second export did not remove the stale files: $(grep '^exported' "$out/export.log" | tail -1)"
for f in colin-probability-scalp.nii.gz colin-slices/scalp_axis2_90.png colin-slices/brain_axis0_1.png; do
  [ ! -e "$out/$f" ] || fail "stale $f left behind"
done
[ -e "$out/colin-slices/notes.txt" ] || fail "a file not of the export's naming was removed"
# File > Export weights...: its own Save chooser, proposing ch2-weights.json here.
xdotool mousemove 23 10 sleep 0.2 mousedown 1 sleep 0.2 mouseup 1 sleep 0.5
read -r _ _ _ wx wy <<<"$(grep "layout widget export_weights" "$out/export.log" | tail -1)"
[ -n "${wx:-}" ] || fail "the File menu shows no 'Export weights...'"
xdotool mousemove "$wx" "$wy" sleep 0.3 mousedown 1 sleep 0.2 mouseup 1
dialog=$(find_window "Export weights" 20)
[ -n "$dialog" ] || fail "'Export weights...' showed no Save chooser"
sleep 1
xdotool windowfocus --sync "$dialog" sleep 0.5 key Return
wait_for_line "$out/export.log" "^wrote $out/ch2-weights.json" 20 || fail "no weights written: $(tail -3 "$out/export.log")"
grep -q '"volpaint-weights/1"' "$out/ch2-weights.json" || fail "ch2-weights.json is not a volpaint-weights/1 file"
wait "$trainer"; trainer=  # the frame log is written on quitting
[ "$(awk '$4 == 1' "$out/frames.txt" | wc -l)" -gt 0 ] || fail "no frame was drawn during the export"
# The frame that started a job also held the Save chooser open: counted from the next one on.
awk 'prev && $4 == 1 {n++; if ($1 > m) m = $1} {prev = $4} END {printf "frames during export %d, slowest %.1f ms\n", n, m}' "$out/frames.txt"
kill "$xvfb"; wait "$xvfb" 2>/dev/null; xvfb=

# 4. Layouts: 800x600 at scale 1, 2560x1440 at a HiDPI scale of 2 (Xft.dpi 192, as a desktop sets it).
XVFB_SCREEN=800x600x24 start_xvfb "$out/xvfb-small.log" || fail "Xvfb 800x600 did not start"
"$trainer_bin" --volume "$templates/ch2.nii.gz" --session "$out/layout.vps" --size 800x600 \
  --strokes scripts/strokes/colin27_brain.json --exit-after 6 --screenshot "$out/layout_800x600.png" \
  >"$out/small.log" 2>&1 || fail "800x600 run failed"
kill "$xvfb"; wait "$xvfb" 2>/dev/null; xvfb=
XVFB_SCREEN=2560x1440x24 start_xvfb "$out/xvfb-big.log" || fail "Xvfb 2560x1440 did not start"
echo "Xft.dpi: 192" | xrdb -nocpp -merge
"$trainer_bin" --volume "$templates/ch2.nii.gz" --session "$out/layout.vps" --size 2560x1440 \
  --exit-after 6 --screenshot "$out/layout_2560x1440.png" >"$out/big.log" 2>&1 || fail "2560x1440 run failed"
grep -q "^ui scale 2.00" "$out/big.log" || fail "Xft.dpi 192 did not give scale 2: $(grep 'ui scale' "$out/big.log")"
echo "PASS $name (screenshots: $out/open_dialog.png, help_overlay.png, export_dialog.png, export_overwrite.png, export_progress.png, layout_800x600.png, layout_2560x1440.png)"
