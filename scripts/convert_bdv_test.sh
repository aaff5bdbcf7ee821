#!/usr/bin/env bash
# volpaint-trainer --convert-to-bdv as a person runs it: a 512^3 uint16 .nii.gz (nibabel writes
# it) becomes BigDataViewer's XML + HDF5 pyramid; a run killed (SIGKILL) while it writes
# leaves no file under the final names, and running it again continues (its progress starts past
# zero) to the same .h5 bytes as an uninterrupted run; under a memory budget below its voxels the
# file is inflated front to back instead of loaded whole, to the same voxels at every level; h5py finds the
# pyramid well made (levels the 2x2x2 means, dims, resolutions, subdivisions). Prints PASS, or
# SKIP without nibabel/h5py.
set -uo pipefail
cd "$(dirname "$0")/.."
name=convert_bdv
python=/usr/bin/python3
$python -c 'import nibabel, h5py' 2>/dev/null || { echo "SKIP $name: /usr/bin/python3 lacks nibabel or h5py"; exit 0; }
fail() { echo "FAIL $name: $*"; exit 1; }
out=build/convert-bdv-test
rm -rf "$out"; mkdir -p "$out/whole" "$out/cut" "$out/streamed"
$python - "$out/volume.nii" <<'PY' || fail "nibabel could not write the volume"
import sys
import nibabel as nib
import numpy as np
n = np.arange(512, dtype=np.uint32)
data = (n[:, None, None] * 131 + n[None, :, None] * 71 + n[None, None, :] * 29) % 4096  # x, y, z
nib.save(nib.Nifti1Image(data.astype(np.uint16), np.diag([0.5, 0.5, 0.8, 1])), sys.argv[1])
PY
gzip -1 "$out/volume.nii" || fail "gzip failed"
trainer=build/bin/volpaint-trainer
start=$(date +%s.%N)
$trainer --convert-to-bdv "$out/volume.nii.gz" --output "$out/whole/v.xml" >"$out/whole.log" 2>&1 ||
  fail "the uninterrupted conversion failed: $(tail -2 "$out/whole.log")"
seconds=$(echo "$(date +%s.%N) - $start" | bc)
# 256 MiB of voxels over a 64 MiB budget: streamed.
$trainer --convert-to-bdv "$out/volume.nii.gz" --output "$out/streamed/v.xml" --memory-budget 64M \
  >"$out/streamed.log" 2>&1 || fail "the streamed conversion failed: $(tail -2 "$out/streamed.log")"
grep -q 'inflated front to back' "$out/streamed.log" || fail "not streamed under a 64M budget: $(tail -2 "$out/streamed.log")"
# The same voxels at every level (the files' records of their source may word an identity value
# map differently: a volume loaded whole keeps NIfTI's slope 0).
$python - "$out/streamed/v.h5" "$out/whole/v.h5" <<'PY' || fail "the streamed pyramid differs from the one loaded whole"
import sys
import h5py
import numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
levels = len(b["s00/resolutions"])
assert len(a["s00/resolutions"]) == levels
for k in range(levels):
    name = f"t00000/s00/{k}/cells"
    assert np.array_equal(a[name][...], b[name][...]), name
PY
# Cut off once its progress shows (plain lines a second apart: stdout is a file), or a few
# tenths of a second into writing its partial file (a run of little over a second prints none).
$trainer --convert-to-bdv "$out/volume.nii.gz" --output "$out/cut/v.xml" >"$out/cut.log" 2>&1 &
pid=$!
writing=0
for _ in $(seq 600); do
  grep -q 'BigDataViewer pyramid.*%' "$out/cut.log" && break
  [ -e "$out/cut/v.h5.partial" ] && writing=$((writing + 1))
  [ "$writing" -ge 6 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
if kill -KILL "$pid" 2>/dev/null; then
  wait "$pid" 2>/dev/null
  [ -e "$out/cut/v.xml" ] || [ -e "$out/cut/v.h5" ] && fail "a killed run left files under the final names"
  [ -e "$out/cut/v.h5.partial" ] || fail "a killed run left no partial file"
  $trainer --convert-to-bdv "$out/volume.nii.gz" --output "$out/cut/v.xml" >"$out/resumed.log" 2>&1 ||
    fail "the resumed conversion failed: $(tail -2 "$out/resumed.log")"
  grep -Eq 'BigDataViewer pyramid.* (0|1)%' "$out/resumed.log" && fail "the resumed run started over: $(grep -m1 % "$out/resumed.log")"
  cmp -s "$out/cut/v.h5" "$out/whole/v.h5" || fail "the resumed .h5 differs from an uninterrupted run's"
  resumed=" killed and resumed to the same bytes;"
else
  wait "$pid" || fail "the conversion failed: $(tail -2 "$out/cut.log")"
  resumed=" (finished before it could be cut off: resume not exercised);"
fi
$python tests/data/write_hdf5_volumes.py check-bdv "$out/whole/v.xml" >"$out/check.txt" 2>&1 ||
  fail "$(tail -1 "$out/check.txt")"
echo "PASS $name (512^3 uint16 .nii.gz in ${seconds%.*}.$(echo "$seconds" | cut -d. -f2 | cut -c1) s; streamed under a 64M budget to the same voxels;$resumed $(cat "$out/check.txt"))"
rm -rf "$out"
