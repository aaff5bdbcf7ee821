#!/usr/bin/env bash
# Sample store: peak RSS and wall time of Colin27 painted whole (181 disks), bytes per painted voxel.
# Paints every voxel of Colin27 (181 sagittal disks of the largest legal radius, half material,
# half not) headless with 1 s of training, and the same head with one small disk; the difference
# in peak RSS (GNU time's %M) over the difference in painted voxels is what a painted voxel
# costs: its training sample in the engine and in the trainer, its undo record, its paint.
set -euo pipefail
cd "$(dirname "$0")/.."
volume=/usr/share/mricron/templates/ch2.nii.gz
[ -f "$volume" ] || { echo "bench samples: $volume missing (scripts/setup.sh installs mricron-data)" >&2; exit 1; }
out=build/bench/samples
mkdir -p "$out"
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
def write(name, strokes):
    json.dump({"format": "volpaint-strokes/1", "task": "head", "strokes": strokes}, open(f"{out}/{name}", "w"))
write("all.json", [{"axis": 0, "center": [x, 108, 90], "radius": 217,
                    "paint": "material" if x < 90 else "background"} for x in range(181)])
write("one.json", [{"axis": 0, "center": [60, 108, 90], "radius": 3, "paint": "material"},
                   {"axis": 0, "center": [120, 108, 90], "radius": 3, "paint": "background"}])
PY
run() {  # run NAME: peak RSS (KB) and wall seconds of the headless run on NAME.json
  /usr/bin/time -f "%M %e" -o "$out/$1.time" build/bin/volpaint-trainer --headless --volume "$volume" \
    --strokes "$out/$1.json" --train-seconds 1 >"$out/$1.log" 2>&1 ||
    { echo "bench samples: the run on $1.json failed:" >&2; tail -5 "$out/$1.log" >&2; exit 1; }
  cat "$out/$1.time"
}
read -r one_kb _ <<<"$(run one)"
read -r all_kb all_s <<<"$(run all)"
voxels=$((181 * 217 * 181))
echo "figure samples_181_disks_peak_rss_mb $((all_kb / 1024)) MB"
echo "figure samples_181_disks_wall_s $all_s s"
echo "figure samples_bytes_per_voxel $(((all_kb - one_kb) * 1024 / voxels)) B"
