#!/usr/bin/env bash
# The panel's "Serve to renderers" toggle and its message line, under Xvfb with real clicks
# (xdotool): off at start, volpaint-probe is refused; with the port taken by another program a
# click says why and leaves it off; then a click turns it on and the probe receives the scene and
# weights with the token the panel names; a click turns it off and the probe is refused again. All
# the while the Paint header stays where it was, though messages came and went (they live in the
# footer). Then a start with --serve: on from the first frame. Prints PASS or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=trainer_serve
source scripts/slicer_screen.sh
slicer_test_or_skip "$name" import
out=${VOLPAINT_GUI_OUT:-build/gui-test}/serve
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)
# The test's folder as home: the message line shows the session saved in "~/session.vps".
export HOME="$out" XDG_DATA_HOME="$out/xdg" XDG_CONFIG_HOME="$out/config"
trainer= xvfb= holder=
trap 'stop_watching "$trainer" "$holder"' EXIT
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
echo s3cret-token >"$out/token"
probe() { build/bin/volpaint-probe "127.0.0.1:$port" --token-file "$out/token" --timeout "$1" >"$out/probe.txt" 2>&1; }
# Taller than the default screen, so the whole panel (the Server section at its foot) shows.
export XVFB_SCREEN=1280x1000x24
start_xvfb "$out/xvfb.log" || fail "Xvfb did not start: $(tail -2 "$out/xvfb.log")"
build/bin/volpaint-trainer --volume "$volume" --session "$out/session.vps" --size 1280x1000 \
  --strokes scripts/strokes/colin27_brain.json --listen "127.0.0.1:$port" --token-file "$out/token" \
  --print-layout --autosave-seconds 0 --3d-view off --exit-after 60 \
  >"$out/trainer.log" 2>&1 &
trainer=$!
wait_for_line "$out/trainer.log" "layout widget serve_toggle" 30 || fail "no layout for the toggle: $(tail -3 "$out/trainer.log")"
read -r _ _ _ tx ty <<<"$(grep "layout widget serve_toggle" "$out/trainer.log" | tail -1)"
[ "$ty" -lt 1000 ] || fail "the toggle is below the screen (y $ty)"
click() { xdotool mousemove "$1" "$2" sleep 0.3 mousedown 1 sleep 0.2 mouseup 1 sleep 0.3; }

refused() {  # WHEN: the probe must find nothing listening
  probe 1 && fail "a probe connected $1"
  grep -q "Connection refused" "$out/probe.txt" || fail "$1, the probe was not refused: $(tail -2 "$out/probe.txt")"
}
refused "before serving was switched on"

# The port taken by another program: the click says why and the toggle stays off.
python3 -c 'import socket, sys, time
s = socket.socket(); s.bind(("127.0.0.1", int(sys.argv[1]))); s.listen(1)
print("listening", flush=True); time.sleep(60)' "$port" >"$out/holder.txt" 2>&1 &
holder=$!
wait_for_line "$out/holder.txt" "^listening" 10 || fail "could not take port $port for the test: $(cat "$out/holder.txt")"
click "$tx" "$ty"
wait_for_line "$out/trainer.log" "not serving: .*$port" 10 || fail "a taken port gave no message: $(tail -3 "$out/trainer.log")"
sleep 0.5
import -window root "$out/port_taken.png"
kill "$holder"; wait "$holder" 2>/dev/null; holder=
sleep 0.5
refused "after the refused start"

# Off after the refusal: a click turns it on, the probe gets weights; another turns it off.
click "$tx" "$ty"
wait_for_line "$out/trainer.log" "^serving on 127.0.0.1:$port" 10 || fail "the click did not start serving: $(tail -3 "$out/trainer.log")"
grep -q -- "--connect 127.0.0.1:$port --token-file" "$out/trainer.log" || fail "the renderer command names no token file: $(grep '^serving on' "$out/trainer.log")"
probe 10 || fail "the probe got no weights while serving: $(tail -3 "$out/probe.txt")"
grep -q weights_generation "$out/probe.txt" || fail "the probe printed no weights"
sleep 0.5
import -window root "$out/serving.png"
click "$tx" "$ty"
wait_for_line "$out/trainer.log" "^stopped serving" 10 || fail "the second click did not stop serving"
sleep 0.5
refused "after serving was switched off"
xdotool key ctrl+s  # one more message, with a path in it
for _ in $(seq 100); do [ -e "$out/session.vps" ] && break; sleep 0.1; done
sleep 1
import -window root "$out/saved.png"
[ "$(grep -c "layout widget paint_header" "$out/trainer.log")" -eq 1 ] ||
  fail "the Paint header moved as messages came: $(grep "layout widget paint_header" "$out/trainer.log" | tr '\n' ';')"
xdotool key ctrl+q
wait "$trainer"; status=$?; trainer=
[ $status -eq 0 ] || fail "the trainer exited with $status after Ctrl+Q"

# --serve: serving from the start, the toggle on; with TLS (on even on loopback) the command the
# panel offers carries the fingerprint, and the probe connects with exactly its flags.
build/bin/volpaint-trainer --volume "$volume" --session "$out/serve.vps" --size 1280x1000 --serve \
  --strokes scripts/strokes/colin27_brain.json --listen "127.0.0.1:$port" --token-file "$out/token" \
  --tls on --tls-dir "$out/tls" --autosave-seconds 0 --3d-view off --exit-after 15 \
  --screenshot "$out/started_serving.png" >"$out/serve.log" 2>&1 &
trainer=$!
wait_for_line "$out/serve.log" "^serving on 127.0.0.1:$port" 30 || fail "--serve did not serve: $(tail -3 "$out/serve.log")"
flags=$(sed -n "s|^serving on 127.0.0.1:$port: volpaint-renderer --connect 127.0.0.1:$port ||p" "$out/serve.log")
[[ "$flags" == *"--tls on --tls-fingerprint SHA256:"* ]] || fail "the renderer command lacks the TLS flags: '$flags'"
# shellcheck disable=SC2086  # the command's own words
build/bin/volpaint-probe "127.0.0.1:$port" ${flags//\~\//$HOME/} --timeout 10 >"$out/probe.txt" 2>&1 ||
  fail "the probe with the panel's flags ($flags) got no weights: $(tail -3 "$out/probe.txt")"
wait "$trainer"; status=$?; trainer=
[ $status -eq 0 ] || fail "the --serve run exited with $status"
echo "PASS $name (screenshots: $out/port_taken.png, serving.png, saved.png, started_serving.png)"
