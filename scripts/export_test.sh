#!/usr/bin/env bash
# Exports as other programs read them: the headless trainer exports Colin27's brain probability
# (.nii.gz: gzip members, literals-only pieces among them) and labels; gzip(1) tests the files,
# and nibabel (Debian's python3) loads them with Colin27's grid and affine, the probability in
# [0, 1] and the labels 0 and 1 with NIFTI_INTENT_LABEL, and the ITK-SNAP and Slicer label tables
# beside them name the material. Prints PASS, or SKIP without Colin27 or nibabel.
set -uo pipefail
cd "$(dirname "$0")/.."
name=export
volume=/usr/share/mricron/templates/ch2.nii.gz
[ -f "$volume" ] || { echo "SKIP $name: $volume missing (scripts/setup.sh installs mricron-data)"; exit 0; }
/usr/bin/python3 -c 'import nibabel' 2>/dev/null || { echo "SKIP $name: /usr/bin/python3 has no nibabel"; exit 0; }
fail() { echo "FAIL $name: $*"; exit 1; }
out=build/export-test
rm -rf "$out"; mkdir -p "$out"
build/bin/volpaint-trainer --headless --volume "$volume" --strokes scripts/strokes/colin27_brain.json \
  --train-seconds 1 --export-probability "$out/p.nii.gz" --export-labels "$out/labels.nii.gz" \
  >"$out/trainer.log" 2>&1 || fail "the trainer failed: $(tail -2 "$out/trainer.log")"
gzip -t "$out/p.nii.gz" "$out/labels.nii.gz" || fail "gzip -t refuses an export"
/usr/bin/python3 - "$volume" "$out/p.nii.gz" "$out/labels.nii.gz" >"$out/check.txt" 2>&1 <<'PY' || fail "$(tail -1 "$out/check.txt")"
import sys
import nibabel as nib
import numpy as np
source, probability, labels = (nib.load(f) for f in sys.argv[1:])
p = np.asarray(probability.dataobj)
l = np.asarray(labels.dataobj)
assert p.dtype == np.float32, f"probability is {p.dtype}"
assert p.shape == source.shape and l.shape == source.shape, f"shapes {p.shape} {l.shape}"
assert np.allclose(probability.affine, source.affine), "probability affine differs"
assert np.isfinite(p).all() and p.min() >= 0 and p.max() <= 1, "probability outside [0, 1]"
assert set(np.unique(l)) <= {0, 1}, f"labels {np.unique(l)}"
assert 0.05 < (l == 1).mean() < 0.5, f"brain fraction {(l == 1).mean()}"
assert labels.header.get_intent()[0] == "label", f"labels intent {labels.header.get_intent()}"
print("ok")
PY
for table in "$out/labels_itksnap.txt" "$out/labels_slicer.ctbl"; do
  grep -q 'brain' "$table" || fail "$table does not name the brain material"
done
echo "PASS $name (gzip and nibabel read the probability and labels, NIFTI_INTENT_LABEL, label tables)"
