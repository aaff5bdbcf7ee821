#!/usr/bin/env bash
# Hostile stroke files and sessions, made here (the largest 20 MB, removed at the end), against
# the trainer's bounds: ten materials, 20 MB of '[', too many strokes, more painted voxels than a
# material may have, a session of 300 materials, one of 20 MB of '[', one of another volume's
# size, zoom and pan far out of range, and the "add material" button at the limit. Each refusal
# must name the file and the reason, exit non-zero, and stay within the peak RSS (GNU time's %M)
# and wall time written beside it: measured on a 2-core machine shared with compiles, the bounds
# allow about three times that. Sessions are read by the window's start-up, under Xvfb, through
# script(1) so that stderr is a terminal and the failure shows no dialog. Prints PASS or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=limits
source scripts/xvfb.sh
skip_without "$name" python3 script Xvfb xdotool
[ -x /usr/bin/time ] || { echo "SKIP $name: GNU time is not installed (scripts/setup.sh installs it)"; exit 0; }
out=${VOLPAINT_GUI_OUT:-build/gui-test}/limits
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)
export XDG_DATA_HOME="$out/xdg" XDG_CONFIG_HOME="$out/config" NO_AT_BRIDGE=1 GSETTINGS_BACKEND=memory
trainer_bin=$PWD/build/bin/volpaint-trainer
trainer= xvfb=
trap 'stop_watching "$trainer"; rm -f "$out"/*.big' EXIT

# A 32^3 uint8 ramp as raw voxels with its sidecar, and a 256 x 256 x 130 one: 8.5 M
# voxels, just over the 8 388 608 a material may have painted.
python3 - "$out" <<'EOF'
import json, sys
out = sys.argv[1]
open(f"{out}/small.raw", "wb").write(bytes((x + y + z) % 256 for z in range(32) for y in range(32) for x in range(32)))
open(f"{out}/wide.raw", "wb").write(bytes(range(256)) * (256 * 130))
for name, dims in (("small", [32, 32, 32]), ("wide", [256, 256, 130])):
    json.dump({"format": "volpaint-raw/1", "file": f"{name}.raw", "dims": dims, "datatype": "uint8",
               "endianness": "little", "spacing": [1, 1, 1], "channels": 1},
              open(f"{out}/{name}.raw.json", "w"))
def strokes(path, task, strokes):
    json.dump({"format": "volpaint-strokes/1", "task": task, "strokes": strokes}, open(path, "w"))
disk = lambda c, paint: {"axis": 2, "center": c, "radius": 3, "paint": paint}
for i in range(10):
    strokes(f"{out}/m{i}.json", f"m{i}", [disk([16, 16, 16], "material"), disk([4, 4, 16], "background")])
strokes(f"{out}/many.json", "many", [disk([16, 16, 16], "material")] * 140000)
strokes(f"{out}/slices.json", "slices", [{"axis": 2, "center": [128, 128, z], "radius": 256,
                                          "paint": "material"} for z in range(130)])
EOF
head -c 20000000 /dev/zero | tr '\0' '[' >"$out/brackets.big"

# refused LABEL MAX_MB MAX_S EXPECTED COMMAND...: runs COMMAND under GNU time with a terminal,
# and fails unless it exits non-zero, says EXPECTED, and peaks under MAX_MB in under MAX_S.
refused() {
  local label=$1 max_mb=$2 max_s=$3 expected=$4 status kb s
  shift 4
  script -qec "/usr/bin/time -f '%M %e' -o '$out/$label.time' $*" /dev/null >"$out/$label.log" 2>&1
  status=$?
  read -r kb s <<<"$(tail -1 "$out/$label.time")"  # after "Command exited with ..."
  [ "$status" -ne 0 ] || fail "$label: exit status 0; $(tail -3 "$out/$label.log")"
  grep -qF -- "$expected" "$out/$label.log" || fail "$label: no '$expected' in: $(tail -3 "$out/$label.log")"
  [ $((kb / 1024)) -lt "$max_mb" ] || fail "$label: peak RSS $((kb / 1024)) MB, bound $max_mb MB"
  awk -v s="$s" -v m="$max_s" 'BEGIN {exit !(s < m)}' || fail "$label: $s s, bound $max_s s"
  summary+=" $label=$((kb / 1024))MB/${s}s"
}
summary=
headless="$trainer_bin --headless --train-seconds 0.2 --volume"
small="$out/small.raw"

# Stroke files (headless). Measured (peak RSS, wall): 50 MB 0.5 s; 79 MB 0.9 s; 50 MB 0.6 s;
# 145 MB 2.2 s; 120 MB 1.5 s. Before these bounds 20 MB of '[' took 1.67 GB.
refused ten_materials 150 10 "m9.json: starts material 'm9', the 10th; at most 9 materials" \
  "$headless $small $(for i in $(seq 0 9); do printf -- '--strokes %s ' "$out/m$i.json"; done)"
refused brackets_strokes 250 10 "brackets.big': larger than the limit of 16777216 bytes" \
  "$headless $small --strokes $out/brackets.big"
head -c 100000 "$out/brackets.big" >"$out/deep.json"
refused deep_strokes 150 10 "deep.json': JSON nests deeper than the limit of 32 levels" \
  "$headless $small --strokes $out/deep.json"
refused many_strokes 450 20 "many.json': 140000 strokes, more than the 131072 a file may hold" \
  "$headless $small --strokes $out/many.json"
refused painted_voxels 360 20 "slices.json: material 'slices' would have 8519680 painted voxels, more than the 8388608" \
  "$headless $out/wide.raw --strokes $out/slices.json"

# Sessions (the window's start-up reads them). A real session of the small volume first. The
# screen is tall enough for the Materials section of nine materials to show its last button.
XVFB_SCREEN=1280x1600x24
start_xvfb "$out/xvfb.log" || fail "Xvfb did not start"
"$trainer_bin" --volume "$small" --session "$out/base.vps" --strokes "$out/m0.json" --exit-after 2 \
  --autosave-seconds 0 --3d-view off >"$out/base.log" 2>&1 || fail "the first window run failed: $(tail -3 "$out/base.log")"
[ -s "$out/base.vps" ] || fail "the first window run saved no session"
python3 - "$out" <<'EOF' || fail "could not write the hostile sessions"
import copy, json, struct, sys, zlib
out = sys.argv[1]
data = open(f"{out}/base.vps", "rb").read()
size, block_size = struct.unpack_from("<QQ", data, 8)
doc, block = json.loads(data[28:28 + size]), data[28 + size:]
def write(name, document, block=b""):
    text = document if isinstance(document, bytes) else json.dumps(document).encode()
    body = text + block
    open(f"{out}/{name}", "wb").write(b"VPSESS01" + struct.pack("<QQI", len(text), len(block), zlib.crc32(body)) + body)
live = doc["materials"][-1]
live["weights"] = None
def with_materials(n):
    d = copy.deepcopy(doc)
    d["materials"] = [dict(copy.deepcopy(live), id=i, name=f"m{i}", frozen=i + 1 < n) for i in range(n)]
    return d
write("300.vps", with_materials(300))
write("nine.vps", with_materials(9))
write("brackets.vps.big", b"[" * 20000000)
other = copy.deepcopy(doc); other["volume"]["dims"] = [32, 32, 33]; other["volume"]["hash"] = ""
write("other_size.vps", other, block)
far = copy.deepcopy(doc)
far["view"]["slicers"] = [{"zoom": 1e30, "pan": [1e30, -1e30]}] * 3
write("far.vps", far, block)
EOF
window="$trainer_bin --3d-view off --autosave-seconds 0 --exit-after 20 --volume $small --session"
# Measured: 52 MB 0.3 s; 66 MB 0.5 s; 50 MB 0.4 s. Before, 300 materials took 10.9 GB and 20 MB
# of '[' 1.65 GB.
refused session_300 160 15 "300.vps: bad session document: field 'materials': 300 materials; at most 9 materials" \
  "$window $out/300.vps"
refused brackets_session 200 15 "brackets.vps.big: session document refused: JSON of 20000000 bytes exceeds the limit of 16777216" \
  "$window $out/brackets.vps.big"
refused other_size 160 15 "other_size.vps: session was painted on a volume of 32x32x33 voxels" \
  "$window $out/other_size.vps"

# Zoom and pan far out of range load clamped to what the window allows.
$window "$out/far.vps" --exit-after 3 >"$out/far.log" 2>&1 || fail "far.vps: $(tail -3 "$out/far.log")"
grep -q "zoom 12.00 12.00 12.00, pan 16384,-16384 16384,-16384 16384,-16384" "$out/far.log" ||
  fail "zoom and pan not clamped: $(grep 'view restored' "$out/far.log")"

# Nine materials: "freeze live, add material" is disabled, says why on hover, and a click adds
# nothing.
cp "$out/nine.vps" "$out/nine_kept.vps"
$window "$out/nine.vps" --print-layout --size 1280x1600 >"$out/nine.log" 2>&1 &
trainer=$!
for _ in $(seq 300); do grep -q "layout widget add_material" "$out/nine.log" && break; sleep 0.1; done
read -r _ _ _ bx by <<<"$(grep "layout widget add_material" "$out/nine.log" | tail -1)"
[ -n "${by:-}" ] || fail "the window printed no add_material button: $(tail -3 "$out/nine.log")"
xdotool mousemove "$bx" "$by" sleep 1 click 1 sleep 1 key ctrl+s sleep 1 key ctrl+q
for _ in $(seq 300); do kill -0 "$trainer" 2>/dev/null || break; sleep 0.1; done
wait "$trainer"; trainer=
grep -q "layout message cannot add a material: at most 9 materials (a renderer bakes 8 frozen ones" "$out/nine.log" ||
  fail "hovering the disabled button said nothing: $(grep 'layout message' "$out/nine.log")"
python3 - "$out/nine.vps" <<'EOF' || fail "the click on the disabled button changed the materials"
import json, struct, sys
data = open(sys.argv[1], "rb").read()
size, _ = struct.unpack_from("<QQ", data, 8)
assert len(json.loads(data[28:28 + size])["materials"]) == 9
EOF
echo "PASS $name:$summary"
