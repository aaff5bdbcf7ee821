#!/usr/bin/env bash
# The trainer started as the desktop menu starts it (Exec=volpaint-trainer %f: a display, stderr
# going nowhere a person sees) on a file it cannot read: the error shows in a dialog as well as on
# stderr; closing the dialog ends the program with a non-zero status. From a terminal the same
# failure shows no dialog. Under Xvfb. Prints PASS or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=trainer_startup_error
source scripts/xvfb.sh
skip_without "$name" Xvfb xdotool import script
out=${VOLPAINT_GUI_OUT:-build/gui-test}/startup_error
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)
export XDG_DATA_HOME="$out/xdg" XDG_CONFIG_HOME="$out/config" NO_AT_BRIDGE=1 GSETTINGS_BACKEND=memory
trainer= xvfb=
trap 'stop_watching "$trainer"' EXIT
start_xvfb "$out/xvfb.log" || fail "Xvfb did not start"
echo "not a volume" >"$out/broken.nii"

build/bin/volpaint-trainer "$out/broken.nii" >"$out/stdout.txt" 2>"$out/stderr.txt" &
trainer=$!
dialog=$(find_window "could not start" 20)
[ -n "$dialog" ] || fail "no dialog appeared; stderr: $(tail -2 "$out/stderr.txt")"
title=$(xdotool getwindowname "$dialog")
[[ "$title" == *broken.nii* ]] || fail "the dialog does not name the file: '$title'"
grep -q "broken.nii" "$out/stderr.txt" || fail "the error did not go to stderr too: $(cat "$out/stderr.txt")"
sleep 1
import -window root "$out/dialog.png"
kill -0 "$trainer" 2>/dev/null || fail "the trainer exited with the dialog still open"
xdotool windowfocus --sync "$dialog" sleep 0.3 key Escape
for _ in $(seq 100); do kill -0 "$trainer" 2>/dev/null || break; sleep 0.1; done
kill -0 "$trainer" 2>/dev/null && fail "closing the dialog did not end the trainer"
wait "$trainer"; status=$?; trainer=
[ "$status" -ne 0 ] || fail "the failed start exited with status 0"

# From a terminal (script gives it one): the message on stderr, no dialog, the same status.
timeout 20 script -qec "build/bin/volpaint-trainer '$out/broken.nii'" /dev/null >"$out/terminal.txt" 2>&1
status=$?
[ "$status" -ne 0 ] && [ "$status" -ne 124 ] || fail "from a terminal: status $status (124: it waited on a dialog)"
grep -q "broken.nii" "$out/terminal.txt" || fail "from a terminal: no message: $(cat "$out/terminal.txt")"
echo "PASS $name (screenshot: $out/dialog.png, title: $title)"
