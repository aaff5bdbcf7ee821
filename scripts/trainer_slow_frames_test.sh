#!/usr/bin/env bash
# The trainer window at five frames a second (--debug-frame-sleep-ms 200), driven with real X
# events: a release and the next press inside one frame stay two drags (no line painted between
# them), a Ctrl+S tap shorter than a frame saves, three wheel clicks inside one frame step three
# slices and that view change is saved on quit, and a Ctrl+Q tap a second after them quits.
# Prints PASS or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=trainer_slow_frames
source scripts/slicer_screen.sh
slicer_test_or_skip "$name"
out=${VOLPAINT_GUI_OUT:-build/gui-test}/slow_frames
rm -rf "$out"; mkdir -p "$out"
trainer= xvfb=
trap 'stop_watching "$trainer"' EXIT
start_xvfb "$out/xvfb.log" || { echo "FAIL $name: Xvfb did not start: $(tail -2 "$out/xvfb.log")"; exit 1; }
build/bin/volpaint-trainer --volume "$volume" --session "$out/session.vps" --exit-after 60 \
  --print-layout --autosave-seconds 0 --3d-view off --debug-frame-sleep-ms 200 \
  >"$out/trainer.log" 2>&1 &
trainer=$!
started=$SECONDS
for _ in $(seq 200); do grep -q "layout slicer 2" "$out/trainer.log" && break; sleep 0.1; done
sleep 2  # the first (slow) frames
read_slicer_layout "$out/trainer.log" || { echo "FAIL $name: the window never drew its slicers"; cat "$out/trainer.log"; exit 1; }
read -r ax ay <<<"$(screen 60 100)"; read -r bx by <<<"$(screen 80 100)"
read -r cx cy <<<"$(screen 100 140)"; read -r dx dy <<<"$(screen 120 140)"
# Drag one, moving in small steps several to a frame; its release, the jump to drag two and its
# press all inside a few milliseconds, far less than one 200 ms frame.
xdotool mousemove "$ax" "$ay" sleep 0.6 mousedown 1
for t in 1 2 3 4 5 6 7 8 9 10; do xdotool mousemove $((ax + (bx - ax) * t / 10)) "$ay" sleep 0.05; done
xdotool mouseup 1 mousemove "$cx" "$cy" mousedown 1
for t in 1 2 3 4 5 6 7 8 9 10; do xdotool mousemove $((cx + (dx - cx) * t / 10)) "$cy" sleep 0.05; done
xdotool mouseup 1 sleep 1
[ -e "$out/session.vps" ] && { echo "FAIL $name: the session was written before Ctrl+S (autosave is off)"; exit 1; }
xdotool key ctrl+s  # press and release within milliseconds
for _ in $(seq 150); do [ -e "$out/session.vps" ] && break; sleep 0.1; done
[ -e "$out/session.vps" ] || { echo "FAIL $name: a Ctrl+S tap at 5 frames a second did not save"; exit 1; }
cp "$out/session.vps" "$out/saved_by_ctrl_s.vps"
# A view change alone (the wheel scrolls the axial slice) must make quitting save again; three
# clicks 10 ms apart fall inside one 200 ms frame and must each step a slice.
xdotool mousemove "$ax" "$ay" sleep 0.5 click --repeat 3 --delay 10 4 sleep 1
xdotool key ctrl+q
# Quitting saves the session (fsync) and joins the training thread: on a loaded machine that
# takes seconds. Anything before --exit-after's 60 s was the Ctrl+Q.
for _ in $(seq 300); do kill -0 "$trainer" 2>/dev/null || break; sleep 0.1; done
kill -0 "$trainer" 2>/dev/null &&
  { echo "FAIL $name: a Ctrl+Q tap at 5 frames a second did not quit within 30 s"; tail -5 "$out/trainer.log"; exit 1; }
wait "$trainer"; status=$?; trainer=
[ $status -eq 0 ] || { echo "FAIL $name: trainer exited with $status"; tail -20 "$out/trainer.log"; exit 1; }
python3 - "$out/saved_by_ctrl_s.vps" "$slice" "$out/session.vps" <<'EOF' || { echo "FAIL $name"; exit 1; }
import json, struct, sys
def document(path):
    data = open(path, "rb").read()
    size, _ = struct.unpack_from("<QQ", data, 8)
    return json.loads(data[28:28 + size])
saved, final = document(sys.argv[1]), document(sys.argv[3])
material = saved["materials"][-1]
strokes, ends = material["strokes"], material["action_ends"]
slice_ = int(sys.argv[2])
dabs = [s["center"][:2] for s in strokes if s["axis"] == 2 and s["center"][2] == slice_]
problems = []
if len(ends) != 2:
    problems.append(f"{len(ends)} drags recorded, want 2 (action_ends {ends})")
for u, v in [(60, 100), (80, 100), (100, 140), (120, 140)]:
    if not any(abs(a - u) <= 3 and abs(b - v) <= 3 for a, b in dabs):
        problems.append(f"no dab near voxel ({u}, {v})")
# The straight line from drag one's end to drag two's start: painted only if they merged.
between = [(a, b) for a, b in dabs if 84 <= a <= 96 and 104 <= b <= 136]
if between:
    problems.append(f"{len(between)} dabs between the drags, e.g. {between[:3]}")
before, after = saved["view"]["cursor"][2], final["view"]["cursor"][2]
if after != before + 3:
    problems.append(f"three wheel clicks in one frame, then quit: slice {before} then {after}, "
                    f"want {before + 3}")
for p in problems:
    print("check:", p)
print(f"{len(dabs)} dabs in {len(ends)} drags")
sys.exit(1 if problems else 0)
EOF
echo "PASS $name (quit $((SECONDS - started)) s after start, before --exit-after 60)"
